add_library(texmap_framework STATIC
  error.cpp files.cpp format.cpp gl.cpp lecture_calls.cpp context.cpp context_osmesa.cpp context_egl.cpp context_window.cpp
  window.cpp calls_panel.cpp scene_panel.cpp runner_panel.cpp runner_inspector.cpp
  image.cpp texture.cpp procedural.cpp framebuffer.cpp program.cpp buffer.cpp
  mesh.cpp camera.cpp scene.cpp lab.cpp renderer.cpp runner.cpp view_readout.cpp inspection.cpp room.cpp)
# Every include names its header from the repository's top ("framework/lab.h"),
# so each says its layer (framework/tests/layers_test.cpp).
target_include_directories(texmap_framework PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(texmap_framework PRIVATE ${TEXMAP_WARNINGS})
target_compile_definitions(texmap_framework PUBLIC GLM_FORCE_SILENT_WARNINGS)
# Absolute paths reach one file each (the source tree: lab.cpp's projectRoot),
# so every other object is the same wherever the tree is: a copy of it
# (the student-copy test) then finds them in ccache.
set_source_files_properties(lab.cpp PROPERTIES COMPILE_DEFINITIONS TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The tests read the source tree too.
add_library(texmap_source_dir INTERFACE)
target_compile_definitions(texmap_source_dir INTERFACE TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(texmap_framework PUBLIC glad glm::glm
  PRIVATE glfw PkgConfig::TOMLPP PkgConfig::IMGUI ${CMAKE_DL_LIBS} Threads::Threads)

# OpenImageIO, in a module of its own that image.cpp opens at first use
# (image.h says why). It sits beside the texmap program; the test programs,
# in other folders, find it by the path built in here.
add_library(texmap_image_module MODULE image_module.cpp)
target_compile_options(texmap_image_module PRIVATE ${TEXMAP_WARNINGS})
target_link_libraries(texmap_image_module PRIVATE PkgConfig::OIIO)
target_include_directories(texmap_image_module PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(texmap_image_module PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
set_source_files_properties(image.cpp PROPERTIES COMPILE_DEFINITIONS
  "TEXMAP_IMAGE_MODULE=\"$<TARGET_FILE:texmap_image_module>\";TEXMAP_IMAGE_MODULE_NAME=\"$<TARGET_FILE_NAME:texmap_image_module>\"")
add_dependencies(texmap_framework texmap_image_module)

# The image module without OpenImageIO (image_module_stb.cpp), which the
# browser build links in: built natively only where the distribution's stb
# headers are (libstb-dev, a [test] package), for the test that holds it to
# the OpenImageIO module's pixels.
find_path(STB_INCLUDE_DIR stb/stb_image.h)
if(STB_INCLUDE_DIR)
  add_library(texmap_image_module_stb MODULE image_module_stb.cpp)
  target_compile_options(texmap_image_module_stb PRIVATE ${TEXMAP_WARNINGS})
  target_include_directories(texmap_image_module_stb PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(texmap_image_module_stb SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  set_target_properties(texmap_image_module_stb PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

if(TEXMAP_HAVE_TESTS)
  add_subdirectory(tests)
endif()
