// Lab 1's function test cases: the input grids (with the extreme cases:
// negative and huge coordinates, exact texel edges, 1x1 and non-power-of-two
// textures) and the expected values from GL's rules (sampling.h). The
// suites' signatures are in autograder/suites/01-filters.cpp.
#include <cmath>
#include <limits>

#include "autograder/functions.h"
#include "autograder/reference/sampling.h"
#include "autograder/suites/code_textures.h"

namespace texmap {
namespace {

using namespace sampling;
using codes::kBorder, codes::kTextures, codes::kWraps, codes::wrapName;
using codes::kClampToBorder, codes::kClampToEdge, codes::kMirroredRepeat, codes::kRepeat;

// With the stiff ones: a hair below 0 (-1e-9, where fract() gives 1 in float)
// and below 1 (1 - 2^-24), and k + 37.5/256 far out (2^17 + 37.5/256 is not a
// float: the case asks for the texel of the float the probe is given, which
// is what GL samples too).
const float kCoords[] = {-10000.3f,
                         -2.3f,
                         -1.0f,
                         -0.5f,
                         -0.03f,
                         -1e-9f,
                         0.0f,
                         0.02f,
                         0.25f,
                         0.3f,
                         0.5f,
                         0.77f,
                         0.999f,
                         0.99999994f,
                         1.0f,
                         1.3f,
                         2.71f,
                         1.0f + 37.5f / 256,
                         131072.0f + 37.5f / 256,
                         10000.6f};

// How far a float computation of uv * size may stray, in texels.
double slack(double a) {
    return 1e-6 + 8 * std::fabs(a) * std::ldexp(1.0, -23);
}

std::string wrapGroup(long i, long size, int mode) {
    bool inside = i >= 0 && i < size;
    if (mode == kClampToBorder && !inside) return "border (-1)";
    if (std::labs(i) >= 10000) return "far i";
    if (inside) return "i inside 0..size-1";
    return i < 0 ? "negative i" : "i >= size";
}

std::vector<FunctionCase> wrapCases() {
    std::vector<FunctionCase> out;
    for (long size : {1L, 2L, 3L, 5L, 8L, 100L})
        for (long i : {-2 * size - 1, -size - 1, -size, -size + 1, -1L, 0L, 1L, size - 1, size, size + 1, 2 * size,
                       2 * size + 1, 10000L, -10000L, 12345L, -12347L})
            for (int mode : kWraps) {
                FunctionCase c;
                c.in = {int(i), int(size), mode};
                c.expected = {wrapIndex(i, size, mode)};
                c.call = format("wrapIndex(%ld, %ld, %s)", i, size, wrapName(mode).c_str());
                c.group = wrapGroup(i, size, mode);
                out.push_back(std::move(c));
            }
    return out;
}

// Which group a sampler case is in; the first that applies: a 1x1 texture,
// far coordinates, the stiff point of the filter (a texel edge for NEAREST,
// a texel centre for LINEAR), the non-power-of-two texture, outside [0, 1].
std::string samplerGroup(const CodeTexture& t, float u, float v, double a, double b, bool linear) {
    auto far = [](float x) { return std::fabs(x) >= 100; };
    auto whole = [](double x) { return x == std::floor(x); };
    if (t.width == 1) return "1x1 texture";
    if (far(u) || far(v)) return "far coordinates";
    if (!linear && (whole(a) || whole(b))) return "exactly on texel edges";
    if (linear && (whole(a - 0.5) || whole(b - 0.5))) return "on texel centres";
    if (t.width != t.height) return "non-power-of-two size";
    if (u < 0 || v < 0 || u > 1 || v > 1) return "outside [0, 1]";
    return "inside [0, 1]";
}

std::vector<FunctionCase> samplerCases(bool linear) {
    std::vector<FunctionCase> out;
    for (int k = 0; k < 3; ++k)
        for (int level = 0; level <= kTextures[k].lastLevel(); ++level)
            for (int ws : kWraps)
                for (int wt : kWraps)
                    for (float u : kCoords)
                        for (float v : kCoords) {
                            const CodeTexture& t = kTextures[k];
                            double a = double(u) * levelWidth(t.width, level),
                                   b = double(v) * levelWidth(t.height, level);
                            if (!linear) {
                                // Keep a nearest case only where float arithmetic cannot round it
                                // across a texel edge: exactly on an edge (exact products), or
                                // at least 1/32 texel away from one.
                                auto safe = [](double x, float uf, int w) {
                                    double f = x - std::floor(x);
                                    bool exact = double(uf * float(w)) == x;
                                    return exact || std::min(f, 1 - f) >= 1.0 / 32;
                                };
                                if (!safe(a, u, levelWidth(t.width, level)) || !safe(b, v, levelWidth(t.height, level)))
                                    continue;
                            }
                            FunctionCase c;
                            glm::ivec2 wrap(ws, wt);
                            c.in = {k, glm::vec2(u, v), level, wrap, kBorder};
                            c.expected = {linear ? bilinear(t, {u, v}, level, wrap) : nearest(t, {u, v}, level, wrap)};
                            // Codes are stored as floats: (i + 0.5) / 7 is not exact.
                            c.tolerance = 1e-6 + (linear ? slack(a) + slack(b) : 0);
                            c.call = format("%s(%dx%d texture, uv = (%.7g, %.7g), level %d, wrap (%s, %s))",
                                            linear ? "sampleBilinear" : "sampleNearest", t.width, t.height, u, v, level,
                                            wrapName(ws).c_str(), wrapName(wt).c_str());
                            c.group = samplerGroup(t, u, v, a, b, linear);
                            out.push_back(std::move(c));
                        }
    return out;
}

std::vector<FunctionCase> lodCases() {
    std::vector<FunctionCase> out;
    const glm::vec4 derivatives[] = {{0, 0, 0, 0},
                                     {1.0f / 64, 0, 0, 1.0f / 64},
                                     {0, 1.0f / 8, 0, 0},
                                     {0.125f, 0.125f, 0, 0},
                                     {-1.0f / 16, 1.0f / 32, 0.01f, -0.02f},
                                     {1e-8f, 0, 0, 1e-8f},
                                     {3, 0, 0, 0.5f},
                                     {1e4f, 0, 0, 1e4f},
                                     {0, 0, 0.5f, 0.5f},
                                     {-2, -2, 2, 2},
                                     glm::vec4(std::numeric_limits<float>::quiet_NaN()),
                                     {INFINITY, 0, 0, 0},
                                     {0, -INFINITY, 0.25f, 0},
                                     glm::vec4(INFINITY)};
    const glm::ivec2 sizes[] = {{8, 8}, {7, 5}, {1, 1}, {1024, 1}};
    for (const glm::vec4& d : derivatives)
        for (glm::ivec2 size : sizes)
            for (float bias : {0.0f, 0.5f, -1.0f}) {
                FunctionCase c;
                c.in = {glm::vec2(d.x, d.y), glm::vec2(d.z, d.w), size, bias};
                c.expected = {levelOfDetail({d.x, d.y}, {d.z, d.w}, size, bias)};
                c.tolerance = 1e-4;
                c.call = format("levelOfDetail(uvDx = (%g, %g), uvDy = (%g, %g), size = (%d, %d), bias = %g)", d.x, d.y,
                                d.z, d.w, size.x, size.y, bias);
                c.group = std::isnan(d.x)                      ? "not-a-number footprint"
                          : std::isinf(d.x) || std::isinf(d.y) ? "infinite footprint"
                          : d == glm::vec4(0)                  ? "zero footprint"
                          : bias != 0                          ? "with a bias"
                                                               : "ordinary footprints";
                out.push_back(std::move(c));
            }
    return out;
}

std::vector<FunctionCase> trilinearCases() {
    std::vector<FunctionCase> out;
    const float coords[] = {-2.3f, -0.03f, 0.0f, 0.3f, 0.5f, 0.999f, 1.3f, 10000.6f};
    for (int k = 0; k < 3; ++k)
        for (float lambda : {-1.0f, -0.5f, 0.0f, 0.3f, 1.0f, 1.5f, 2.75f, 3.0f, 10.0f})
            for (int w : kWraps)
                for (float u : coords)
                    for (float v : coords) {
                        const CodeTexture& t = kTextures[k];
                        int last = t.lastLevel();
                        FunctionCase c;
                        c.in = {k, glm::vec2(u, v), lambda, last, glm::ivec2(w, w), kBorder};
                        c.expected = {trilinear(t, {u, v}, lambda, last, {w, w})};
                        c.tolerance = 1e-6 + 2 * (slack(double(u) * t.width) + slack(double(v) * t.height));
                        c.call = format(
                            "sampleTrilinear(%dx%d texture, uv = (%.7g, %.7g), lambda %g, lastLevel %d, wrap %s)",
                            t.width, t.height, u, v, lambda, last, wrapName(w).c_str());
                        c.group = t.width == 1           ? "1x1 texture"
                                  : lambda <= 0          ? "lambda <= 0"
                                  : lambda > float(last) ? "lambda past lastLevel"
                                                         : "lambda between levels";
                        out.push_back(std::move(c));
                    }
    return out;
}

const bool registered = [] {
    registerCaseGenerator("01-filters", "L1.1", wrapCases);
    registerCaseGenerator("01-filters", "L1.2", [] { return samplerCases(false); });
    registerCaseGenerator("01-filters", "L1.3", [] { return samplerCases(true); });
    registerCaseGenerator("01-filters", "L1.4", lodCases);
    registerCaseGenerator("01-filters", "L1.5", trilinearCases);
    return true;
}();

}  // namespace
}  // namespace texmap
