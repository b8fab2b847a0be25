# Labels as in framework/tests/CMakeLists.txt; an optional third argument
# is the timeout in seconds (default 300).
function(grader_test name labels)
  set(timeout 300)
  set(cost 0)
  if(ARGC GREATER 2)
    set(timeout ${ARGV2})
    set(cost ${ARGV2})  # the long ones start first, so ctest -j overlaps them with the rest
  endif()
  add_executable(${name} ${name}.cpp grader_test_util.cpp)
  target_compile_options(${name} PRIVATE ${TEXMAP_WARNINGS})
  target_link_libraries(${name} PRIVATE texmap_autograder texmap_suites texmap_labs texmap_source_dir GTest::gtest
    GTest::gtest_main)
  target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/framework/tests/test_util.cpp)
  # gtest_discover_tests passes PROPERTIES on through lists, where a list of
  # labels falls apart (the first sticks, the next reads as a property's
  # name): one label "slow+gl+robustness", which ctest -L NAME still finds,
  # since -L matches labels as a regular expression.
  string(REPLACE ";" "+" labels "${labels}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${timeout} COST ${cost} LABELS "${labels}")
endfunction()

grader_test(plan_test "quick")
grader_test(compare_test "quick")
grader_test(output_patterns_test "quick")
grader_test(functions_test "quick;gl")
grader_test(probe_test "quick;gl")
grader_test(tasks_test "quick")
grader_test(mirror_reference_test "quick;gl")
grader_test(inspect_test "quick;gl")
grader_test(dialect_test "quick")  # issue 31: one GLSL source for GL 3.3 and WebGL2  # issue 30: the inspector against the probes and the lecture
grader_test(diamond_reference_test "gl;slow")
grader_test(rules_test "slow;gl")
grader_test(feedback_test "slow;gl")  # issue 26: root causes, isolation, hint levels, handout claims
grader_test(grade_test "slow;gl")
grader_test(robustness_test "slow;gl")
grader_test(hostile_test "slow;gl;robustness")  # issue 27's attacks, each with its verdict and message
grader_test(batch_test "slow;gl")
grader_test(delivery_test "slow;gl" 600)  # export, Gradescope, HTML report, goldens, mutants (5x its idle time)
if(CMAKE_SYSTEM_NAME STREQUAL Linux)
  grader_test(platform_test "slow;gl")  # without OSMesa (LD_AUDIT: Linux), and on the hidden window
endif()
# A new lab from the skeleton, in a copy of the repository it builds (ccache: about 20 s).
grader_test(new_lab_test "slow;gl" 600)
# Builds the student copy from scratch: minutes on two cores.
grader_test(student_copy_test "slow;gl" 1500)
