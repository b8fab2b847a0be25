# The browser build (`./texmap web`): the same framework and labs, compiled
# with Emscripten into one WebAssembly program that runs a lab in a page
# (page/). Configured by the driver with emcmake; the top CMakeLists.txt
# comes here and stops. Everything is from the distribution's packages:
# header-only libraries from /usr/include, seen through a folder of links
# (the whole of /usr/include would bring the system's C library), and Dear
# ImGui built from its Debian source package, which the driver unpacks.
set(TEXMAP_IMGUI_SOURCE "" CACHE PATH "Dear ImGui's sources (the driver unpacks Debian's imgui source package)")
if(NOT EXISTS ${TEXMAP_IMGUI_SOURCE}/imgui.cpp)
  message(FATAL_ERROR "web: TEXMAP_IMGUI_SOURCE=${TEXMAP_IMGUI_SOURCE} has no imgui.cpp (./texmap web unpacks it)")
endif()

# Through ccache as the native build is (a copy of the tree, the student-copy
# test's, then finds these objects).
find_program(TEXMAP_CCACHE_PROGRAM ccache)
if(TEXMAP_CCACHE_PROGRAM)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true
      ${TEXMAP_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()

set(headers ${CMAKE_CURRENT_BINARY_DIR}/include)
foreach(lib glm toml++ nlohmann stb CLI)
  if(NOT EXISTS /usr/include/${lib})
    message(FATAL_ERROR "web: /usr/include/${lib} not found (framework/packages/: the [build] and [test] lists)")
  endif()
  file(MAKE_DIRECTORY ${headers})
  file(CREATE_LINK /usr/include/${lib} ${headers}/${lib} SYMBOLIC)
endforeach()

set(flags -fexceptions)
add_compile_options(${flags})
add_link_options(${flags})

add_library(web_imgui STATIC
  ${TEXMAP_IMGUI_SOURCE}/imgui.cpp ${TEXMAP_IMGUI_SOURCE}/imgui_draw.cpp ${TEXMAP_IMGUI_SOURCE}/imgui_tables.cpp
  ${TEXMAP_IMGUI_SOURCE}/imgui_widgets.cpp ${TEXMAP_IMGUI_SOURCE}/backends/imgui_impl_glfw.cpp
  ${TEXMAP_IMGUI_SOURCE}/backends/imgui_impl_opengl3.cpp)
target_include_directories(web_imgui SYSTEM PUBLIC ${TEXMAP_IMGUI_SOURCE})
# WebGL 2 through the GLES 3 header Emscripten ships (not ImGui's default of ES 2 there).
target_compile_definitions(web_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3)

add_library(glad STATIC ${PROJECT_SOURCE_DIR}/framework/glad/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${PROJECT_SOURCE_DIR}/framework/glad/include)

# The framework as natively, less the headless backends (no OSMesa or EGL
# in a page: no_headless.cpp says so) and the OpenImageIO module (stb's is
# linked in instead).
file(GLOB framework_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/framework/*.cpp)
list(FILTER framework_sources EXCLUDE REGEX "/(context_osmesa|context_egl|image_module)\\.cpp$")
file(GLOB lab_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/labs/[0-9][0-9]-*/lab.cpp)
add_executable(texmap-web main.cpp no_headless.cpp ${framework_sources} ${lab_sources}
  ${PROJECT_SOURCE_DIR}/framework/image_module_stb.cpp)
target_include_directories(texmap-web PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(texmap-web SYSTEM PRIVATE ${headers})
target_compile_options(texmap-web PRIVATE -Wall -Wextra)
# The page's file system keeps the tree at /texmap (web/page/site.py packs it).
target_compile_definitions(texmap-web PRIVATE GLM_FORCE_SILENT_WARNINGS TEXMAP_SOURCE_DIR="/texmap"
  TEXMAP_IMAGE_MODULE_LINKED)
target_link_libraries(texmap-web PRIVATE glad web_imgui)
target_link_options(texmap-web PRIVATE -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1 -sEXIT_RUNTIME=0
  "-sEXPORTED_RUNTIME_METHODS=['FS','callMain','UTF8ToString']" -sINVOKE_RUN=0)
