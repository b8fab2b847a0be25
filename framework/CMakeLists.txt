add_library(texmap_framework STATIC
  error.cpp files.cpp format.cpp gl.cpp lecture_calls.cpp context.cpp context_osmesa.cpp context_egl.cpp context_window.cpp
  window.cpp calls_panel.cpp scene_panel.cpp
  image.cpp texture.cpp procedural.cpp framebuffer.cpp program.cpp buffer.cpp
  mesh.cpp camera.cpp scene.cpp lab.cpp renderer.cpp runner.cpp)
target_include_directories(texmap_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(texmap_framework PRIVATE ${TEXMAP_WARNINGS})
target_compile_definitions(texmap_framework PUBLIC
  TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLM_FORCE_SILENT_WARNINGS)
target_link_libraries(texmap_framework PUBLIC glad glm::glm PkgConfig::OIIO
  PRIVATE glfw PkgConfig::TOMLPP PkgConfig::IMGUI ${CMAKE_DL_LIBS})

if(TEXMAP_HAVE_TESTS)
  add_subdirectory(tests)
endif()
