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

set(TEXMAP_GLSLANG_SOURCE "" CACHE PATH "glslang's sources (the driver unpacks Debian's glslang source package)")
if(NOT EXISTS ${TEXMAP_GLSLANG_SOURCE}/glslang/Public/ShaderLang.h)
  message(FATAL_ERROR "web: TEXMAP_GLSLANG_SOURCE=${TEXMAP_GLSLANG_SOURCE} has no glslang/ (./texmap web unpacks it)")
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

# glslang's front end alone, for the grader's rules over the student's
# GLSL (autograder/source_checks.h): no SPIR-V tools, no HLSL, no binaries.
foreach(off ENABLE_HLSL ENABLE_OPT ENABLE_GLSLANG_BINARIES ENABLE_SPVREMAPPER ENABLE_CTEST BUILD_TESTING
    BUILD_EXTERNAL ENABLE_PCH)
  set(${off} OFF CACHE BOOL "" FORCE)
endforeach()
# The grader's traverser derives from glslang's and throws through it.
foreach(on SKIP_GLSLANG_INSTALL ENABLE_RTTI ENABLE_EXCEPTIONS)
  set(${on} ON CACHE BOOL "" FORCE)
endforeach()
add_subdirectory(${TEXMAP_GLSLANG_SOURCE} glslang EXCLUDE_FROM_ALL SYSTEM)

add_library(glad STATIC ${PROJECT_SOURCE_DIR}/framework/glad/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${PROJECT_SOURCE_DIR}/framework/glad/include)

# The framework as natively, less the headless backends (no OSMesa or EGL
# in a page: no_headless.cpp says so) and the OpenImageIO module (stb's is
# linked in instead).
file(GLOB framework_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/framework/*.cpp)
list(FILTER framework_sources EXCLUDE REGEX "/(context_osmesa|context_egl|image_module)\\.cpp$")
file(GLOB lab_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/labs/[0-9][0-9]-*/lab.cpp)
# The grader as the local grade runs it, less what a page never does: a
# class's batch, the student export, a new lab, the HTML report, and the
# references (a student copy has none: the recorded cases
# stand in, as there).
file(GLOB grader_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/autograder/*.cpp
  ${PROJECT_SOURCE_DIR}/autograder/suites/*.cpp)
list(FILTER grader_sources EXCLUDE REGEX "/(batch|export|new_lab|report_html)\\.cpp$")
add_executable(texmap-web main.cpp no_headless.cpp ${framework_sources} ${lab_sources} ${grader_sources}
  ${PROJECT_SOURCE_DIR}/framework/image_module_stb.cpp)
target_include_directories(texmap-web PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(texmap-web SYSTEM PRIVATE ${headers})
target_compile_options(texmap-web PRIVATE -Wall -Wextra)
# The page's file system keeps the tree at /texmap (web/page/site.py packs it).
target_compile_definitions(texmap-web PRIVATE GLM_FORCE_SILENT_WARNINGS TEXMAP_SOURCE_DIR="/texmap"
  TEXMAP_IMAGE_MODULE_LINKED)
target_link_libraries(texmap-web PRIVATE glad web_imgui glslang)
target_link_options(texmap-web PRIVATE -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1 -sEXIT_RUNTIME=0
  "-sEXPORTED_RUNTIME_METHODS=['FS','callMain','ccall','UTF8ToString']" -sINVOKE_RUN=0)
