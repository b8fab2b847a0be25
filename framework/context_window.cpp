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

#ifdef __EMSCRIPTEN__
// A page has one canvas and so one context: while the runner's window holds
// it, headless work (the page's function tests) borrows it. Each side
// assumes the state it would have alone: the grader a new context's (no
// sampler object on a unit, no blending, the default pixel store), the
// runner what it left. So the borrower starts from the first, and the
// runner gets the second back.
class BorrowedContext final : public HeadlessContext {
  public:
    explicit BorrowedContext(GLFWwindow* window) : window_(window) {
        save();
        fresh();
        readInfo("window");
    }
    ~BorrowedContext() override { restore(); }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }

  private:
    static constexpr GLuint kUnits = 16;
    static constexpr GLenum kSwitches[] = {GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST};
    GLFWwindow* window_;
    GLint samplers_[kUnits]{}, textures_[kUnits]{}, cubes_[kUnits]{}, active_ = 0, program_ = 0, vao_ = 0, buffer_ = 0,
                                                                      draw_ = 0, read_ = 0;
    GLint viewport_[4]{}, scissor_[4]{}, pack_ = 4, unpack_ = 4, row_ = 0;
    GLboolean on_[5]{}, colorMask_[4]{}, depthMask_ = GL_TRUE;

    void save() {
        glGetIntegerv(GL_ACTIVE_TEXTURE, &active_);
        for (GLuint unit = 0; unit < kUnits; ++unit) {
            glActiveTexture(GL_TEXTURE0 + unit);
            glGetIntegerv(GL_SAMPLER_BINDING, &samplers_[unit]);
            glGetIntegerv(GL_TEXTURE_BINDING_2D, &textures_[unit]);
            glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &cubes_[unit]);
        }
        glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &buffer_);
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
        glGetIntegerv(GL_VIEWPORT, viewport_);
        glGetIntegerv(GL_SCISSOR_BOX, scissor_);
        glGetIntegerv(GL_PACK_ALIGNMENT, &pack_);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack_);
        glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_);
        for (size_t i = 0; i < 5; ++i) on_[i] = glIsEnabled(kSwitches[i]);
        glGetBooleanv(GL_COLOR_WRITEMASK, colorMask_);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
    }
    static void fresh() {
        for (GLuint unit = 0; unit < kUnits; ++unit) glBindSampler(unit, 0);
        glActiveTexture(GL_TEXTURE0);
        glUseProgram(0);
        glBindVertexArray(0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        for (GLenum s : kSwitches) glDisable(s);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    }
    void restore() const {
        for (GLuint unit = 0; unit < kUnits; ++unit) {
            glActiveTexture(GL_TEXTURE0 + unit);
            glBindSampler(unit, GLuint(samplers_[unit]));
            glBindTexture(GL_TEXTURE_2D, GLuint(textures_[unit]));
            glBindTexture(GL_TEXTURE_CUBE_MAP, GLuint(cubes_[unit]));
        }
        glActiveTexture(GLenum(active_));
        glUseProgram(GLuint(program_));
        glBindVertexArray(GLuint(vao_));
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(buffer_));
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_));
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        glScissor(scissor_[0], scissor_[1], scissor_[2], scissor_[3]);
        glPixelStorei(GL_PACK_ALIGNMENT, pack_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, unpack_);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, row_);
        for (size_t i = 0; i < 5; ++i) (on_[i] ? glEnable : glDisable)(kSwitches[i]);
        glColorMask(colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
        glDepthMask(depthMask_);
    }
};
#endif

std::unique_ptr<HeadlessContext> createWindowContext() {
#ifdef __EMSCRIPTEN__
    if (GLFWwindow* current = glfwGetCurrentContext()) return std::make_unique<BorrowedContext>(current);
#endif
    return std::make_unique<HiddenWindowContext>();
}

}  // namespace texmap
