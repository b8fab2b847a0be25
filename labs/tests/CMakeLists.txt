add_executable(labs_test labs_test.cpp ${PROJECT_SOURCE_DIR}/framework/tests/test_util.cpp)
target_compile_options(labs_test PRIVATE ${TEXMAP_WARNINGS})
target_link_libraries(labs_test PRIVATE texmap_labs texmap_framework texmap_source_dir GTest::gtest GTest::gtest_main)
gtest_discover_tests(labs_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 LABELS "quick;gl")
