# Function suites and the references' case generators register themselves:
# an object library keeps them linked. reference/ holds the answers and is
# not in a student copy; there the recorded cases (cases/) stand in.
file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cpp)
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(texmap_suites OBJECT ${suite_sources} ${reference_sources} functions.cpp signature.cpp probe.cpp
  inspect_extras.cpp)
target_compile_options(texmap_suites PRIVATE ${TEXMAP_WARNINGS})
target_include_directories(texmap_suites PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(texmap_suites PUBLIC texmap_framework nlohmann_json::nlohmann_json)

add_library(texmap_autograder STATIC
  plan.cpp submission.cpp compare.cpp worker.cpp grader.cpp root_cause.cpp isolate.cpp output_patterns.cpp course.cpp result_formats.cpp goldens.cpp
  report_html.cpp batch.cpp export.cpp mistakes.cpp graded.cpp tasks.cpp new_lab.cpp inspect.cpp inspect_rays.cpp inspect_textures.cpp glsl_source.cpp glsl_calls.cpp source_checks.cpp)
target_compile_options(texmap_autograder PRIVATE ${TEXMAP_WARNINGS})
target_include_directories(texmap_autograder PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(texmap_autograder PUBLIC texmap_suites texmap_framework
  nlohmann_json::nlohmann_json PkgConfig::TOMLPP texmap_glslang)

# The student export leaves the grader's tests out: they need solutions/.
if(TEXMAP_HAVE_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
