#include "autograder/reference/picture_reference.h"

#include <cmath>

#include "framework/error.h"
#include "framework/framebuffer.h"
#include "framework/renderer.h"

namespace texmap {

using glm::dmat4;
using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

dvec4 Texels::at(long i, long j) const {
    i = std::clamp(i, 0L, long(width) - 1), j = std::clamp(j, 0L, long(height) - 1);
    return texel[size_t(j * width + i)];
}

dvec4 Texels::bilinear(dvec2 xy) const {
    double u = xy.x * width - 0.5, v = xy.y * height - 0.5;
    long i = long(std::floor(u)), j = long(std::floor(v));
    double a = u - double(i), b = v - double(j);
    return (1 - a) * (1 - b) * at(i, j) + a * (1 - b) * at(i + 1, j) + (1 - a) * b * at(i, j + 1) +
           a * b * at(i + 1, j + 1);
}

Texels texelsOf(const Scene& scene, const std::string& name) {
    const TextureDesc& d = *scene.texture(name);
    if (d.procedural == "texelcode" || d.rows != ImageRows::AsStored || d.sampler.minFilter != GL_LINEAR ||
        d.sampler.magFilter != GL_LINEAR || d.sampler.wrapS != GL_CLAMP_TO_EDGE || d.sampler.wrapT != GL_CLAMP_TO_EDGE)
        throw Error(where(scene.path, d.pos.line) +
                    "the reference reads pictures as LINEAR, CLAMP_TO_EDGE, flip = false");
    Image image = loadTextureImage(scene, d);
    const int channels = image.channels;
    Texels t;
    t.width = image.width, t.height = image.height;
    std::vector<float> px(static_cast<size_t>(channels));
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            image.get(i, j, px.data(), channels);
            auto unorm8 = [](float f) { return std::round(std::clamp(double(f), 0.0, 1.0) * 255) / 255; };
            dvec4 c(0, 0, 0, 1);
            for (int k = 0; k < 4; ++k)
                if (k < channels) c[k] = unorm8(px[size_t(k)]);
            if (channels < 3) c.g = c.b = c.r;  // grey, as the upload copies it
            t.texel.push_back(c);
        }
    return t;
}

std::vector<PictureRef> picturesOf(const Scene& scene, const dmat4& model2world) {
    std::vector<PictureRef> pictures;
    for (const PictureDesc& d : scene.pictures) {
        dvec3 x(d.axisX), y(d.axisY);
        dmat4 picture2world(dvec4(x * double(d.width), 0), dvec4(y * double(d.height), 0), dvec4(glm::cross(x, y), 0),
                            dvec4(dvec3(d.origin), 1));
        pictures.push_back({glm::inverse(picture2world) * model2world, texelsOf(scene, d.texture)});
    }
    return pictures;
}

Hit intersect(const PictureRef& pic, dvec3 p, dvec3 r) {
    Hit h;
    dvec3 pp(pic.model2picture * dvec4(p, 1)), rp(pic.model2picture * dvec4(r, 0));
    if (rp.z == 0) return h;
    double s = -pp.z / rp.z;
    dvec2 xy = dvec2(pp) + s * dvec2(rp);
    // What float rounding can move the hit by, in picture units: a few ULPs
    // of the terms that make it (large for a tiny picture or a grazing ray).
    const double e = 1e-6 * (std::max(std::fabs(pp.x), std::fabs(pp.y)) +
                             std::fabs(s) * std::max(std::fabs(rp.x), std::fabs(rp.y)) + 1);
    auto nearEdge = [e](double x) { return std::fabs(x) < e || std::fabs(x - 1) < e; };
    if ((nearEdge(xy.x) && xy.y > -e && xy.y < 1 + e) || (nearEdge(xy.y) && xy.x > -e && xy.x < 1 + e))
        h.doubtful = true;
    if (std::fabs(s) < 1e-5) h.doubtful = true;  // the surface point on the picture's plane
    if (s >= 0 && xy.x >= 0 && xy.x <= 1 && xy.y >= 0 && xy.y <= 1) h.s = s, h.xy = xy;
    return h;
}

