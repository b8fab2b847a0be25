#include "autograder/reference/mirror_reference.h"

#include <cmath>

#include "autograder/reference/picture_reference.h"
#include "framework/error.h"
#include "framework/renderer.h"

namespace texmap {
namespace {

using glm::dmat4;
using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

dvec3 unit(dvec3 v) {
    return v == dvec3(0) ? v : glm::normalize(v);
}

// GL 4.6 section 8.13, table 8.19: the face a direction reads, and where.
// `doubtful` where two components tie for the largest magnitude to within
// float rounding (the spec leaves the face to the implementation there).
dvec4 cubeLookup(const std::vector<Texels>& faces, dvec3 d, bool& doubtful) {
    if (faces.empty()) return dvec4(0, 0, 0, 1);  // none bound: an incomplete texture reads black
    dvec3 a = glm::abs(d);
    int face;
    double sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z)
        face = d.x >= 0 ? 0 : 1, ma = a.x, sc = d.x >= 0 ? -d.z : d.z, tc = -d.y;
    else if (a.y >= a.z)
        face = d.y >= 0 ? 2 : 3, ma = a.y, sc = d.x, tc = d.y >= 0 ? d.z : -d.z;
    else
        face = d.z >= 0 ? 4 : 5, ma = a.z, sc = d.z >= 0 ? d.x : -d.x, tc = -d.y;
    double second = face < 2 ? std::max(a.y, a.z) : face < 4 ? std::max(a.x, a.z) : std::max(a.x, a.y);
    if (ma - second < 1e-5 * ma) doubtful = true;
    return faces[size_t(face)].bilinear(dvec2((sc / ma + 1) / 2, (tc / ma + 1) / 2));
}

const dvec4 kBackground(0.2, 0.22, 0.28, 1.0);  // common.glsl's MIRROR_BACKGROUND
const double kSurfaceGrey = 0.08;               // common.glsl's SURFACE_GREY

}  // namespace

ShadingCheck checkMirrorShading(const Scene& scene, const Lab& lab, ProgramCache& programs, int step) {
    SceneRenderer renderer(scene, lab);
    // Step 9 is compared unamplified: at its gain most of it would be clipped to 1.
    if (step == 9) renderer.params()["diffGain"] = 1;
    const ReferenceSetup setup = setUpReference(renderer, programs, scene, step);
    const dmat4& model2world = setup.model2world;
    const std::vector<PictureRef>& pictures = setup.pictures;
    dvec3 light(0), lightColor(0);
    if (scene.light)
        light = dvec3(glm::inverse(model2world) * dvec4(dvec3(scene.light->position), 1)),
        lightColor = scene.light->color;
    // The lab's defaults and the scene's values, as the renderer set them.
    const double shininess = renderer.params().at("shininess"), split = renderer.params().at("split"),
                 gain = renderer.params().at("diffGain");
    std::vector<Texels> cubeFaces;  // none: a scene without the cube map reads black at steps 8 and 9
    if (const TextureDesc* cube = scene.texture("cubeMap"); step >= 8 && cube && cube->cube.size() == 6)
        for (const std::string& face : cube->cube) cubeFaces.push_back(texelsOf(scene, face));

    ShadingCheck check;
    compareCoveredPixels(setup, check, [&](const CoveredPixel& px, dvec4& want) {
        const dvec3 p = px.p, n = px.n, v = px.v;
        dvec3 highlight(0);
        if (step == 2 || step == 6) {
            dvec3 l = unit(light - p);
            double nl = glm::dot(n, l);
            if (nl > 0) highlight = lightColor * std::pow(std::max(glm::dot(2 * nl * n - l, v), 0.0), shininess);
        }
        dvec3 r = 2 * glm::dot(n, v) * n - v;
        bool doubtful = false;
        if (step == 1) want = dvec4(0.5 + 0.5 * n, 1);
        if (step == 2) want = dvec4(kSurfaceGrey + highlight, 1);
        if (step == 3) want = dvec4(0.5 + 0.5 * r, 1);
        if (step >= 4 && step <= 6) {
            Hit hit = pictures.empty() ? Hit{} : intersect(pictures[0], p, r);
            doubtful = hit.doubtful;
            if (hit.s < 0)
                want = kBackground;
            else
                want = step == 4 ? dvec4(hit.xy, 0, 1) : pictures[0].texels.bilinear(hit.xy);
            if (step == 6) want += dvec4(highlight, 0);
        }
        if (step >= 7) want = nearestPicture(pictures, p, r, kBackground, doubtful);
        if (step >= 8) {
            dvec4 cube = cubeLookup(cubeFaces, glm::dmat3(model2world) * r, doubtful);
            if (step == 8 && !(px.i + 0.5 < split * scene.width)) want = cube;
            if (step == 9) want = dvec4(glm::min(glm::abs(dvec3(want) - dvec3(cube)) * gain, dvec3(1)), 1);
        }
        return !doubtful;
    });
    return check;
}

}  // namespace texmap
