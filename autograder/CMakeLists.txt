add_library(texmap_autograder STATIC verbs.cpp)
target_compile_options(texmap_autograder PRIVATE ${TEXMAP_WARNINGS})
target_include_directories(texmap_autograder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/framework/cli)
target_link_libraries(texmap_autograder PUBLIC texmap_framework CLI11::CLI11 nlohmann_json::nlohmann_json)
