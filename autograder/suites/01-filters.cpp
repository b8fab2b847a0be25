// Lab 1's function tests as the student sees them: each function's GLSL
// signature and the texel-code textures its sampler input reads. Their cases
// and expected values are the references' (autograder/reference/), or, in a
// student copy, the visible cases export-student recorded.
#include <cmath>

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

// A bilinear case's two weights: how far uv lies past the texel centre
// below it, along s and along t, at the case's level (in: t, uv, level, ...).
glm::dvec2 weightsOf(const std::vector<Value>& in) {
    const codes::CodeTexture& t = codes::kTextures[size_t(in[0].v[0])];
    int level = int(in[2].v[0]);
    glm::dvec2 size(codes::levelWidth(t.width, level), codes::levelWidth(t.height, level));
    glm::dvec2 x = glm::dvec2(in[1].v[0], in[1].v[1]) * size - 0.5;
    return x - glm::floor(x);
}

const bool registered = [] {
    const std::string args = "(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border)";
    FunctionSuite wrap = suite("L1.1", "int wrapIndex(int i, int size, int mode)");
    wrap.checks = {{"your index is outside the row, 0 to size - 1", "",
                    [](const std::vector<Value>& in, const std::vector<double>& out) {
                        return out[0] >= 0 && out[0] < in[1].v[0];
                    }}};
    for (int mode : codes::kWraps)
        wrap.conditions.push_back({"the mode is " + codes::wrapName(mode),
                                   [mode](const std::vector<Value>& in) { return in[2].v[0] == mode; }});
    wrap.conditions.push_back({"i is negative", [](const std::vector<Value>& in) { return in[0].v[0] < 0; }});
    registerFunctionSuite(wrap);
    FunctionSuite nearest = samplerSuite(suite("L1.2", "vec4 sampleNearest" + args));
    nearest.show = codes::describeTexel;  // one texel: say which (blends read better as plain vec4s)
    registerFunctionSuite(nearest);
    FunctionSuite bilinear = samplerSuite(suite("L1.3", "vec4 sampleBilinear" + args));
    bilinear.conditions = {
        // Which weights go wrong: only where s and t differ (a weight of one
        // axis used for the other), or only off the plain ones (not linear).
        {"the weights along s and t differ (uv sits at different places between texel centres along the two "
         "axes)",
         [](const std::vector<Value>& in) {
             glm::dvec2 w = weightsOf(in);
             return std::fabs(w.x - w.y) > 1e-6;
         }},
        {"uv lies neither on a texel centre nor halfway between two, along s or t (a weight other than 0, 1/2 "
         "or 1)",
         [](const std::vector<Value>& in) {
             glm::dvec2 w = weightsOf(in);
             auto plain = [](double a) { return std::fabs(a) < 1e-6 || std::fabs(a - 0.5) < 1e-6; };
             return !plain(w.x) || !plain(w.y);
         }}};
    registerFunctionSuite(bilinear);
    registerFunctionSuite(suite("L1.4", "float levelOfDetail(vec2 uvDx, vec2 uvDy, ivec2 size, float bias)"));
    registerFunctionSuite(samplerSuite(suite(
        "L1.5", "vec4 sampleTrilinear(sampler2D t, vec2 uv, float lambda, int lastLevel, ivec2 wrap, vec4 border)")));
    return true;
}();

}  // namespace
}  // namespace texmap
