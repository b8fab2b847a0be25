// code_textures.h: the textures lab 1's sampler tests read. Each texel of a
// texel-code chain (procedural.h) holds its own coordinates and level, so a
// sampler's result names the texels it came from. Shared by the suites'
// registration (binding them, reading results back) and the references.
#pragma once
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "autograder/functions.h"
#include "framework/texture.h"

namespace texmap::codes {

// GL's wrap enums, as common.glsl names them.
enum Wrap { kRepeat = 0x2901, kMirroredRepeat = 0x8370, kClampToEdge = 0x812F, kClampToBorder = 0x812D };
inline constexpr int kWraps[4] = {kRepeat, kMirroredRepeat, kClampToEdge, kClampToBorder};
// As common.glsl and a student's call write it: "MIRRORED_REPEAT".
std::string wrapName(int mode);

int levelWidth(int size0, int level);  // max(1, floor(size0 / 2^level))

struct CodeTexture {
    int width, height;
    glm::dvec4 border;
    int lastLevel() const;  // floor(log2(max(width, height)))
};

inline const glm::dvec4 kBorder(0.25, 0.5, 0.75, 0.5);  // no texel-code texel has alpha 0.5
inline const CodeTexture kTextures[3] = {{8, 8, kBorder}, {7, 5, kBorder}, {1, 1, kBorder}};
// Plain names, not a std::vector: suites read them during static
// initialization, when another file's vector may not be constructed yet.
inline constexpr const char* kSamplers[3] = {"code8x8", "code7x5", "code1x1"};

// The state the sampler probes' textures are read under: where a function
// reads them with the hardware instead of texelFetch, it cannot be right.
Sampler hostileSampler();
// The three chains on units 0..2, as the sampler probes' `t` chooses them,
// each read through one sampler object with hostileSampler()'s state.
std::shared_ptr<void> bindCodeTextures(Program& probe);
// One 8x8 level-0 code texture on unit 0, NEAREST: lab 2's lookup test.
std::shared_ptr<void> bindLookupTexture(Program& probe);
// "texel code (0.6875, 0.0625) at level 0", or "the border colour".
std::string describeTexel(const Outputs& out);

}  // namespace texmap::codes
