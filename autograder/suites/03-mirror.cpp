// Lab 3's function tests as the student sees them: signatures, the texture
// pictureColor reads, and how the matrices and the intersection are tested
// as the lab uses them. Cases and expected values: autograder/reference/,
// or the recorded visible cases.
#include "autograder/functions.h"
#include "autograder/suites/checks.h"
#include "framework/procedural.h"
#include "framework/texture.h"

namespace texmap {
namespace {

// A matrix is right when it moves what the lab moves with it: points
// (w = 1) and directions (w = 0). So the tests apply it and compare the
// four components of the result, w included.
const char* kPicture2WorldApplied =
    R"(vec4 picture2worldApplied(vec3 o, vec3 ux, vec3 uy, float w, float h, vec4 t) { return picture2world(o, ux, uy, w, h) * t; }
)";
const char* kWorld2PictureApplied =
    R"(vec4 world2pictureApplied(vec3 o, vec3 ux, vec3 uy, float w, float h, vec4 t) { return world2picture(o, ux, uy, w, h) * t; }
)";
const char* kModel2PictureApplied =
    R"(vec4 model2pictureApplied(mat4 toPicture, mat4 toWorld, vec4 t) { return model2picture(toPicture, toWorld) * t; }
)";
// On a miss only the negative s counts (xy is not used then): every miss
// reads (-1, 0, 0), whatever negative number and xy the function left.
const char* kIntersectApplied = R"(vec3 intersectApplied(vec3 p, vec3 r, mat4 model2picture) {
    vec2 xy = vec2(0.0);
    float s = intersectPicture(p, r, model2picture, xy);
    return s < 0.0 ? vec3(-1.0, 0.0, 0.0) : vec3(s, xy);
}
)";
// The probe draws each case on a 2x2 quad and reads its lower-left pixel
// (probe.h); here the other three look elsewhere on the picture, so the
// quad's screen derivatives are as large as between unrelated rays, and a
// lookup that takes its level from them reads a smaller level.
const char* kPictureColorApplied = R"(vec4 pictureColorApplied(sampler2D picture, vec2 xy) {
    vec2 elsewhere = vec2(ivec2(gl_FragCoord.xy) % 2) * 0.37;
    return pictureColor(picture, xy + elsewhere);
}
)";

// A 7x5 texel-code image (each texel holds its own coordinates and level),
// LINEAR and CLAMP_TO_EDGE as the scenes' pictures are: non-square, so x and
// y swapped or y flipped read as other texels. On unit 1 the same picture
// with all its mip levels, filtered LINEAR_MIPMAP_LINEAR: a lookup that
// lets the level come from screen derivatives reads a level above 0 there.
std::shared_ptr<void> bindPicture(Program& probe) {
    struct Both {
        Texture plain, mipmapped;
    };
    auto both = std::make_shared<Both>();
    Sampler s;
    s.minFilter = s.magFilter = GL_LINEAR;
    s.wrapS = s.wrapT = GL_CLAMP_TO_EDGE;
    Sampler levels = s;
    levels.minFilter = GL_LINEAR_MIPMAP_LINEAR;
    glActiveTexture(GL_TEXTURE1);
    both->mipmapped = createTexture(makeTexelCodeLevels(7, 5), ImageRows::AsStored, levels);
    glActiveTexture(GL_TEXTURE0);
    both->plain = createTexture(makeTexelCodeLevels(7, 5)[0], ImageRows::AsStored, s);
    probe.setIfActive("code7x5", 0);
    probe.setIfActive("code7x5mipmapped", 1);
    return both;
}

using checks::close;
using checks::vec3At;
using checks::vec3Of;

// A matrix applied to a point keeps it a point (w = 1), to a direction a
// direction (w = 0).
const OutputCheck kKeepsW{
    "your result's fourth component is not the one that went in", "",
    [](const std::vector<Value>& in, const std::vector<double>& out) { return close(out[3], in.back().v[3]); }};
const OutputCheck kUnit = checks::unitLength("your answer is not unit length");

// The law of the mirror, for r = reflectEye(n, v): r in the plane of n and
// v, at the angle to n that v makes, and unit as v is.
std::vector<OutputCheck> mirrorLaw() {
    return {checks::inThePlaneOfTheFirstTwoInputs("your r is not in the plane of n and v"),
            {"your r does not make the same angle with n as v does", "",
             [](const std::vector<Value>& in, const std::vector<double>& out) {
                 glm::dvec3 n = glm::normalize(vec3Of(in[0])), v = glm::normalize(vec3Of(in[1])), r = vec3At(out);
                 return glm::length(r) > 0 && close(glm::dot(n, glm::normalize(r)), glm::dot(n, v));
             }},
            kUnit};
}

// The hit p + s r of intersectApplied's (s, x, y): in the plane z = 0 of
// picture space, at the x and y reported.
glm::dmat4 model2pictureOf(const std::vector<Value>& in) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = in[2].v[size_t(4 * c + r)];
    return m;
}
glm::dvec4 hitInPicture(const std::vector<Value>& in, const std::vector<double>& out) {
    return model2pictureOf(in) * glm::dvec4(vec3Of(in[0]) + out[0] * vec3Of(in[1]), 1);
}
// r'_z: how the ray runs along the picture's normal, in picture space.
double towardsNormal(const std::vector<Value>& in) {
    return (model2pictureOf(in) * glm::dvec4(vec3Of(in[1]), 0)).z;
}
double pictureScale(const std::vector<Value>& in, const std::vector<double>& out) {
    glm::dvec4 q = hitInPicture(in, out);
    return std::max({1.0, std::abs(q.x), std::abs(q.y), std::abs(out[0])});
}

