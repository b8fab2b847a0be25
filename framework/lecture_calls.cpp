// The lecture's section 1.1 as the framework runs it. Read it top to bottom:
// create and bind a texture, upload its texels, build its mipmaps, choose its
// filters and wrapping, bind it to a unit a sampler uniform reads, and feed
// the texture coordinates to the vertex shader. Each function also writes
// its call into the log being recorded, if any (lecture_calls.h).
#include "framework/lecture_calls.h"

#include <cstdarg>
#include <cstdio>

namespace texmap {

static GlCallLog* recording = nullptr;

__attribute__((format(printf, 1, 2))) static void note(const char* format, ...) {
    char line[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    recording->calls.push_back(line);
}

// 1.1: a texture object, made current on GL_TEXTURE_2D so the calls below
// apply to it.
GLuint createTexture2D() {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    if (recording) {
        note("glGenTextures(1, &texture) -> %u", texture);
        note("glBindTexture(GL_TEXTURE_2D, %u)", texture);
    }
    return texture;
}

void bindTexture2D(GLuint texture) {
    glBindTexture(GL_TEXTURE_2D, texture);
    if (recording) note("glBindTexture(GL_TEXTURE_2D, %u)", texture);
}

// 1.1, the texels onto the graphics card: internalFormat is how
// the card stores them, format and type how pixelData holds them. Rows of
// RGBA bytes are 4-byte aligned anyway; the alignment is stated because its
// default of 4 is what shears an RGB image.
void uploadTexels(GLint level, bool isFloat, int width, int height, const void* rgba) {
    const GLenum internalFormat = isFloat ? GL_RGBA32F : GL_RGBA8, type = isFloat ? GL_FLOAT : GL_UNSIGNED_BYTE;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, level, GLint(internalFormat), width, height, 0, GL_RGBA, type, rgba);
    if (recording) {
        note("glPixelStorei(GL_UNPACK_ALIGNMENT, 1)");
        note("glTexImage2D(GL_TEXTURE_2D, %d, %s, %d, %d, 0, GL_RGBA, %s, pixelData)", level,
             glEnumName(internalFormat), width, height, glEnumName(type));
    }
}

// The levels that exist and no more: a texture is complete only when every
// level up to this one is there.
void setMaxLevel(int last) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, last);
    if (recording) note("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, %d)", last);
}

// 1.1, mipmaps (the filter it comes back to): the *_MIPMAP_* min filters read a chain of
// ever smaller copies, which the driver builds from level 0.
void generateMipmaps() {
    glGenerateMipmap(GL_TEXTURE_2D);
    if (recording) note("glGenerateMipmap(GL_TEXTURE_2D)");
}

// 1.1: MIN where a pixel covers many texels (far away), MAG where a texel
// covers many pixels (close up).
void setFilters(GLenum minFilter, GLenum magFilter) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(magFilter));
    if (recording) {
        note("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, %s)", glEnumName(minFilter));
        note("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, %s)", glEnumName(magFilter));
    }
}

// 1.1: what a texture coordinate outside 0 to 1 reads, per axis; the border
// colour is what GL_CLAMP_TO_BORDER reads there.
void setWraps(GLenum wrapS, GLenum wrapT, const glm::vec4& border) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrapT));
    if (!webGlRules()) glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &border[0]);
    if (recording) {
        note("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, %s)", glEnumName(wrapS));
        note("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, %s)", glEnumName(wrapT));
        if (webGlRules())
            note("(no GL_TEXTURE_BORDER_COLOR: WebGL 2 has no border colour)");
        else
            note("glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, {%g, %g, %g, %g})", border.r, border.g,
                 border.b, border.a);
    }
}

// Beyond 1.1: added to the level of detail before a mip level is chosen
// (positive: blurrier, negative: sharper and more aliased).
void setLodBias(float bias) {
    if (webGlRules()) {
        if (recording && bias != 0) note("(no GL_TEXTURE_LOD_BIAS %g: WebGL 2 has no LOD bias)", bias);
        return;
    }
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, bias);
    if (recording) note("glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, %g)", bias);
}

// Beyond 1.1: up to this many samples along a footprint's long axis, for
// surfaces seen at a grazing angle.
void setAnisotropy(float anisotropy) {
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, anisotropy);
    if (recording) note("glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, %g)", anisotropy);
}

// 1.1, tex1 bound to a texture: the unit is chosen, the texture bound on it, and the
// sampler uniform told which unit to read (a unit number, not a texture).
// Beyond 1.1, a sampler object on the unit: 0 leaves the texture's own
// filters and wraps (above) in force; another overrides them. The steps where
// your GLSL does the filtering bind one that reads single texels.
void bindToUnit(GLuint unit, GLuint texture, GLuint sampler, GLint location, const char* uniform, GLenum target) {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(target, texture);
    glBindSampler(unit, sampler);
    glUniform1i(location, GLint(unit));
    if (recording) {
        note("glActiveTexture(GL_TEXTURE%u)", unit);
        note("glBindTexture(%s, %u)", glEnumName(target), texture);
        note(sampler ? "glBindSampler(%u, %u)  // overrides the texture's filters and wraps"
                     : "glBindSampler(%u, %u)  // none: the texture's own filters and wraps",
             unit, sampler);
        note("glUniform1i(glGetUniformLocation(program, \"%s\"), %u)", uniform, unit);
    }
}

// The points' buffer, as before, and beside it one of texture coordinates:
// an attribute per vertex that the rasterizer interpolates for each fragment.
void vertexAttribute(GLuint location, const char* attribute, GLuint buffer, int components) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
    if (recording) {
        note("glBindBuffer(GL_ARRAY_BUFFER, %u)", buffer);
        note("glEnableVertexAttribArray(%u)  // %s", location, attribute);
        note("glVertexAttribPointer(%u, %d, GL_FLOAT, GL_FALSE, 0, 0)  // %s", location, components, attribute);
    }
}

RecordGlCalls::RecordGlCalls(GlCallLog& log) : previous_(recording) {
    recording = &log;
}
RecordGlCalls::~RecordGlCalls() {
    recording = previous_;
}

const char* glEnumName(GLenum value) {
    switch (value) {
        // clang-format off
#define NAME(e) case e: return #e;
        NAME(GL_NEAREST)
        NAME(GL_LINEAR)
        NAME(GL_NEAREST_MIPMAP_NEAREST)
        NAME(GL_LINEAR_MIPMAP_NEAREST)
        NAME(GL_NEAREST_MIPMAP_LINEAR)
        NAME(GL_LINEAR_MIPMAP_LINEAR)
        NAME(GL_REPEAT)
        NAME(GL_MIRRORED_REPEAT)
        NAME(GL_CLAMP_TO_EDGE)
        NAME(GL_CLAMP_TO_BORDER)
        NAME(GL_RGBA8)
        NAME(GL_RGBA32F)
        NAME(GL_UNSIGNED_BYTE)
        NAME(GL_FLOAT)
        NAME(GL_TEXTURE_2D)
        NAME(GL_TEXTURE_CUBE_MAP)
#undef NAME
        // clang-format on
    }
    // Four at a time, so one call's arguments can each have one.
    static char hex[4][16];
    static int next = 0;
    char* text = hex[next++ % 4];
    std::snprintf(text, 16, "0x%04X", value);
    return text;
}

}  // namespace texmap
