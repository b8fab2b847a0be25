# Function references register themselves: an object library keeps them linked.
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(texmap_references OBJECT ${reference_sources} functions.cpp)
target_compile_options(texmap_references PRIVATE ${TEXMAP_WARNINGS})
target_include_directories(texmap_references PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/reference)
target_link_libraries(texmap_references PUBLIC texmap_framework)

add_library(texmap_autograder STATIC
  plan.cpp submission.cpp compare.cpp worker.cpp grader.cpp formats.cpp goldens.cpp
  report_html.cpp batch.cpp export.cpp mistakes.cpp bench.cpp verbs.cpp)
target_compile_options(texmap_autograder PRIVATE ${TEXMAP_WARNINGS})
target_include_directories(texmap_autograder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/framework/cli)
target_link_libraries(texmap_autograder PUBLIC texmap_references texmap_framework CLI11::CLI11
  nlohmann_json::nlohmann_json PkgConfig::TOMLPP)

# The student export leaves the grader's tests out: they need solutions/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
