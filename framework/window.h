// window.h: a GLFW window with a GL 3.3 core context (forward-compatible, so
// macOS gives one too). Sizes are in framebuffer pixels, which differ from
// window coordinates on HiDPI screens: always use framebufferSize() for
// glViewport and glReadPixels.
#pragma once
#include <functional>
#include <string>

struct GLFWwindow;

namespace texmap {

struct WindowOptions {
    int width = 1024, height = 640;  // in screen coordinates
    std::string title = "Texmap Labs";
    bool vsync = true;
};

class Window {
  public:
    explicit Window(const WindowOptions& options);  // throws Error without a display
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    bool shouldClose() const;
    void close();
    void swapBuffers();
    // Sleeps until an event arrives or `seconds` pass: an idle window costs nothing.
    void waitEvents(double seconds);
    void framebufferSize(int& width, int& height) const;
    GLFWwindow* handle() const { return window_; }
    std::string version() const;   // GL_VERSION
    std::string renderer() const;  // GL_RENDERER

    std::function<void(int key, int action, int mods)> onKey;
    std::function<void(int button, int action, double x, double y)> onMouseButton;
    std::function<void(double x, double y)> onCursor;
    std::function<void(double dy)> onScroll;
    std::function<void(int width, int height)> onResize;  // framebuffer pixels

  private:
    GLFWwindow* window_ = nullptr;
};

// GLFW is one library per process with two kinds of user here: windows and
// hidden-window contexts (context.h). Each user takes it and gives it back;
// the last one to give it back terminates it, closing nothing another holds.
void takeGlfw();  // throws Error when there is no display to connect to
void giveBackGlfw();
// The hints for a GL 3.3 core context, as macOS accepts it too.
void hintGl33Core();

}  // namespace texmap
