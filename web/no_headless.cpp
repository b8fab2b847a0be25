// The headless backends in a page: neither OSMesa nor EGL is there, and the
// page's canvas is the one context (context.h's hidden-window backend, which
// Emscripten's GLFW gives as a WebGL 2 canvas).
#include "framework/context.h"
#include "framework/error.h"

namespace texmap {

std::unique_ptr<HeadlessContext> createOSMesaContext() {
    throw Error("osmesa: not in a browser (the page renders with WebGL 2)");
}

void openOSMesaLibrary() {
    throw Error("osmesa: not in a browser (the page renders with WebGL 2)");
}

std::unique_ptr<HeadlessContext> createEGLContext() {
    throw Error("egl: not in a browser (the page renders with WebGL 2)");
}

}  // namespace texmap
