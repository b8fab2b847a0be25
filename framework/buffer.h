// buffer.h: vertex data on the GPU. A Buffer is one glGenBuffers name; a
// VertexArray records which buffer feeds which attribute. Texture
// coordinates go in "just like points": one more attribute array.
#pragma once
#include <cstddef>
#include <vector>

#include "framework/gl.h"

namespace texmap {

class Buffer {
  public:
    Buffer() = default;
    // glBufferData(target, bytes, data, GL_STATIC_DRAW); leaves it bound to target.
    Buffer(GLenum target, const void* data, size_t bytes);
    template <class T>
    Buffer(GLenum target, const std::vector<T>& data) : Buffer(target, data.data(), data.size() * sizeof(T)) {}
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    GLuint id() const { return id_; }

  private:
    GLuint id_ = 0;
};

class VertexArray {
  public:
    VertexArray();  // glGenVertexArrays and glBindVertexArray
    ~VertexArray();
    VertexArray(VertexArray&& other) noexcept;
    VertexArray& operator=(VertexArray&& other) noexcept;
    VertexArray(const VertexArray&) = delete;
    VertexArray& operator=(const VertexArray&) = delete;
    void bind() const { glBindVertexArray(id_); }
    GLuint id() const { return id_; }

    // With this VAO bound: buffer `b` feeds attribute `location`, `components`
    // floats per vertex, tightly packed.
    void attribute(GLuint location, const char* name, const Buffer& b, int components);
    // With this VAO bound: the index buffer, remembered by the VAO.
    void indices(const Buffer& b);

  private:
    GLuint id_ = 0;
};

}  // namespace texmap
