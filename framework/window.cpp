#include "framework/window.h"

#include "framework/gl.h"  // before GLFW, which must not pull in a system GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>

#include "framework/error.h"

namespace texmap {

static Window* self(GLFWwindow* w) {
    return static_cast<Window*>(glfwGetWindowUserPointer(w));
}

static int glfwUsers = 0;

void takeGlfw() {
    if (glfwUsers++ > 0) return;
    glfwSetErrorCallback([](int, const char* message) { std::fprintf(stderr, "glfw: %s\n", message); });
    if (!glfwInit()) {
        glfwUsers = 0;
        throw Error("cannot open a window: no display (set DISPLAY, or render headlessly)");
    }
}

void giveBackGlfw() {
    if (glfwUsers > 0 && --glfwUsers == 0) glfwTerminate();
}

void hintGl33Core() {
    glfwDefaultWindowHints();
#ifdef __EMSCRIPTEN__
    // The browser's GLFW gives a WebGL 2 canvas for an OpenGL ES 3 context.
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    return;
#endif
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // macOS refuses core without it
#ifndef NDEBUG
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
#endif
}

Window::Window(const WindowOptions& o) {
    takeGlfw();
    hintGl33Core();
#ifdef GLFW_SCALE_TO_MONITOR  // GLFW 3.3; the browser's GLFW is older and scales by the page
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
#endif
    window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
    if (!window_) {
        giveBackGlfw();
        throw Error("cannot create a window with an OpenGL 3.3 core context");
    }
    glfwMakeContextCurrent(window_);
    try {
        loadGl(reinterpret_cast<GetProcAddress>(glfwGetProcAddress), "window");
    } catch (...) {
        glfwDestroyWindow(window_);  // no destructor runs for a constructor that throws
        giveBackGlfw();
        throw;
    }
    glfwSwapInterval(o.vsync ? 1 : 0);
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (self(w)->onKey) self(w)->onKey(key, action, mods);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
        double x, y;
        glfwGetCursorPos(w, &x, &y);
        if (self(w)->onMouseButton) self(w)->onMouseButton(button, action, x, y);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
        if (self(w)->onCursor) self(w)->onCursor(x, y);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
        if (self(w)->onScroll) self(w)->onScroll(dy);
    });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int width, int height) {
        if (self(w)->onResize) self(w)->onResize(width, height);
    });
}

Window::~Window() {
    glfwDestroyWindow(window_);
    giveBackGlfw();
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_);
}
void Window::close() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void Window::swapBuffers() {
    glfwSwapBuffers(window_);
}
void Window::waitEvents(double seconds) {
    glfwWaitEventsTimeout(seconds);
}
void Window::framebufferSize(int& w, int& h) const {
    glfwGetFramebufferSize(window_, &w, &h);
}
std::string Window::version() const {
    return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}
std::string Window::renderer() const {
    return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace texmap
