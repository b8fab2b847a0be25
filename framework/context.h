// context.h: headless OpenGL contexts, for rendering with no window (tests,
// the grader, figures). Two backends, each in its own file:
//   osmesa  Mesa's off-screen library (the default)
//   egl     EGL without a display: Mesa's surfaceless platform, or a device
// Both libraries are opened at run time with dlopen, so one build runs where
// either one is missing. A headless context has no default framebuffer worth
// drawing into: render into a Framebuffer and read it back.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace texmap {

enum class Backend { Auto, OSMesa, EGL };

Backend parseBackend(const std::string& name);  // "auto", "osmesa", "egl"; throws Error
const char* backendName(Backend backend);

struct ContextInfo {
    std::string backend;   // "osmesa" or "egl"
    std::string version;   // GL_VERSION
    std::string renderer;  // GL_RENDERER
    bool anisotropy = false;
    float maxAnisotropy = 1.0f;
};

class HeadlessContext {
  public:
    virtual ~HeadlessContext() = default;
    // Makes this context current on the calling thread (creation already does).
    virtual void makeCurrent() = 0;
    const ContextInfo& info() const { return info_; }

  protected:
    ContextInfo info_;
    void readInfo(const char* backend);  // fills info_ from the current context
};

// Creates a GL 3.3 core (or newer) context and makes it current. Auto tries
// OSMesa, then EGL. Throws Error saying why each backend failed.
std::unique_ptr<HeadlessContext> createHeadless(Backend backend = Backend::Auto);

// For `texmap info`: each concrete backend, and whether it works here.
struct BackendReport {
    Backend backend;
    bool available = false;
    ContextInfo info;
    std::string whyNot;
};
BackendReport probeBackend(Backend backend);

// Backend files implement these; nothing else includes a backend header.
std::unique_ptr<HeadlessContext> createOSMesaContext();
std::unique_ptr<HeadlessContext> createEGLContext();

}  // namespace texmap
