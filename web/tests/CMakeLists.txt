# The browser build, tested natively: the site is built with ./texmap web,
# loaded in headless chromium, and what the page renders and says is held
# to what the native program renders and says. Instructor side: the test
# hands the page the solutions (a student copy leaves it out).
add_executable(web_test web_test.cpp ${PROJECT_SOURCE_DIR}/autograder/tests/grader_test_util.cpp
  ${PROJECT_SOURCE_DIR}/framework/tests/test_util.cpp)
target_compile_options(web_test PRIVATE ${TEXMAP_WARNINGS})
target_link_libraries(web_test PRIVATE texmap_autograder texmap_suites texmap_labs texmap_source_dir
  nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
# One chromium at a time: each loads the whole site, and two cores are shared.
# The first test builds the site: from nothing (no ccache) 3 minutes on an
# idle two-core machine, more beside the rest of the suite.
gtest_discover_tests(web_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 1200 COST 60 LABELS "web+slow+gl"
  RESOURCE_LOCK chromium)
