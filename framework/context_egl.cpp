// The EGL backend: no window system at all. Mesa's surfaceless platform first
// (llvmpipe on any Linux box), then the device platform (NVIDIA's EGL, or a
// GPU's render node). libEGL is opened with dlopen, like libOSMesa.
#include "framework/context.h"
#include "framework/error.h"

#if !__has_include(<EGL/egl.h>)
// macOS, or a Linux box without libegl-dev: the backend says so when asked for.
namespace texmap {
std::unique_ptr<HeadlessContext> createEGLContext() {
    throw Error("egl: not found (built without EGL's headers; Debian and Ubuntu: libegl-dev)");
}
}  // namespace texmap
#else
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstring>

#include "framework/gl.h"

namespace texmap {
namespace {

struct EGLApi {
    void* library = nullptr;
    PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
    PFNEGLINITIALIZEPROC initialize = nullptr;
    PFNEGLTERMINATEPROC terminate = nullptr;
    PFNEGLBINDAPIPROC bindApi = nullptr;
    PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
    PFNEGLCREATECONTEXTPROC createContext = nullptr;
    PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
    PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
    PFNEGLQUERYSTRINGPROC queryString = nullptr;
    PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
    PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
};

EGLApi api;

void openLibrary() {
    if (api.library) return;
    api.library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!api.library) throw Error("egl: libEGL.so.1 not found (Debian: libegl1, libegl-mesa0)");
    auto sym = [](const char* name) {
        void* p = dlsym(api.library, name);
        if (!p) throw Error(std::string("egl: libEGL lacks ") + name);
        return p;
    };
    api.getProcAddress = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(sym("eglGetProcAddress"));
    api.initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(sym("eglInitialize"));
    api.terminate = reinterpret_cast<PFNEGLTERMINATEPROC>(sym("eglTerminate"));
    api.bindApi = reinterpret_cast<PFNEGLBINDAPIPROC>(sym("eglBindAPI"));
    api.chooseConfig = reinterpret_cast<PFNEGLCHOOSECONFIGPROC>(sym("eglChooseConfig"));
    api.createContext = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(sym("eglCreateContext"));
    api.destroyContext = reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(sym("eglDestroyContext"));
    api.makeCurrent = reinterpret_cast<PFNEGLMAKECURRENTPROC>(sym("eglMakeCurrent"));
    api.queryString = reinterpret_cast<PFNEGLQUERYSTRINGPROC>(sym("eglQueryString"));
    // Extension entry points come from eglGetProcAddress, not dlsym.
    api.getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(api.getProcAddress("eglGetPlatformDisplayEXT"));
    api.queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(api.getProcAddress("eglQueryDevicesEXT"));
    if (!api.getPlatformDisplay) throw Error("egl: no EGL_EXT_platform_base");
}

GLADapiproc getProc(const char* name) {
    return reinterpret_cast<GLADapiproc>(api.getProcAddress(name));
}

// Initialises the first display that works: surfaceless, then each device.
EGLDisplay openDisplay(std::string& tried) {
    auto init = [&](EGLDisplay d, const char* what) {
        EGLint major = 0, minor = 0;
        if (d != EGL_NO_DISPLAY && api.initialize(d, &major, &minor)) return d;
        tried += std::string(" ") + what + " failed;";
        return EGL_NO_DISPLAY;
    };
    EGLDisplay d =
        init(api.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "surfaceless");
    if (d != EGL_NO_DISPLAY || !api.queryDevices) return d;
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (!api.queryDevices(8, devices, &count)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < count && d == EGL_NO_DISPLAY; ++i)
        d = init(api.getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), "device");
    return d;
}

class EGLContextImpl final : public HeadlessContext {
  public:
    EGLContextImpl() {
        openLibrary();
        std::string tried;
        display_ = openDisplay(tried);
        if (display_ == EGL_NO_DISPLAY) throw Error("egl: no usable display:" + tried);
        if (!api.bindApi(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
        // With no surface to match, a context needs no config where the
        // driver allows it (EGL_KHR_no_config_context); otherwise take any
        // config that renders desktop GL.
        EGLConfig config = EGL_NO_CONFIG_KHR;
        const char* extensions = api.queryString(display_, EGL_EXTENSIONS);
        if (!extensions || !std::strstr(extensions, "EGL_KHR_no_config_context")) {
            const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            EGLint count = 0;
            if (!api.chooseConfig(display_, configAttribs, &config, 1, &count) || count == 0)
                fail("no EGL config for desktop OpenGL");
        }
        const EGLint contextAttribs[] = {
            EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context_ = api.createContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
        if (context_ == EGL_NO_CONTEXT) fail("could not create a GL 3.3 core context");
        makeCurrent();
        loadGl(getProc, "egl");
        readInfo("egl");
    }
    ~EGLContextImpl() override { release(); }

    void makeCurrent() override {
        // No surface: EGL_KHR_surfaceless_context, all drawing goes to FBOs.
        if (!api.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            fail("eglMakeCurrent without a surface");
    }

  private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;

    void release() {
        if (display_ == EGL_NO_DISPLAY) return;
        api.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) api.destroyContext(display_, context_);
        api.terminate(display_);
        display_ = EGL_NO_DISPLAY;
    }
    [[noreturn]] void fail(const char* what) {
        release();
        throw Error(std::string("egl: ") + what);
    }
};

}  // namespace

std::unique_ptr<HeadlessContext> createEGLContext() {
    return std::make_unique<EGLContextImpl>();
}

}  // namespace texmap
#endif
