# Error against run time of lab 1's filtering methods (experiments.h).
add_library(texmap_bench STATIC view.cpp truth.cpp methods.cpp metrics.cpp experiments.cpp report.cpp
  view_measure.cpp shading.cpp)
target_compile_options(texmap_bench PRIVATE ${TEXMAP_WARNINGS})
target_include_directories(texmap_bench PUBLIC ${PROJECT_SOURCE_DIR})
# Labs 3 and 4's double references (autograder/reference/): their objects
# are linked once, into the program, with the grader's suites.
target_link_libraries(texmap_bench PUBLIC texmap_framework Threads::Threads)

if(TEXMAP_HAVE_TESTS)
  add_subdirectory(tests)
endif()