FunctionSuite suite(const char* task, const std::string& signature, const char* function = "",
                    const char* adapter = "") {
    FunctionSuite s;
    s.lab = "03-mirror", s.task = task, s.signature = signature, s.function = function, s.adapter = adapter;
    return s;
}

const bool registered = [] {
    FunctionSuite toWorld =
        suite("L3.1", "vec4 picture2worldApplied(vec3 o, vec3 ux, vec3 uy, float w, float h, vec4 t)", "picture2world",
              kPicture2WorldApplied);
    FunctionSuite toPicture =
        suite("L3.2", "vec4 world2pictureApplied(vec3 o, vec3 ux, vec3 uy, float w, float h, vec4 t)", "world2picture",
              kWorld2PictureApplied);
    FunctionSuite modelToPicture = suite("L3.3", "vec4 model2pictureApplied(mat4 toPicture, mat4 toWorld, vec4 t)",
                                         "model2picture", kModel2PictureApplied);
    for (FunctionSuite* s : {&toWorld, &toPicture, &modelToPicture}) {
        s->checks = {kKeepsW};
        registerFunctionSuite(*s);
    }
    FunctionSuite normal = suite("L3.4", "vec3 surfaceNormal(vec3 n)");
    normal.checks = {{"your answer is the zero vector, though n is not: every nonzero n has a direction, however short "
                      "or long it is",
                      "",
                      [](const std::vector<Value>& in, const std::vector<double>& out) {
                          return vec3Of(in[0]) == glm::dvec3(0) || vec3At(out) != glm::dvec3(0);
                      }},
                     {"your answer does not point the way n does", "",
                      [](const std::vector<Value>& in, const std::vector<double>& out) {
                          return checks::sameWay(vec3At(out), vec3Of(in[0]));
                      }},
                     kUnit};
    registerFunctionSuite(normal);
    FunctionSuite towards = suite("L3.5", "vec3 unitTowards(vec3 p, vec3 q)");
    towards.checks = {{"your answer is the zero vector, though q and p differ: q - p has a direction however short "
                       "or long it is",
                       "",
                       [](const std::vector<Value>& in, const std::vector<double>& out) {
                           return vec3Of(in[0]) == vec3Of(in[1]) || vec3At(out) != glm::dvec3(0);
                       }},
                      {"your answer does not point from p towards q", "",
                       [](const std::vector<Value>& in, const std::vector<double>& out) {
                           return checks::sameWay(vec3At(out), vec3Of(in[1]) - vec3Of(in[0]));
                       }},
                      kUnit};
    registerFunctionSuite(towards);
    FunctionSuite highlight = suite("L3.6", "float specular(vec3 n, vec3 l, vec3 v, float alpha)");
    highlight.checks = {{"your value is outside [0, 1], where a cosine raised to a power lies", "",
                         [](const std::vector<Value>&, const std::vector<double>& out) {
                             return out[0] >= -1e-6 && out[0] <= 1 + 1e-6;
                         }}};
    registerFunctionSuite(highlight);
    FunctionSuite mirror = suite("L3.7", "vec3 reflectEye(vec3 n, vec3 v)");
    mirror.checks = mirrorLaw();
    registerFunctionSuite(mirror);
    FunctionSuite hit = suite("L3.8", "vec3 intersectApplied(vec3 p, vec3 r, mat4 model2picture)", "intersectPicture",
                              kIntersectApplied);
    hit.packed = true;
    hit.checks = {{"you report a miss, and the ray does meet the picture", "",
                   [](const std::vector<Value>&, const std::vector<double>& out) { return out[0] >= 0; }},
                  {"the point p + s r for your s is not in the picture's plane", "",
                   [](const std::vector<Value>& in, const std::vector<double>& out) {
                       return out[0] >= 0 && std::abs(hitInPicture(in, out).z) <= 1e-4 * pictureScale(in, out);
                   }},
                  {"your xy is not where the point p + s r for your s lies on the picture", "",
                   [](const std::vector<Value>& in, const std::vector<double>& out) {
                       glm::dvec4 q = hitInPicture(in, out);
                       double scale = 1e-4 * pictureScale(in, out);
                       return out[0] >= 0 && std::abs(q.x - out[1]) <= scale && std::abs(q.y - out[2]) <= scale;
                   }}};
    hit.conditions = {{"the ray meets the picture's plane from the side its normal points to (r'_z < 0)",
                       [](const std::vector<Value>& in) { return towardsNormal(in) < 0; }},
                      {"the ray meets the picture's plane from behind, the side away from its normal (r'_z > 0)",
                       [](const std::vector<Value>& in) { return towardsNormal(in) > 0; }}};
    registerFunctionSuite(hit);
    FunctionSuite color =
        suite("L3.9", "vec4 pictureColorApplied(sampler2D picture, vec2 xy)", "pictureColor", kPictureColorApplied);
    color.samplers = {"code7x5", "code7x5mipmapped"}, color.bind = bindPicture;
    color.checks = {
        {"your colour comes from a level above 0 (the test picture's blue channel holds each texel's level, "
         "and yours is not 0)",
         "", [](const std::vector<Value>&, const std::vector<double>& out) { return std::abs(out[2]) <= 1e-6; }}};
    registerFunctionSuite(color);
    registerFunctionSuite(suite("L3.10", "bool nearer(float s, float best)"));
    return true;
}();

}  // namespace
}  // namespace texmap
