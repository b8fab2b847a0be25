// context.h: headless OpenGL contexts, for rendering with no window (tests,
// the grader, figures). Three backends, each in its own file:
//   osmesa  Mesa's off-screen library (the default where Mesa still has it)
//   egl     EGL without a display: Mesa's surfaceless platform, or a device
//   window  a hidden GLFW window (macOS; anywhere else with a display)
// OSMesa and EGL are opened at run time with dlopen, so one build runs where
// either one is missing. A headless context has no default framebuffer worth
// drawing into: render into a Framebuffer and read it back.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace texmap {

enum class Backend { Auto, OSMesa, EGL, Window };

Backend parseBackend(const std::string& name);  // "auto", "osmesa", "egl", "window"; throws Error
const char* backendName(Backend backend);
// The concrete backends, in the order Auto tries them.
const std::vector<Backend>& allBackends();
// "auto" and each concrete backend's name: what a --backend option accepts.
std::vector<std::string> backendChoices();

struct ContextInfo {
    std::string backend;   // "osmesa", "egl" or "window"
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
// OSMesa, then EGL, then a hidden window. Throws Error saying why each failed.
std::unique_ptr<HeadlessContext> createHeadless(Backend backend = Backend::Auto);

// For processes that compile many programs and draw each a few times at a
// small size (grading, goldens, `render`): llvmpipe skips LLVM's optimisation
// passes and compiles with its fastest code generator (GALLIVM_PERF=nopt), a
// third off a cold grade. Every golden came out byte-identical made either
// way on Mesa 22.3, and a test compares one scene a lab. Call before the first context is
// made; a GALLIVM_PERF already set is kept (set it empty for the default).
// The window and the frame-time benchmarks do not call it: they draw a lot.
void preferQuickCompiles();

// Opens the backend's driver library without making a context, so that
// processes forked afterwards (grading workers) share the one load instead of
// each paying for it (libOSMesa brings LLVM: about 60 ms). Starts no thread.
// Only OSMesa is opened ahead; for the others this does nothing.
void loadDriver(Backend backend);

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
void openOSMesaLibrary();  // throws Error where there is none
std::unique_ptr<HeadlessContext> createEGLContext();
std::unique_ptr<HeadlessContext> createWindowContext();

}  // namespace texmap
