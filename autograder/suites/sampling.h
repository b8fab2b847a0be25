// sampling.h: GL's sampling rules in double precision, as the GL 4.6 core
// spec (section 8.14) states them: wrapping, NEAREST, LINEAR, the level of
// detail and LINEAR_MIPMAP_LINEAR. The function suites' expected values come
// from here, and the framework's own tests check the renderer against it.
// Textures are texel-code chains (procedural.h): each texel's value is its
// own coordinates and level, so a result names the texels it came from.
#pragma once
#include <glm/glm.hpp>

namespace texmap::sampling {

enum Wrap { kRepeat = 0x2901, kMirroredRepeat = 0x8370, kClampToEdge = 0x812F, kClampToBorder = 0x812D };

long floorMod(long i, long n);
long wrapIndex(long i, long size, int mode);  // -1: the border
int levelWidth(int size0, int level);         // max(1, floor(size0 / 2^level))

// The texel-code value of texel (i, j) of `level` in a chain whose level 0 is w x h.
glm::dvec4 texelCode(long i, long j, int level, int w, int h);

struct CodeTexture {
    int width, height;
    glm::dvec4 border;
    int lastLevel() const;
};

glm::dvec4 nearest(const CodeTexture& t, glm::dvec2 uv, int level, glm::ivec2 wrap);
glm::dvec4 bilinear(const CodeTexture& t, glm::dvec2 uv, int level, glm::ivec2 wrap);
double levelOfDetail(glm::dvec2 dx, glm::dvec2 dy, glm::ivec2 size, double bias);
glm::dvec4 trilinear(const CodeTexture& t, glm::dvec2 uv, double lambda, int lastLevel, glm::ivec2 wrap);

}  // namespace texmap::sampling
