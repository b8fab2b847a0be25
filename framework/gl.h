// gl.h: the one include for OpenGL. Every gl* call goes through glad's
// function pointers, loaded by whichever context (window, OSMesa, EGL) is
// current; no file links a system GL library.
//
// In debug builds TEXMAP_GL_CHECK() reports any pending GL error with the
// file and line where it was noticed, and contexts install a GL_KHR_debug
// callback where the driver has one.
#pragma once
#include <glad/gl.h>

namespace texmap {

// The browser build (web/) runs on WebGL 2, which is OpenGL ES 3.0: every GL
// 3.3 call the labs make, less the few that webGlRules() stands for.
#ifdef __EMSCRIPTEN__
constexpr bool kWebGl = true;
#else
constexpr bool kWebGl = false;
#endif
// What WebGL 2 lacks of GL 3.3 among the calls the labs make: no border
// colour, no LOD bias, and cube maps always seamless. What is left out is
// said where it would have been, in the panel and the GL calls list. On in
// the browser build; natively the web test turns it on, to render as a
// page does and so tell those differences from bugs.
bool webGlRules();
void setWebGlRules(bool on);  // natively only: the browser build cannot turn them off

using GetProcAddress = GLADapiproc (*)(const char* name);

// Loads glad through `getProc` for the current context; throws Error when the
// context lacks GL 3.3 core.
void loadGl(GetProcAddress getProc, const char* backend);
// Drains glGetError and prints each error as "file:line: GL error NAME".
// Returns the number of errors found.
int checkGlErrors(const char* file, int line);
// Installs the GL_KHR_debug message callback if the context supports it.
void installGlDebugOutput();
const char* glErrorName(GLenum error);

}  // namespace texmap

#ifdef NDEBUG
#define TEXMAP_GL_CHECK() ((void)0)
#else
#define TEXMAP_GL_CHECK() ::texmap::checkGlErrors(__FILE__, __LINE__)
#endif
