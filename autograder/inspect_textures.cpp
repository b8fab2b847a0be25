// The inspector's labs 1 and 2 (inspect.h): a pixel's footprint on the
// texture and what the student's samplers read there; the sphere's point
// and the coordinates the student's functions give it. Which texels and
// levels a sampler read is not computed here: the student's own sampler
// reads a texel-code twin of the texture (each texel holds its own
// coordinates and level), and its result names them.
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>

#include "autograder/inspect_parts.h"
#include "autograder/suites/code_textures.h"
#include "framework/error.h"
#include "framework/format.h"
#include "framework/procedural.h"
#include "framework/renderer.h"

namespace texmap::inspector {
namespace {

using glm::ivec2;
using glm::vec2;
using glm::vec3;
using glm::vec4;

const char* kTexCoords = R"(
in vec2 fTexCoords; out vec4 outColor;
void main() { outColor = vec4(fTexCoords, 0.0, 2.0); }
)";
// As lab.frag takes them: across the pixel's 2x2 quad.
const char* kTexCoordSteps = R"(
in vec2 fTexCoords; out vec4 outColor;
void main() { outColor = vec4(dFdx(fTexCoords), dFdy(fTexCoords)); }
)";
// GL's own lookup, as step 1 makes it, with tex1's sampler.
const char* kHardware = R"(
in vec2 fTexCoords; out vec4 outColor; uniform sampler2D tex1;
void main() { outColor = texture(tex1, fTexCoords); }
)";

vec4 pixel(const Image& image, const InspectRequest& q) {
    vec4 v;
    image.get(q.x, q.y, &v.x, 4);
    return v;
}

std::vector<double> values4(vec4 v) {
    return {v.x, v.y, v.z, v.w};
}

// The texture as the student's sampler sees it in the probe, on the unit the
// probe's first sampler reads: the scene's own, as the renderer uploaded it,
// or its twin, a texel-code chain of the same size and levels, made once.
struct Twin {
    int width = 1, height = 1, levels = 1;
    std::function<std::shared_ptr<void>(Program&)> codes, real;
};

Twin twinOf(const Texture& texture) {
    Twin twin{texture.width(), texture.height(), texture.levels(), nullptr, nullptr};
    auto chain = std::make_shared<std::shared_ptr<Texture>>();
    twin.codes = [w = twin.width, h = twin.height, levels = twin.levels, chain](Program& probe) {
        if (!*chain) {
            std::vector<Image> codes = makeTexelCodeLevels(w, h);
            codes.resize(std::min(codes.size(), size_t(levels)));
            Sampler s;
            s.minFilter = levels > 1 ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST;
            s.magFilter = GL_NEAREST;
            glActiveTexture(GL_TEXTURE0);
            *chain = std::make_shared<Texture>(createTexture(codes, ImageRows::AsStored, s));
        }
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, (*chain)->id());
        glBindSampler(0, 0);
        probe.setIfActive(codes::kSamplers[0], 0);
        return std::shared_ptr<void>();
    };
    twin.real = [id = texture.id()](Program& probe) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, id);
        glBindSampler(0, 0);
        probe.setIfActive(codes::kSamplers[0], 0);
        return std::shared_ptr<void>();
    };
    return twin;
}

// Where the pixel centre (x, y) + offset looks at the object's plane z = 0,
// in world space: for the footprint drawn on the surface.
bool onTheSquare(const Scene& scene, vec2 pixelPoint, vec3& world) {
    const Camera& c = scene.camera;
    glm::mat4 clip2world = glm::inverse(c.eye2clip(float(scene.width) / float(scene.height)) * c.world2eye());
    vec2 ndc(2 * pixelPoint.x / float(scene.width) - 1, 1 - 2 * pixelPoint.y / float(scene.height));
    vec4 nearPoint = clip2world * vec4(ndc, -1, 1), farPoint = clip2world * vec4(ndc, 1, 1);
    glm::mat4 world2model = glm::inverse(scene.objects.at(0).model2world);
    vec3 a = vec3(world2model * (nearPoint / nearPoint.w)), b = vec3(world2model * (farPoint / farPoint.w));
    if (a.z == b.z) return false;
    float s = a.z / (a.z - b.z);
    world = vec3(scene.objects.at(0).model2world * vec4(a + s * (b - a), 1));
    return s > 0;
}

// A texel-code result as the texel position it names: (i, j) at level L,
// or, for a blend, where between texel centres it lies.
vec3 codePosition(const Outputs& o, const Twin& twin) {
    const int level = int(std::lround(o[2] * 16));
    const int w = codes::levelWidth(twin.width, std::max(level, 0)),
              h = codes::levelWidth(twin.height, std::max(level, 0));
    return vec3(float(o[0] * w - 0.5), float(o[1] * h - 0.5), float(o[2] * 16));
}

