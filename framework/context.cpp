#include "framework/context.h"

#include <cstdlib>

#include "framework/error.h"
#include "framework/gl.h"

namespace texmap {

Backend parseBackend(const std::string& name) {
    if (name == "auto") return Backend::Auto;
    if (name == "osmesa") return Backend::OSMesa;
    if (name == "egl") return Backend::EGL;
    if (name == "window") return Backend::Window;
    throw Error("unknown backend '" + name + "' (expected auto, osmesa, egl or window)");
}

const std::vector<Backend>& allBackends() {
    static const std::vector<Backend> all = {Backend::OSMesa, Backend::EGL, Backend::Window};
    return all;
}

std::vector<std::string> backendChoices() {
    std::vector<std::string> names = {"auto"};
    for (Backend b : allBackends()) names.push_back(backendName(b));
    return names;
}

const char* backendName(Backend backend) {
    switch (backend) {
        case Backend::OSMesa:
            return "osmesa";
        case Backend::EGL:
            return "egl";
        case Backend::Window:
            return "window";
        default:
            return "auto";
    }
}

void HeadlessContext::readInfo(const char* backend) {
    info_.backend = backend;
    info_.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    info_.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    info_.anisotropy = GLAD_GL_ARB_texture_filter_anisotropic || GLAD_GL_EXT_texture_filter_anisotropic;
    if (info_.anisotropy) glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &info_.maxAnisotropy);
}

std::unique_ptr<HeadlessContext> createHeadless(Backend backend) {
    if (backend == Backend::OSMesa) return createOSMesaContext();
    if (backend == Backend::EGL) return createEGLContext();
    if (backend == Backend::Window) return createWindowContext();
    std::string reasons;
    for (Backend b : allBackends()) {
        try {
            return createHeadless(b);
        } catch (const Error& e) {
            reasons += std::string("\n  ") + e.what();
        }
    }
    throw Error("no headless OpenGL backend works here:" + reasons);
}

void preferQuickCompiles() {
    setenv("GALLIVM_PERF", "nopt", 0);
}

void loadDriver(Backend backend) {
    if (backend != Backend::OSMesa && backend != Backend::Auto) return;
    try {
        openOSMesaLibrary();
    } catch (const Error&) {
        // Auto goes on to EGL; an explicit OSMesa says why when its context is made.
    }
}

BackendReport probeBackend(Backend backend) {
    BackendReport report{backend, false, {}, {}};
    try {
        auto context = createHeadless(backend);
        report.available = true;
        report.info = context->info();
    } catch (const Error& e) {
        report.whyNot = e.what();
    }
    return report;
}

}  // namespace texmap
