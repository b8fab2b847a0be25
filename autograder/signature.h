// signature.h: a student function's GLSL signature, and values of its types.
//
// A function suite declares the function it tests exactly as the student
// file writes it, "vec4 sampleNearest(sampler2D t, vec2 uv, int level, ivec2
// wrap, vec4 border)", and the probe that calls it is generated from that
// (probe.h). Inputs are the parameters that are not `out`; outputs are the
// return value (unless void), then each `out` parameter, in order.
//
// Every value travels as floats in the probe's textures: ints are exact up to
// 2^24, a bool is 0 or 1, a sampler2D's value picks one of the textures the
// suite binds, matrices go column by column as GLSL's constructors take them.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace texmap {

enum class GlslType { Void, Float, Int, Bool, Vec2, Vec3, Vec4, IVec2, IVec3, IVec4, Mat3, Mat4, Sampler2D };

const char* glslName(GlslType t);
int componentCount(GlslType t);  // floats a value of this type takes: 1, 2, 3, 4, 9 or 16 (0 for void)
bool isIntegral(GlslType t);     // int, bool, ivecN and sampler2D: compared exactly

struct GlslParam {
    GlslType type;
    std::string name;
    bool out = false;  // `out` (or `inout`, which is also read: then it is an input as well)
    bool in = true;
};

struct Signature {
    GlslType returns = GlslType::Void;
    std::string name;
    std::vector<GlslParam> params;
    std::string text;  // as declared
    std::vector<GlslType> inputs() const;
    std::vector<GlslType> outputs() const;
    std::vector<std::string> outputNames() const;  // "" for the return value
};

// Throws Error naming the text for anything outside the types above.
Signature parseSignature(const std::string& text);

// One value of any of those types, as doubles.
struct Value {
    std::vector<double> v;
    Value() = default;
    Value(double x) : v{x} {}
    Value(float x) : v{double(x)} {}
    Value(int x) : v{double(x)} {}
    Value(long x) : v{double(x)} {}
    Value(bool x) : v{x ? 1.0 : 0.0} {}
    template <glm::length_t L, class T, glm::qualifier Q>
    Value(const glm::vec<L, T, Q>& x) {
        for (glm::length_t i = 0; i < L; ++i) v.push_back(double(x[i]));
    }
    template <glm::length_t C, glm::length_t R, class T, glm::qualifier Q>
    Value(const glm::mat<C, R, T, Q>& m) {
        for (glm::length_t c = 0; c < C; ++c)
            for (glm::length_t r = 0; r < R; ++r) v.push_back(double(m[c][r]));
    }
};

// How a value reads in a message: "7", "true", "(0.25, 0.5)", "mat3((1, 0, 0), ...)".
std::string showValue(GlslType type, const double* v);

}  // namespace texmap
