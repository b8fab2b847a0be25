// sampling.h: GL's sampling rules in double precision, as the GL 4.6 core
// spec (section 8.14) states them: wrapping, NEAREST, LINEAR, the level of
// detail and LINEAR_MIPMAP_LINEAR. The function suites' expected values come
// from here. These are lab 1's answers: autograder/reference/ stays in the
// instructor's repository and is never exported.
// Textures are texel-code chains (code_textures.h).
#pragma once
#include <glm/glm.hpp>

#include "autograder/suites/code_textures.h"

namespace texmap::sampling {

using codes::CodeTexture;
using codes::levelWidth;

long floorMod(long i, long n);
long wrapIndex(long i, long size, int mode);  // -1: the border

// The texel-code value of texel (i, j) of `level` in a chain whose level 0 is w x h.
glm::dvec4 texelCode(long i, long j, int level, int w, int h);

glm::dvec4 nearest(const CodeTexture& t, glm::dvec2 uv, int level, glm::ivec2 wrap);
glm::dvec4 bilinear(const CodeTexture& t, glm::dvec2 uv, int level, glm::ivec2 wrap);
double levelOfDetail(glm::dvec2 dx, glm::dvec2 dy, glm::ivec2 size, double bias);
glm::dvec4 trilinear(const CodeTexture& t, glm::dvec2 uv, double lambda, int lastLevel, glm::ivec2 wrap);

}  // namespace texmap::sampling
