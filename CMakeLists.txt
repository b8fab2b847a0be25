cmake_minimum_required(VERSION 3.21)
project(texmap LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(TEXMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# On in the developers' presets (debug, asan): a student's newer compiler
# may warn about something new, and that must not stop their build.
option(TEXMAP_WERROR "Treat warnings in our own code as errors" OFF)

if(TEXMAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
# Debian's OpenImageIO CMake config names a missing OpenCV include folder; its .pc file is clean.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# The tests need GoogleTest (debian-packages-test.txt); grading does not.
find_package(GTest QUIET)
set(TEXMAP_HAVE_TESTS ${GTest_FOUND} CACHE INTERNAL "GoogleTest found: the test programs are configured")
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
if(TEXMAP_HAVE_TESTS)
  include(GoogleTest)
  enable_testing()
endif()

# Warnings on our own code only (set per target, never on glad).
set(TEXMAP_WARNINGS -Wall -Wextra)
if(TEXMAP_WERROR)
  list(APPEND TEXMAP_WARNINGS -Werror)
endif()

# glad 2 from Debian's python3-glad, generated offline into the build tree.
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND glad --quiet --reproducible --out-path ${GLAD_DIR}
          --api gl:core=3.3
          --extensions GL_ARB_texture_filter_anisotropic,GL_EXT_texture_filter_anisotropic,GL_KHR_debug
          c
  COMMENT "Generating the GL 3.3 core loader with glad")
add_library(glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(framework)
add_subdirectory(labs)
add_subdirectory(autograder)

# The application sits on top: it may include every layer, none includes it.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(texmap ${app_sources})
target_compile_options(texmap PRIVATE ${TEXMAP_WARNINGS})
target_link_libraries(texmap PRIVATE texmap_autograder texmap_suites texmap_labs texmap_framework CLI11::CLI11)

# Tests that drive the real program: the runner window, Gradescope, mutants.
foreach(test runner_test delivery_test)
  if(TARGET ${test})
    target_compile_definitions(${test} PRIVATE TEXMAP_BINARY="$<TARGET_FILE:texmap>")
    add_dependencies(${test} texmap)
  endif()
endforeach()
