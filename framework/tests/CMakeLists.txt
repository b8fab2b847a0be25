# One executable per tested module, named after it; ctest sees every case.
# Labels (ctest -L): quick (the under-a-minute subset, `./texmap test --quick`),
# slow, gl (makes a GL context), window (needs an X server).
function(texmap_test name labels)
  add_executable(${name} ${name}.cpp test_util.cpp)
  target_compile_options(${name} PRIVATE ${TEXMAP_WARNINGS})
  target_link_libraries(${name} PRIVATE texmap_framework texmap_source_dir GTest::gtest GTest::gtest_main)
  # Each case runs in its own process: a GL context per case, no shared state.
  # gtest_discover_tests passes PROPERTIES on through lists, where a list of
  # labels falls apart (the first sticks, the next reads as a property's
  # name): one label "slow+gl+robustness", which ctest -L NAME still finds,
  # since -L matches labels as a regular expression.
  string(REPLACE ";" "+" labels "${labels}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120 LABELS "${labels}" ${TEST_PROPERTIES})
endfunction()

texmap_test(context_test "quick;gl")
texmap_test(program_test "quick;gl")
texmap_test(texture_test "quick;gl")
texmap_test(framebuffer_test "quick;gl")
texmap_test(image_test "quick")
texmap_test(format_test "quick")
texmap_test(mesh_test "quick")
texmap_test(scene_test "quick")
texmap_test(renderer_test "quick;gl")
texmap_test(lecture_calls_test "quick;gl")
texmap_test(layers_test "quick")
if(TARGET texmap_image_module_stb)
  texmap_test(image_module_test "quick")
  target_compile_definitions(image_module_test PRIVATE TEXMAP_IMAGE_MODULE_STB="$<TARGET_FILE:texmap_image_module_stb>")
  target_link_libraries(image_module_test PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(image_module_test texmap_image_module_stb)
endif()
target_link_libraries(renderer_test PRIVATE texmap_labs)
target_link_libraries(format_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(lecture_calls_test PRIVATE texmap_labs)
# Window cases take turns with one X server rather than race to start several.
set(TEST_PROPERTIES RESOURCE_LOCK xserver)
texmap_test(window_test "window;gl")
texmap_test(runner_test "window;gl;slow")  # TEXMAP_BINARY is set where the texmap target is made
unset(TEST_PROPERTIES)
target_link_libraries(window_test PRIVATE glfw texmap_labs)
target_link_libraries(runner_test PRIVATE texmap_labs)

# Hides libOSMesa from the loader (LD_AUDIT) for the tests that show the
# program works without it (autograder/tests/platform_test.cpp, .ci/run).
# Linux only (glibc's rtld-audit); never sanitized: it is loaded into the
# loader's own namespace, where no sanitizer runtime is.
if(CMAKE_SYSTEM_NAME STREQUAL Linux)
  add_library(hide_osmesa MODULE hide_osmesa.c)
  set_target_properties(hide_osmesa PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_compile_options(hide_osmesa PRIVATE -fno-sanitize=all)
  target_link_options(hide_osmesa PRIVATE -fno-sanitize=all)
endif()

# ./texmap's choice of package list per distribution (no build needed).
add_test(NAME Packages.EachSystemGetsItsListAndAnUnknownOneTheClosest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packages_test.sh)
set_tests_properties(Packages.EachSystemGetsItsListAndAnUnknownOneTheClosest PROPERTIES LABELS quick)
