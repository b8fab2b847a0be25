// The hidden-window backend: a GLFW window that is never shown, whose context
// renders into framebuffer objects like the others. The one headless path on
// macOS (no OSMesa, no EGL there), and a fallback wherever a display exists
// but neither library works. It needs a display: X11 or Wayland (Xvfb will
// do), or a logged-in macOS session.
#include "framework/gl.h"  // before GLFW, which must not pull in a system GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>

#include "framework/context.h"
#include "framework/error.h"
#include "framework/window.h"

namespace texmap {
namespace {

class HiddenWindowContext final : public HeadlessContext {
  public:
    HiddenWindowContext() {
#ifdef __linux__
        // Without either variable GLFW finds nothing to connect to, and its
        // Wayland attempt prints an error of its own: say so without trying.
        const char *x11 = std::getenv("DISPLAY"), *wayland = std::getenv("WAYLAND_DISPLAY");
        if (!(x11 && *x11) && !(wayland && *wayland))
            throw Error("window: no display to open a hidden window on (set DISPLAY, or run under Xvfb)");
#endif
        try {
            takeGlfw();
        } catch (const Error&) {
            throw Error("window: no display to open a hidden window on (set DISPLAY, or run under Xvfb)");
        }
        hintGl33Core();
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
        // The default framebuffer is never drawn into; the smallest will do.
        window_ = glfwCreateWindow(1, 1, "texmap (hidden)", nullptr, nullptr);
        if (!window_) {
            giveBackGlfw();
            throw Error("window: could not create a hidden window with a GL 3.3 core context");
        }
        try {
            makeCurrent();
            loadGl(reinterpret_cast<GetProcAddress>(glfwGetProcAddress), "window");
            readInfo("window");
        } catch (...) {
            glfwDestroyWindow(window_);  // no destructor runs for a constructor that throws
            giveBackGlfw();
            throw;
        }
    }
    ~HiddenWindowContext() override {
        glfwDestroyWindow(window_);
        giveBackGlfw();
    }

    void makeCurrent() override {
        glfwMakeContextCurrent(window_);
    }

  private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<HeadlessContext> createWindowContext() {
    return std::make_unique<HiddenWindowContext>();
}

}  // namespace texmap
