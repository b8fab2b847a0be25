// framebuffer.h: an off-screen render target, RGBA8 or RGBA32F, with a depth
// buffer only when asked for. read() returns an image with the top row first,
// the way image files and the grader expect.
#pragma once
#include "framework/gl.h"
#include "framework/image.h"

namespace texmap {

enum class ColorFormat { RGBA8, RGBA32F };

class Framebuffer {
  public:
    // Leaves the new framebuffer bound (and the viewport set); the active
    // texture unit keeps the texture it had.
    Framebuffer(int width, int height, ColorFormat format, bool depth);
    ~Framebuffer();
    Framebuffer(Framebuffer&& other) noexcept;
    Framebuffer& operator=(Framebuffer&& other) noexcept;
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    // Binds it as GL_FRAMEBUFFER and sets the viewport to cover it.
    void bind() const;
    // glReadPixels of the colour attachment; rows flipped so row 0 is the top.
    // Leaves this framebuffer bound.
    Image read() const;
    // Copies the colour pixels 1:1 into framebuffer `target` (0: a window's
    // back buffer) at its lower-left corner, and leaves `target` bound. The
    // window shows exactly the pixels the headless path reads.
    void blitTo(GLuint target) const;

    GLuint id() const { return fbo_; }
    GLuint colorTexture() const { return color_; }
    int width() const { return width_; }
    int height() const { return height_; }
    ColorFormat format() const { return format_; }
    bool hasDepth() const { return depth_ != 0; }

  private:
    GLuint fbo_ = 0, color_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
    ColorFormat format_ = ColorFormat::RGBA8;
    void release();
};

// Reads the currently bound read framebuffer (a window's back buffer, say)
// as RGBA8 with the top row first.
Image readPixels(int width, int height);

}  // namespace texmap