dvec4 nearestPicture(const std::vector<PictureRef>& pictures, dvec3 p, dvec3 r, dvec4 background, bool& doubtful) {
    dvec4 color = background;
    double best = -1;
    for (const PictureRef& pic : pictures) {
        Hit hit = intersect(pic, p, r);
        doubtful |= hit.doubtful || (hit.s >= 0 && best >= 0 && std::fabs(hit.s - best) < 1e-5 * best);
        if (hit.s >= 0 && (best < 0 || hit.s < best)) best = hit.s, color = pic.texels.bilinear(hit.xy);
    }
    return color;
}

ReferenceRenders renderForReference(SceneRenderer& renderer, ProgramCache& programs, const Scene& scene, int step) {
    auto render = [&](const std::string& extra, ColorFormat format) {
        Framebuffer target(scene.width, scene.height, format, scene.depth);
        target.bind();
        renderer.draw(programs.get(renderer.defines(step) + extra), step, scene.camera, scene.width, scene.height);
        return target.read();
    };
    return {render("#define GBUFFER_POSITION 1\n", ColorFormat::RGBA32F),
            render("#define GBUFFER_NORMAL 1\n", ColorFormat::RGBA32F), render("", ColorFormat::RGBA8),
            render("", ColorFormat::RGBA32F)};
}

ReferenceSetup setUpReference(SceneRenderer& renderer, ProgramCache& programs, const Scene& scene, int step) {
    if (scene.objects.size() != 1) throw Error(where(scene.path) + "the reference handles one object per scene");
    ReferenceSetup setup;
    setup.model2world = dmat4(scene.objects[0].model2world);
    dmat4 world2eye(scene.hasCamera ? scene.camera.world2eye() : glm::mat4(1));
    setup.eye = dvec3(glm::inverse(setup.model2world) * glm::inverse(world2eye)[3]);
    setup.pictures = picturesOf(scene, setup.model2world);
    setup.renders = renderForReference(renderer, programs, scene, step);
    return setup;
}

void compareCoveredPixels(const ReferenceSetup& setup, ShadingCheck& check, const WantedColor& want) {
    const ReferenceRenders& r = setup.renders;
    auto unit = [](dvec3 v) { return v == dvec3(0) ? v : glm::normalize(v); };
    float pv[4], nv[4], got[4], gotFloat[4];
    for (int j = 0; j < r.position.height; ++j)
        for (int i = 0; i < r.position.width; ++i) {
            r.position.get(i, j, pv, 4);
            if (pv[3] != 2.0f) continue;  // the background
            r.normal.get(i, j, nv, 4);
            r.shown.get(i, j, got, 4);
            r.shownFloat.get(i, j, gotFloat, 4);
            for (float c : gotFloat) check.nonFinite += !std::isfinite(c);
            CoveredPixel px{i, j, dvec3(pv[0], pv[1], pv[2]), unit(dvec3(nv[0], nv[1], nv[2])), dvec3(0)};
            px.v = unit(setup.eye - px.p);
            dvec4 wanted(0, 0, 0, 1);
            if (!want(px, wanted)) {
                check.masked++;
                continue;
            }
            check.pixels++;
            int worst = stepsOff(wanted, got, gotFloat);
            check.worstSteps = std::max(check.worstSteps, worst);
            check.overOne += worst > 1;
            check.sumSteps += floatStepsOff(wanted, gotFloat);
        }
}

int stepsOff(dvec4 want, const float got[4], const float gotFloat[4]) {
    int worst = 0;
    for (int k = 0; k < 4; ++k) {
        double ref = std::round(std::clamp(want[k], 0.0, 1.0) * 255);
        double gpu8 = std::round(double(got[k]) * 255);
        double gpuFloat = std::round(std::clamp(double(gotFloat[k]), 0.0, 1.0) * 255);
        worst = std::max({worst, int(std::fabs(ref - gpu8)), int(std::fabs(ref - gpuFloat))});
    }
    return worst;
}

double floatStepsOff(dvec4 want, const float gotFloat[4]) {
    double worst = 0;
    for (int k = 0; k < 4; ++k)
        worst = std::max(worst, std::fabs(std::clamp(want[k], 0.0, 1.0) - std::clamp(double(gotFloat[k]), 0.0, 1.0)));
    return worst * 255;
}

}  // namespace texmap
