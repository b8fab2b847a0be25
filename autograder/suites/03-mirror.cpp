// Lab 3's function tests as the student sees them: signatures, the texture
// pictureColor reads, and how the matrices and the intersection are tested
// as the lab uses them. Cases and expected values: autograder/reference/,
// or the recorded visible cases.
#include "autograder/functions.h"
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

// A 7x5 texel-code image (each texel holds its own coordinates), LINEAR and
// CLAMP_TO_EDGE as the scenes' pictures are: non-square, so x and y swapped
// or y flipped read as other texels.
std::shared_ptr<void> bindPicture(Program& probe) {
    Sampler s;
    s.minFilter = s.magFilter = GL_LINEAR;
    s.wrapS = s.wrapT = GL_CLAMP_TO_EDGE;
    auto t = std::make_shared<Texture>(createTexture(makeTexelCodeLevels(7, 5)[0], ImageRows::AsStored, s));
    probe.setIfActive("code7x5", 0);
    return t;
}

FunctionSuite suite(const char* task, const std::string& signature, const char* function = "",
                    const char* adapter = "") {
    FunctionSuite s;
    s.lab = "03-mirror", s.task = task, s.signature = signature, s.function = function, s.adapter = adapter;
    return s;
}

const bool registered = [] {
    registerFunctionSuite(suite("L3.1", "vec4 picture2worldApplied(vec3 o, vec3 ux, vec3 uy, float w, float h, vec4 t)",
                                "picture2world", kPicture2WorldApplied));
    registerFunctionSuite(suite("L3.2", "vec4 world2pictureApplied(vec3 o, vec3 ux, vec3 uy, float w, float h, vec4 t)",
                                "world2picture", kWorld2PictureApplied));
    registerFunctionSuite(suite("L3.3", "vec4 model2pictureApplied(mat4 toPicture, mat4 toWorld, vec4 t)",
                                "model2picture", kModel2PictureApplied));
    registerFunctionSuite(suite("L3.4", "vec3 surfaceNormal(vec3 n)"));
    registerFunctionSuite(suite("L3.5", "vec3 unitTowards(vec3 p, vec3 q)"));
    registerFunctionSuite(suite("L3.6", "float specular(vec3 n, vec3 l, vec3 v, float alpha)"));
    registerFunctionSuite(suite("L3.7", "vec3 reflectEye(vec3 n, vec3 v)"));
    registerFunctionSuite(suite("L3.8", "vec3 intersectApplied(vec3 p, vec3 r, mat4 model2picture)", "intersectPicture",
                                kIntersectApplied));
    FunctionSuite color = suite("L3.9", "vec4 pictureColor(sampler2D picture, vec2 xy)");
    color.samplers = {"code7x5"}, color.bind = bindPicture;
    registerFunctionSuite(color);
    registerFunctionSuite(suite("L3.10", "bool nearer(float s, float best)"));
    return true;
}();

}  // namespace
}  // namespace texmap
