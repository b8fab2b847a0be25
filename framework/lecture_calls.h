// lecture_calls.h: the GL calls of the lecture's section 1.1 ("Textures in
// WebGL"), each in one function of lecture_calls.cpp, a file to read top to
// bottom beside the lecture. A scene's textures, meshes and sampler uniforms
// are set up through here and no other way, so for a scene what the file
// shows is what runs (the window's own display and the grader's probes make
// calls of their own).
//
// While a GlCallLog is being recorded into, each call is also written down
// with its real names and values: `texmap render ... --trace-gl` and the
// window's "GL calls" panel show them. Otherwise the cost is one test of a
// null pointer per call.
#pragma once
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "framework/gl.h"

namespace texmap {

struct GlCallLog {
    std::vector<std::string> calls;  // "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)"
};

// Records every call below into `log` while it lives, then restores whatever
// was being recorded before (nothing, usually).
class RecordGlCalls {
  public:
    explicit RecordGlCalls(GlCallLog& log);
    ~RecordGlCalls();
    RecordGlCalls(const RecordGlCalls&) = delete;
    RecordGlCalls& operator=(const RecordGlCalls&) = delete;

  private:
    GlCallLog* previous_;
};

GLuint createTexture2D();  // a new texture name, bound to GL_TEXTURE_2D
void bindTexture2D(GLuint texture);
void uploadTexels(GLint level, bool isFloat, int width, int height, const void* rgba);
void setMaxLevel(int last);
void generateMipmaps();
void setFilters(GLenum minFilter, GLenum magFilter);
void setWraps(GLenum wrapS, GLenum wrapT, const glm::vec4& border);
void setLodBias(float bias);
void setAnisotropy(float anisotropy);  // only where the driver has the extension
// Texture unit `unit` holds `texture` with sampler object `sampler` (0:
// none), and the shader's sampler uniform `name` (at `location`) reads from
// that unit. `target`: GL_TEXTURE_2D, or GL_TEXTURE_CUBE_MAP for lab 3's cube map.
void bindToUnit(GLuint unit, GLuint texture, GLuint sampler, GLint location, const char* name,
                GLenum target = GL_TEXTURE_2D);
// Vertex attribute `location` (`name` in lab.vert) reads `components`
// floats per vertex from `buffer`: the texture coordinates among them.
void vertexAttribute(GLuint location, const char* name, GLuint buffer, int components);

// GL_LINEAR_MIPMAP_LINEAR for 0x2703, and so on for the values these calls
// take; the number in hex for any other.
const char* glEnumName(GLenum value);

}  // namespace texmap