bool isBorder(const Outputs& o, vec4 border) {
    return std::fabs(o[3] - border.a) < 1e-6 && std::fabs(o[0] - border.r) < 1e-6 && std::fabs(o[1] - border.g) < 1e-6;
}

}  // namespace

Traced traceFilters(Functions& f, const InspectRequest& q) {
    const Scene& scene = *q.scene;
    Traced t;
    const vec4 at = pixel(renderVarying(f, q, kTexCoords), q);
    t.covered = at.w == 2.0f;
    if (!t.covered) return t;
    const TextureDesc* tex = scene.texture("tex1");
    if (!tex) throw Error(where(scene.path) + "the inspector follows tex1, and this scene has none");
    const vec4 steps = pixel(renderVarying(f, q, kTexCoordSteps), q);
    const vec2 uv(at), dx(steps.x, steps.y), dy(steps.z, steps.w);
    const Texture* uploaded = f.renderer(q).texture(tex->name);
    if (!uploaded) throw Error(where(scene.path) + "the inspector follows tex1 as a 2D texture");
    const Twin twin = twinOf(*uploaded);
    const ivec2 size(twin.width, twin.height), wrap(int(tex->sampler.wrapS), int(tex->sampler.wrapT));
    const vec4 border = tex->sampler.border;
    const float bias = tex->sampler.lodBias;
    t.rows.push_back({"uv (as interpolated)", values(uv), ""});
    t.rows.push_back({"uv's step to the next pixel right, dFdx", values(dx), ""});
    t.rows.push_back({"uv's step to the next pixel down, dFdy", values(dy), ""});
    t.rows.push_back({"the same in level-0 texels",
                      {dx.x * size.x, dx.y * size.y, dy.x * size.x, dy.y * size.y},
                      format("a %dx%d texture, %d level%s", size.x, size.y, twin.levels, twin.levels > 1 ? "s" : "")});
    const float lambda = f.f("levelOfDetail", {dx, dy, size, bias});
    t.rows.push_back({"lambda = levelOfDetail(dFdx, dFdy, size, bias)", {lambda}, format("bias %g", bias)});
    t.rows.push_back({"rho, as your lambda says: 2^(lambda - bias)", {std::exp2(double(lambda) - bias)}, ""});

    // Which texels the student's samplers read, from their results on the twin.
    const int last = twin.levels - 1;
    Outputs nearest = f.run("01-filters", "sampleNearest", {{0, uv, 0, wrap, border}}, twin.codes)[0];
    Outputs bilinear = f.run("01-filters", "sampleBilinear", {{0, uv, 0, wrap, border}}, twin.codes)[0];
    Outputs trilinear = f.run("01-filters", "sampleTrilinear", {{0, uv, lambda, last, wrap, border}}, twin.codes)[0];
    vec3 n = codePosition(nearest, twin), b = codePosition(bilinear, twin), tri = codePosition(trilinear, twin);
    // A result that is no blend of texel codes (the stub's magenta) names no texel.
    auto named = [&](const Outputs& o, const std::string& what) {
        const bool code = std::fabs(o[3] - 1) < 1e-6 && o[2] * 16 >= -1e-3 && o[2] * 16 <= last + 1e-3;
        return code || isBorder(o, border)
                   ? what
                   : format("names no texel: it returned (%.3g, %.3g, %.3g, %.3g)", o[0], o[1], o[2], o[3]);
    };
    t.rows.push_back({"NEAREST at level 0 reads texel (i, j)",
                      {n.x, n.y},
                      named(nearest, isBorder(nearest, border) ? "the border colour" : "")});
    t.rows.push_back(
        {"LINEAR at level 0 reads between texels, at (i + alpha, j + beta)",
         {b.x, b.y},
         named(bilinear, format("weights %.3g and %.3g along s and t", b.x - std::floor(b.x), b.y - std::floor(b.y)))});
    t.rows.push_back({"trilinear reads between levels, at level",
                      {tri.z},
                      named(trilinear, format("levels %d and %d, the upper weighted %.3g", int(std::floor(tri.z)),
                                              std::min(int(std::floor(tri.z)) + 1, last), tri.z - std::floor(tri.z)))});

    // And what they return on the real texture, beside GL's own lookup.
    auto real = [&](const char* name, std::vector<Value> in) { return f.run("01-filters", name, {in}, twin.real)[0]; };
    Outputs mineNearest = real("sampleNearest", {0, uv, 0, wrap, border});
    Outputs mineBilinear = real("sampleBilinear", {0, uv, 0, wrap, border});
    Outputs mineTrilinear = real("sampleTrilinear", {0, uv, lambda, last, wrap, border});
    t.rows.push_back({"sampleNearest on tex1", mineNearest, ""});
    t.rows.push_back({"sampleBilinear on tex1", mineBilinear, ""});
    t.rows.push_back({"sampleTrilinear on tex1", mineTrilinear, ""});
    const vec4 hardware = pixel(renderVarying(f, q, kHardware, 1), q);
    t.rows.push_back({"GL's texture(tex1, uv), with tex1's filters", values4(hardware), ""});

    t.checks.push_back({"lambda is a number", std::isfinite(lambda), format("lambda = %g", lambda)});
    t.checks.push_back({"NEAREST reads a texel of the texture, or the border",
                        isBorder(nearest, border) || (n.x >= -0.01f && n.x < float(size.x) - 0.49f && n.y >= -0.01f &&
                                                      n.y < float(size.y) - 0.49f),
                        format("texel (%.3g, %.3g) of %dx%d", n.x, n.y, size.x, size.y)});
    t.checks.push_back({"trilinear reads levels that exist", tri.z >= -0.01f && tri.z <= float(last) + 0.01f,
                        format("level %.3g of 0 to %d", tri.z, last)});

    // The pixel's footprint on the square, drawn eight times its size.
    vec3 centre, right, down;
    const vec2 c(float(q.x) + 0.5f, float(q.y) + 0.5f);
    if (onTheSquare(scene, c, centre) && onTheSquare(scene, c + vec2(1, 0), right) &&
        onTheSquare(scene, c + vec2(0, 1), down)) {
        vec3 ex = 4.0f * (right - centre), ey = 4.0f * (down - centre);
        vec3 corner[4] = {centre - ex - ey, centre + ex - ey, centre + ex + ey, centre - ex + ey};
        for (int i = 0; i < 4; ++i)
            t.segments.push_back({corner[i], corner[(i + 1) % 4], {1, 0.85f, 0.2f}, i == 1 ? "pixel x8" : ""});
    }
    return t;
}

