add_executable(bench_test bench_test.cpp ${PROJECT_SOURCE_DIR}/framework/tests/test_util.cpp)
target_compile_options(bench_test PRIVATE ${TEXMAP_WARNINGS})
target_link_libraries(bench_test PRIVATE texmap_bench texmap_suites texmap_labs texmap_framework texmap_source_dir GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(bench_test PRIVATE TEXMAP_BINARY="$<TARGET_FILE:texmap>")
add_dependencies(bench_test texmap)
gtest_discover_tests(bench_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 LABELS "gl")
