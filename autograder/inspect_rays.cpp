// The inspector's labs 3 and 4 (inspect.h): the mirror's figure, and the
// path through the stone.
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>

#include "autograder/inspect_parts.h"
#include "framework/error.h"
#include "framework/format.h"
#include "labs/03-mirror/pictures.h"
#include "labs/04-diamond/stone.h"

namespace texmap::inspector {
namespace {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

// The scene as lab.cpp hands it to the shaders, in float.
struct Setup {
    mat4 model2world{1};
    vec3 eyeModel{0};
};

Setup setupOf(const Scene& scene) {
    Setup s;
    s.model2world = scene.objects.at(0).model2world;
    vec3 eyeWorld(glm::inverse(scene.hasCamera ? scene.camera.world2eye() : mat4(1))[3]);
    s.eyeModel = vec3(glm::inverse(s.model2world) * vec4(eyeWorld, 1));
    return s;
}

// Each hung picture against the ray p + s d: p', d', s, xy, and why a miss is one.
struct PictureHits {
    std::vector<float> s;
    std::vector<vec2> xy;
    int nearest = -1;
    float best = -1;
};

PictureHits hitPictures(Functions& f, const Scene& scene, const Setup& setup, vec3 p, vec3 d, const std::string& prefix,
                        const std::string& ray, Rows& rows) {
    PictureHits h;
    for (size_t k = 0; k < scene.pictures.size() && k < size_t(kMostPictures); ++k) {
        const PictureDesc& pic = scene.pictures[k];
        const std::string at = prefix + format("picture %zu", k + 1);
        mat4 w2p = f.matrix("world2picture", {pic.origin, pic.axisX, pic.axisY, pic.width, pic.height});
        mat4 m2p = f.matrix("model2picture", {w2p, setup.model2world});
        vec4 pP = m2p * vec4(p, 1), dP = m2p * vec4(d, 0);
        Outputs hit = f.call("intersectPicture", {p, d, m2p});
        float s = float(hit[0]);
        vec2 xy{float(hit[1]), float(hit[2])};
        rows.push_back({at + ": p'", values(vec3(pP)), ""});
        rows.push_back({at + ": " + ray + "'", values(vec3(dP)), ""});
        // Why a miss is one says how intersectPicture decides: only where the
        // answers are (autograder/reference/inspect_answers.cpp adds it).
        const std::string why = s < 0 ? "miss" : "hit";
        rows.push_back({at + ": s", {s}, why});
        if (s >= 0) rows.push_back({at + ": xy", values(xy), ""});
        h.s.push_back(s), h.xy.push_back(xy);
    }
    h.nearest = f.nearest(h.s, h.best);
    rows.push_back({prefix + "nearest hit (nearer)",
                    {double(h.nearest + 1)},
                    h.nearest < 0 ? "none: the background" : format("picture %d", h.nearest + 1)});
    return h;
}

vec3 toWorld(const Setup& s, vec3 p) {
    return vec3(s.model2world * vec4(p, 1));
}

void drawHit(const Setup& setup, const Scene& scene, vec3 p, vec3 d, const PictureHits& h, vec3 color,
             const std::string& label, std::vector<InspectedSegment>& out) {
    if (h.nearest >= 0) {
        const PictureDesc& pic = scene.pictures[size_t(h.nearest)];
        vec2 xy = h.xy[size_t(h.nearest)];
        // The hit, where the student says it is: at xy on the picture.
        vec3 onPicture = pic.origin + xy.x * pic.width * pic.axisX + xy.y * pic.height * pic.axisY;
        out.push_back({toWorld(setup, p), onPicture, color, label});
    } else {
        out.push_back({toWorld(setup, p), toWorld(setup, p + 3.0f * d), color, label + " (no picture)"});
    }
}

// The interpolated point and normal first, as every row after starts there.
Traced surfaceRows(const Surface& at) {
    Traced t;
    t.covered = at.covered;
    t.rows.push_back({"p (model space, as interpolated)", values(at.p), ""});
    t.rows.push_back({"nModel (as interpolated)", values(at.nModel), format("length %.5g", glm::length(at.nModel))});
    return t;
}

}  // namespace

Traced traceMirror(Functions& f, const InspectRequest& q) {
    const Scene& scene = *q.scene;
    Setup setup = setupOf(scene);
    const Surface at = surfaceAt(f, q);
    Traced t = surfaceRows(at);
    if (!at.covered) return t;
    vec3 n = f.v3("surfaceNormal", {at.nModel});
    vec3 v = f.v3("unitTowards", {at.p, setup.eyeModel});
    vec3 r = f.v3("reflectEye", {n, v});
    t.rows.push_back({"n = surfaceNormal(nModel)", values(n), ""});
    t.rows.push_back({"v = unitTowards(p, eye)", values(v), ""});
    t.rows.push_back({"r = reflectEye(n, v)", values(r), ""});
    t.rows.push_back({"angle between n and v (deg)", {angle(n, v)}, ""});
    PictureHits h;
    if (q.step >= 4) h = hitPictures(f, scene, setup, at.p, r, "", "r", t.rows);
    t.checks = {unitCheck("n", n), unitCheck("v", v), unitCheck("r", r)};
    double in = angle(n, v), out = angle(n, r);
    t.checks.push_back({"the angle in equals the angle out", std::fabs(in - out) < 0.01,
                        format("n to v %.4g deg, n to r %.4g deg", in, out)});
    double off = std::fabs(glm::dot(glm::dvec3(r), glm::cross(glm::dvec3(n), glm::dvec3(v))));
    t.checks.push_back({"r lies in the plane of n and v", off < 1e-4, format("r . (n x v) = %.3g", off)});
    vec3 pw = toWorld(setup, at.p);
    vec3 nw = glm::normalize(vec3(glm::inverseTranspose(glm::mat3(setup.model2world)) * n));
    t.segments.push_back({pw, pw + 0.5f * nw, {0.3f, 0.5f, 1}, "n"});
    t.segments.push_back({pw, pw + 0.5f * glm::normalize(glm::mat3(setup.model2world) * v), {0.3f, 1, 0.4f}, "v"});
    if (q.step >= 4)
        drawHit(setup, scene, at.p, r, h, {1, 0.85f, 0.2f}, "p + s r", t.segments);
    else
        t.segments.push_back({pw, pw + 0.5f * glm::normalize(glm::mat3(setup.model2world) * r), {1, 0.85f, 0.2f}, "r"});
    return t;
}

namespace {

// One colour's path through the stone, as lab.frag's throughStone takes it.
// `bounces`: the most reflections inside, as lab.frag allows at this step.
void tracePath(Functions& f, const Scene& scene, const Setup& setup, const Surface& at, vec3 n, vec3 v, float eta,
               int bounces, const std::string& channel, vec3 color, Traced& t) {
    const std::string& mesh = scene.objects.at(0).mesh;
    const bool faceted = isFaceted(mesh);
    static const std::vector<vec4> none;
    const std::vector<vec4>& facets = faceted ? facetsOf(mesh) : none;
    const std::string c = channel.empty() ? "" : channel + ": ";
    const double critical = eta > 1 ? std::asin(1.0 / eta) * kDegrees : 90;
    vec3 d = f.v3("refractLecture", {v, n, 1.0f / eta});
    t.rows.push_back({c + "v' = refractLecture(v, n, 1/index)", values(d),
                      d == vec3(0) ? "no refracted ray: the stone is a mirror here" : ""});
    if (d != vec3(0)) {
        double in = angle(n, v), out = angle(-n, d);
        double snell = std::sin(in / kDegrees) - eta * std::sin(out / kDegrees);
        t.checks.push_back(unitCheck(c + "v'", d));
        t.checks.push_back({c + "Snell's law at the entry, sin(theta) = index sin(theta')", std::fabs(snell) < 1e-3,
                            format("theta %.4g deg, theta' %.4g deg, index %.5g", in, out, eta)});
    }
    vec3 p = at.p;
    bool left = d == vec3(0);
    if (left) d = f.v3("reflectEye", {n, v});
    for (int bounce = 0; !left && bounce <= bounces; ++bounce) {
        vec3 nOut;
        float s;
        if (faceted) {
            std::vector<std::vector<Value>> in;
            for (const vec4& plane : facets) in.push_back({p, d, plane});
            std::vector<Outputs> out = f.run("04-diamond", "planeExit", in);
            std::vector<float> each;
            for (const Outputs& o : out) each.push_back(float(o[0]));
            float best;
            int k = f.nearest(each, best);
            nOut = k < 0 ? -d : vec3(facets[size_t(k)]);
            s = std::max(best, 0.0f);
        } else {
            s = std::max(f.f("sphereExit", {p, d}), 0.0f);
            nOut = glm::normalize(p + s * d);
        }
        vec3 from = p;
        p += s * d;
        t.segments.push_back({toWorld(setup, from), toWorld(setup, p), color, ""});
        double theta = angle(nOut, d);
        vec3 leaving = f.v3("refractLecture", {-d, nOut, eta});
        const std::string leg = c + format("exit %d", bounce + 1);
        t.rows.push_back({leg + ": s, to the surface", {s}, ""});
        t.rows.push_back({leg + ": where", values(p), ""});
        t.rows.push_back(
            {leg + ": angle to the normal (deg)",
             {theta},
             format("critical %.4g deg: %s", critical, leaving != vec3(0) ? "leaves" : "total internal reflection")});
        if (leaving != vec3(0)) {
            double out = angle(nOut, leaving);
            t.checks.push_back({leg + ": Snell's law, index sin(theta) = sin(theta')",
                                std::fabs(eta * std::sin(theta / kDegrees) - std::sin(out / kDegrees)) < 1e-3,
                                format("theta %.4g deg, theta' %.4g deg", theta, out)});
            t.checks.push_back({leg + ": past the critical angle it must reflect", theta <= critical + 0.01,
                                format("theta %.4g deg, critical %.4g deg", theta, critical)});
            d = leaving, left = true;
            t.rows.push_back({leg + ": the ray out", values(d), ""});
            break;
        }
        vec3 reflected = f.v3("reflectInside", {d, nOut});
        t.checks.push_back({leg + ": reflectInside, the angle in equals the angle out",
                            std::fabs(angle(nOut, d) - angle(-nOut, reflected)) < 0.01,
                            format("%.4g deg in, %.4g deg out", angle(nOut, d), angle(-nOut, reflected))});
        d = reflected;
    }
    if (!left) {
        t.rows.push_back({c + "trapped", {1}, format("still inside after %d bounces: TRAPPED_COLOR", bounces)});
        return;
    }
    PictureHits h = hitPictures(f, scene, setup, p, d, c, "d", t.rows);
    drawHit(setup, scene, p, d, h, color, channel.empty() ? "out" : channel, t.segments);
}

}  // namespace

Traced traceStone(Functions& f, const InspectRequest& q) {
    Setup setup = setupOf(*q.scene);
    const Surface at = surfaceAt(f, q);
    Traced t = surfaceRows(at);
    if (!at.covered) return t;
    vec3 n = f.v3("surfaceNormal", {at.nModel});
    vec3 v = f.v3("unitTowards", {at.p, setup.eyeModel});
    float cosine = glm::dot(n, v);
    // The lab's defaults, the scene's [params] and the window's sliders, as the renderer has them.
    const std::map<std::string, float>& params = f.renderer(q).params();
    const float index = params.at("index");
    const int bounces = q.step == 3 ? 0 : int(params.at("bounces") + 0.5f);  // as lab.frag rounds it
    const bool dispersion = q.step == 7 && params.at("dispersion") >= 0.5f;
    t.rows.push_back({"n = surfaceNormal(nModel)", values(n), ""});
    t.rows.push_back({"v = unitTowards(p, eye)", values(v), ""});
    t.rows.push_back({"c = n . v", {cosine}, std::isfinite(angle(n, v)) ? format("%.4g deg", angle(n, v)) : ""});
    const bool fresnel = q.step == 5 || q.step == 6 || (q.step == 7 && params.at("fresnel") >= 0.5f);
    // The mirror's share, each colour by its own index where there is dispersion.
    auto shares = [&](const std::string& c, float eta) {
        t.rows.push_back({c + "schlick(c, 1/index)", {f.f("schlick", {cosine, 1.0f / eta})}, "the mirror's share"});
        t.rows.push_back({c + "fresnelExact(c, 1/index)", {f.f("fresnelExact", {cosine, 1.0f / eta})}, ""});
    };
    if (fresnel && !dispersion) shares("", index);
    vec3 pw = toWorld(setup, at.p);
    t.segments.push_back({pw, pw + 0.4f * glm::normalize(glm::mat3(setup.model2world) * v), {0.3f, 1, 0.4f}, "v"});
    if (q.step == 6) return t;
    if (dispersion) {
        const float lambda[3] = {0.65f, 0.55f, 0.45f};
        const char* names[3] = {"red", "green", "blue"};
        const vec3 colors[3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.2f}, {0.3f, 0.5f, 1}};
        for (int ch = 0; ch < 3; ++ch) {
            float eta = f.f("diamondIndex", {lambda[ch]});
            const std::string c = std::string(names[ch]) + ": ";
            t.rows.push_back({c + format("diamondIndex(%.2f)", lambda[ch]), {eta}, ""});
            if (fresnel) shares(c, eta);
            tracePath(f, *q.scene, setup, at, n, v, eta, bounces, names[ch], colors[ch], t);
        }
    } else if (q.step == 1 || q.step == 2) {
        vec3 d = f.v3("refractLecture", {v, n, 1.0f / index});
        t.rows.push_back({"v' = refractLecture(v, n, 1/index)", values(d), ""});
        if (q.step == 2) {
            PictureHits h = hitPictures(f, *q.scene, setup, at.p, d, "", "v'", t.rows);
            drawHit(setup, *q.scene, at.p, d, h, {1, 0.6f, 0.2f}, "v'", t.segments);
        }
    } else {
        tracePath(f, *q.scene, setup, at, n, v, index, bounces, "", {1, 0.6f, 0.2f}, t);
    }
    return t;
}

}  // namespace texmap::inspector