Traced traceFaces(Functions& f, const InspectRequest& q) {
    Traced t;
    const bool square = q.step <= 2;
    const char* kPoint = R"(
in vec3 pModel; out vec4 outColor;
void main() { outColor = vec4(pModel, 2.0); }
)";
    const vec4 at = pixel(renderVarying(f, q, kPoint), q);
    t.covered = at.w == 2.0f;
    if (!t.covered) return t;
    const vec3 p(at);
    t.rows.push_back({"pModel (as interpolated)", values(p), format("length %.5g", glm::length(p))});
    if (square) {
        const vec4 st = pixel(renderVarying(f, q, kTexCoords), q);
        t.rows.push_back({"texCoords (the lecture's table, as interpolated)", values(vec2(st)), ""});
        const vec2 naive((p.x + 1) * 0.5f, (p.y + 1) * 0.5f);  // common.glsl's squareNaiveTexCoords
        t.rows.push_back({"naive st from the position", values(naive), ""});
        Outputs upright = f.call("uprightTextureMatrix", {naive});
        t.rows.push_back({"uprightTextureMatrix() * (st, 1), its xy", upright, ""});
        return t;
    }
    t.rows.push_back({"sphereTexCoordsXY(pModel)", f.call("sphereTexCoordsXY", {p}), ""});
    Outputs uv = f.call("sphereTexCoordsLatLong", {p});
    t.rows.push_back({"(u, v) = sphereTexCoordsLatLong(pModel)", uv, ""});
    // The change of the student's own (u, v) across the pixel's quad.
    const std::string steps =
        "in vec3 pModel; out vec4 outColor;\n"
        "void main() { vec2 uv = sphereTexCoordsLatLong(pModel); "
        "outColor = vec4(dFdx(uv), dFdy(uv)); }\n";
    const vec4 d = pixel(renderVarying(f, q, steps), q);
    t.rows.push_back({"(u, v)'s step to the next pixel right and down", values4(d),
                      std::fabs(d.x) > 0.5f || std::fabs(d.z) > 0.5f ? "u jumps here: the seam" : ""});
    t.checks.push_back({"u lies in [0, 1)", uv[0] >= 0 && uv[0] < 1, format("u = %.7g", uv[0])});
    t.checks.push_back({"v lies in [0, 1]", uv[1] >= 0 && uv[1] <= 1, format("v = %.7g", uv[1])});
    return t;
}

}  // namespace texmap::inspector
