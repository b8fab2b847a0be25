// The OSMesa backend: Mesa's off-screen renderer, opened with dlopen so a
// machine without libOSMesa (Mesa 25.1 dropped it) still runs the EGL backend.
// The few declarations used are written here rather than taken from
// GL/osmesa.h, so the build needs no OSMesa headers either (libosmesa6-dev is
// gone where Mesa is 25.1 or newer). Values as in Mesa's osmesa.h (checked
// against Debian 12's, Mesa 22.3).
#include "framework/gl.h"

#include <dlfcn.h>

#include "framework/context.h"
#include "framework/error.h"

namespace texmap {
namespace {

using OSMesaHandle = struct osmesa_context*;
constexpr int OSMESA_FORMAT = 0x22, OSMESA_RGBA = GL_RGBA, OSMESA_DEPTH_BITS = 0x30, OSMESA_PROFILE = 0x33,
              OSMESA_CORE_PROFILE = 0x34, OSMESA_CONTEXT_MAJOR_VERSION = 0x36, OSMESA_CONTEXT_MINOR_VERSION = 0x37;

struct OSMesaApi {
    void* library = nullptr;
    OSMesaHandle (*createContextAttribs)(const int* attribs, OSMesaHandle share) = nullptr;
    unsigned char (*makeCurrent)(OSMesaHandle, void* buffer, GLenum type, GLsizei width, GLsizei height) = nullptr;
    void (*destroyContext)(OSMesaHandle) = nullptr;
    void (*(*getProcAddress)(const char* name))() = nullptr;
};

// One copy per process: glad's loader is a plain function pointer with no
// user data, so it reaches the library through this.
OSMesaApi api;

}  // namespace

// Whole or not at all: a library that lacks a symbol is closed again, so a
// later call (a context after loadDriver) says what is missing once more.
void openOSMesaLibrary() {
    if (api.library) return;
    OSMesaApi opened;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
        if ((opened.library = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!opened.library) throw Error("osmesa: libOSMesa not found (Debian: libosmesa6)");
    auto sym = [&opened](const char* name) {
        void* p = dlsym(opened.library, name);
        if (!p) {
            dlclose(opened.library);
            throw Error(std::string("osmesa: libOSMesa lacks ") + name);
        }
        return p;
    };
    opened.createContextAttribs =
        reinterpret_cast<decltype(opened.createContextAttribs)>(sym("OSMesaCreateContextAttribs"));
    opened.makeCurrent = reinterpret_cast<decltype(opened.makeCurrent)>(sym("OSMesaMakeCurrent"));
    opened.destroyContext = reinterpret_cast<decltype(opened.destroyContext)>(sym("OSMesaDestroyContext"));
    opened.getProcAddress = reinterpret_cast<decltype(opened.getProcAddress)>(sym("OSMesaGetProcAddress"));
    api = opened;
}

namespace {

GLADapiproc getProc(const char* name) {
    return reinterpret_cast<GLADapiproc>(api.getProcAddress(name));
}

class OSMesaContext final : public HeadlessContext {
  public:
    OSMesaContext() {
        openOSMesaLibrary();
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
    OSMesaHandle context_ = nullptr;
    unsigned char pixel_[4] = {};
};

}  // namespace

std::unique_ptr<HeadlessContext> createOSMesaContext() {
    return std::make_unique<OSMesaContext>();
}

}  // namespace texmap
