// Lab 1's function tests as the student sees them: each function's GLSL
// signature and the texel-code textures its sampler input reads. Their cases
// and expected values are the references' (autograder/reference/), or, in a
// student copy, the visible cases export-student recorded.
#include <utility>

#include "autograder/functions.h"
#include "autograder/suites/code_textures.h"

namespace texmap {
namespace {

FunctionSuite suite(const char* task, const std::string& signature) {
    FunctionSuite s;
    s.lab = "01-filters", s.task = task, s.signature = signature;
    return s;
}

FunctionSuite samplerSuite(FunctionSuite s) {
    s.samplers = {std::begin(codes::kSamplers), std::end(codes::kSamplers)}, s.bind = codes::bindCodeTextures;
    return s;
}

const bool registered = [] {
    const std::string args = "(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border)";
    FunctionSuite wrap = suite("L1.1", "int wrapIndex(int i, int size, int mode)");
    wrap.checks = {{"your index is outside the row, 0 to size - 1", "",
                    [](const std::vector<Value>& in, const std::vector<double>& out) {
                        return out[0] >= 0 && out[0] < in[1].v[0];
                    }}};
    for (auto [mode, name] : {std::pair{0x2901, "REPEAT"}, std::pair{0x8370, "MIRRORED_REPEAT"},
                              std::pair{0x812F, "CLAMP_TO_EDGE"}, std::pair{0x812D, "CLAMP_TO_BORDER"}})
        wrap.conditions.push_back({std::string("the mode is ") + name,
                                   [mode = mode](const std::vector<Value>& in) { return in[2].v[0] == mode; }});
    wrap.conditions.push_back({"i is negative", [](const std::vector<Value>& in) { return in[0].v[0] < 0; }});
    registerFunctionSuite(wrap);
    FunctionSuite nearest = samplerSuite(suite("L1.2", "vec4 sampleNearest" + args));
    nearest.show = codes::describeTexel;  // one texel: say which (blends read better as plain vec4s)
    registerFunctionSuite(nearest);
    registerFunctionSuite(samplerSuite(suite("L1.3", "vec4 sampleBilinear" + args)));
    registerFunctionSuite(suite("L1.4", "float levelOfDetail(vec2 uvDx, vec2 uvDy, ivec2 size, float bias)"));
    registerFunctionSuite(samplerSuite(suite(
        "L1.5", "vec4 sampleTrilinear(sampler2D t, vec2 uv, float lambda, int lastLevel, ivec2 wrap, vec4 border)")));
    return true;
}();

}  // namespace
}  // namespace texmap
