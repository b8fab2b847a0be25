# One executable per tested module, named after it; ctest sees every case.
function(texmap_test name)
  add_executable(${name} ${name}.cpp test_util.cpp ${ARGN})
  target_compile_options(${name} PRIVATE ${TEXMAP_WARNINGS})
  target_link_libraries(${name} PRIVATE texmap_framework GTest::gtest GTest::gtest_main)
  # Each case runs in its own process: a GL context per case, no shared state.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120 ${TEST_PROPERTIES})
endfunction()

texmap_test(context_test)
texmap_test(program_test)
texmap_test(texture_test)
texmap_test(framebuffer_test)
texmap_test(image_test)
texmap_test(mesh_test)
texmap_test(scene_test)
texmap_test(renderer_test)
texmap_test(layers_test)
target_link_libraries(renderer_test PRIVATE texmap_labs)
# Window cases take turns with one X server rather than race to start several.
set(TEST_PROPERTIES RESOURCE_LOCK xserver)
texmap_test(window_test)
texmap_test(runner_test)  # TEXMAP_BINARY is set where the texmap target is made
unset(TEST_PROPERTIES)
target_link_libraries(window_test PRIVATE glfw texmap_labs)
target_link_libraries(runner_test PRIVATE texmap_labs)
