// The OSMesa backend: Mesa's off-screen renderer, opened with dlopen so a
// machine without libOSMesa (Mesa 25.1 dropped it) still runs the EGL backend.
// glad first: it defines GL/gl.h's include guard, so osmesa.h adds only its own.
#include "gl.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include "context.h"
#include "error.h"

namespace texmap {
namespace {

struct OSMesaApi {
    void* library = nullptr;
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
};

// One copy per process: glad's loader is a plain function pointer with no
// user data, so it reaches the library through this.
OSMesaApi api;

void openLibrary() {
    if (api.library) return;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
        if ((api.library = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!api.library) throw Error("osmesa: libOSMesa not found (Debian: libosmesa6)");
    auto sym = [](const char* name) {
        void* p = dlsym(api.library, name);
        if (!p) throw Error(std::string("osmesa: libOSMesa lacks ") + name);
        return p;
    };
    api.createContextAttribs = reinterpret_cast<decltype(api.createContextAttribs)>(sym("OSMesaCreateContextAttribs"));
    api.makeCurrent = reinterpret_cast<decltype(api.makeCurrent)>(sym("OSMesaMakeCurrent"));
    api.destroyContext = reinterpret_cast<decltype(api.destroyContext)>(sym("OSMesaDestroyContext"));
    api.getProcAddress = reinterpret_cast<decltype(api.getProcAddress)>(sym("OSMesaGetProcAddress"));
}

GLADapiproc getProc(const char* name) {
    return reinterpret_cast<GLADapiproc>(api.getProcAddress(name));
}

class OSMesaContext final : public HeadlessContext {
  public:
    OSMesaContext() {
        openLibrary();
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               24,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               3,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               3,
                               0};
        context_ = api.createContextAttribs(attribs, nullptr);
        if (!context_) throw Error("osmesa: could not create a GL 3.3 core context");
        makeCurrent();
        loadGl(getProc, "osmesa");
        readInfo("osmesa");
    }
    ~OSMesaContext() override { api.destroyContext(context_); }

    void makeCurrent() override {
        // OSMesa insists on a colour buffer to make current; all drawing goes
        // to framebuffer objects, so a single pixel is enough.
        if (!api.makeCurrent(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1))
            throw Error("osmesa: could not make the context current");
    }

  private:
    ::OSMesaContext context_ = nullptr;
    unsigned char pixel_[4] = {};
};

}  // namespace

std::unique_ptr<HeadlessContext> createOSMesaContext() {
    return std::make_unique<OSMesaContext>();
}

}  // namespace texmap
