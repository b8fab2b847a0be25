#include "framework/framebuffer.h"

#include <cstdio>
#include <utility>
#include <vector>

#include "framework/error.h"

namespace texmap {

Framebuffer::Framebuffer(int width, int height, ColorFormat format, bool depth)
    : width_(width), height_(height), format_(format) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        throw Error("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is out of range (1 to 16384)");
    // The colour texture is bound only while it is made: whatever texture the
    // active unit held before is bound again below.
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenTextures(1, &color_);
    glBindTexture(GL_TEXTURE_2D, color_);
    const bool f = format == ColorFormat::RGBA32F;
    glTexImage2D(GL_TEXTURE_2D, 0, f ? GL_RGBA32F : GL_RGBA8, width, height, 0, GL_RGBA,
                 f ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
    glBindTexture(GL_TEXTURE_2D, GLuint(previous));
    if (depth) {
        glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    }
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        release();
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", status);
        throw Error(std::string("framebuffer incomplete (status ") + hex + ")" +
                    (kWebGl && f ? ": WebGL 2 draws into float images only with EXT_color_buffer_float" : ""));
    }
    glViewport(0, 0, width, height);
    TEXMAP_GL_CHECK();
}

Framebuffer::~Framebuffer() {
    release();
}

void Framebuffer::release() {
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    if (color_) glDeleteTextures(1, &color_);
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    fbo_ = color_ = depth_ = 0;
}

Framebuffer::Framebuffer(Framebuffer&& o) noexcept {
    *this = std::move(o);
}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
    if (this != &o) {
        release();
        fbo_ = std::exchange(o.fbo_, 0);
        color_ = std::exchange(o.color_, 0);
        depth_ = std::exchange(o.depth_, 0);
        width_ = o.width_, height_ = o.height_, format_ = o.format_;
    }
    return *this;
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

static Image readBound(int width, int height, bool isFloat) {
    Image image(width, height, 4, isFloat);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (isFloat) {
        glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, image.pixels.data());
    } else {
        std::vector<unsigned char> bytes(image.pixels.size());
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        for (size_t i = 0; i < bytes.size(); ++i) image.pixels[i] = unorm8ToFloat(bytes[i]);
    }
    TEXMAP_GL_CHECK();
    // glReadPixels starts at the bottom row; image files start at the top.
    return flipRows(image);
}

Image Framebuffer::read() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    return readBound(width_, height_, format_ == ColorFormat::RGBA32F);
}

void Framebuffer::blitTo(GLuint target) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
}

Image readPixels(int width, int height) {
    return readBound(width, height, false);
}

}  // namespace texmap
