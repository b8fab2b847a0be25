#include "framework/buffer.h"

#include <utility>

#include "framework/lecture_calls.h"

namespace texmap {

Buffer::Buffer(GLenum target, const void* data, size_t bytes) {
    glGenBuffers(1, &id_);
    glBindBuffer(target, id_);
    glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
}

Buffer::~Buffer() {
    if (id_) glDeleteBuffers(1, &id_);
}

Buffer::Buffer(Buffer&& o) noexcept {
    *this = std::move(o);
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteBuffers(1, &id_);
        id_ = std::exchange(o.id_, 0);
    }
    return *this;
}

VertexArray::VertexArray() {
    glGenVertexArrays(1, &id_);
    glBindVertexArray(id_);
}

VertexArray::~VertexArray() {
    if (id_) glDeleteVertexArrays(1, &id_);
}

VertexArray::VertexArray(VertexArray&& o) noexcept {
    *this = std::move(o);
}

VertexArray& VertexArray::operator=(VertexArray&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteVertexArrays(1, &id_);
        id_ = std::exchange(o.id_, 0);
    }
    return *this;
}

void VertexArray::attribute(GLuint location, const char* name, const Buffer& b, int components) {
    vertexAttribute(location, name, b.id(), components);  // lecture_calls.cpp
}

void VertexArray::indices(const Buffer& b) {
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.id());
}

}  // namespace texmap
