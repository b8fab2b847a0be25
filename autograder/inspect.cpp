#include "autograder/inspect.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_inverse.hpp>

#include "autograder/probe.h"
#include "autograder/reference/picture_reference.h"
#include "framework/error.h"
#include "framework/format.h"
#include "framework/mesh.h"
#include "framework/renderer.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;
using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

const double kDegrees = 180.0 / 3.14159265358979323846;

// One folder's functions (the student's, or the solution's), each called
// through the probe of its function test, compiled once.
class Functions {
  public:
    Functions(const Lab& lab, std::string dir) : lab_(lab), dir_(std::move(dir)) {}

    std::vector<Outputs> run(const std::string& suiteLab, const std::string& name,
                             const std::vector<std::vector<Value>>& inputs) {
        const FunctionSuite* suite = findFunctionSuite(suiteLab, name);
        if (!suite) throw Error("the inspector needs " + suiteLab + "'s function suite for " + name);
        auto it = probes_.find(name);
        if (it == probes_.end()) it = probes_.emplace(name, compileProbe(lab_, *suite, dir_)).first;
        std::vector<FunctionCase> cases(inputs.size());
        for (size_t i = 0; i < inputs.size(); ++i) cases[i].in = inputs[i];
        return runProbe(*suite, it->second, cases);
    }
    Outputs call(const std::string& name, const std::vector<Value>& in) { return run(labOf(name), name, {in})[0]; }
    float f(const std::string& name, const std::vector<Value>& in) { return float(call(name, in)[0]); }
    vec3 v3(const std::string& name, const std::vector<Value>& in) {
        Outputs o = call(name, in);
        return vec3(float(o[0]), float(o[1]), float(o[2]));
    }
    // A matrix function, through its "...Applied" suite: the columns are
    // the matrix applied to the four unit vectors.
    mat4 matrix(const std::string& name, std::vector<Value> in) {
        std::vector<std::vector<Value>> columns;
        for (int c = 0; c < 4; ++c) {
            vec4 e(0);
            e[c] = 1;
            columns.push_back(in), columns.back().push_back(e);
        }
        std::vector<Outputs> out = run(labOf(name), name, columns);
        mat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = float(out[size_t(c)][size_t(r)]);
        return m;
    }
    // The first of `s` that the student's nearer() keeps, folding as
    // lab.frag does from best = -1; -1 where it keeps none.
    int nearest(const std::vector<float>& s, float& best) {
        best = -1;
        int seen = -1;
        for (size_t k = 0; k < s.size(); ++k)
            if (call("nearer", {s[k], best})[0] != 0) best = s[k], seen = int(k);
        return seen;
    }

  private:
    // Lab 4 calls lab 3's functions from the student's lab 3 file, as it does.
    std::string labOf(const std::string& name) const {
        return lab_.id == "04-diamond" && !findFunctionSuite("04-diamond", name) ? "03-mirror" : lab_.id;
    }
    const Lab& lab_;
    std::string dir_;
    std::map<std::string, Program> probes_;
};

// A row of the inspector's table, before the student's and the solution's
// rows are set side by side by name.
struct Row {
    std::string name;
    std::vector<double> values;
    std::string note;
};
using Rows = std::vector<Row>;

std::vector<double> values(vec3 v) {
    return {v.x, v.y, v.z};
}
std::vector<double> values(vec2 v) {
    return {v.x, v.y};
}

// Where the scene's object covers the pixel: the point and the normal the
// rasterizer interpolated there, in model space.
struct Surface {
    bool covered = false;
    vec3 p{0}, nModel{0};
};

Surface surfaceAt(const Lab& lab, const InspectRequest& q, const std::string& dir) {
    SceneRenderer renderer(*q.scene, lab);
    for (const auto& [name, value] : q.params) renderer.params()[name] = value;
    ProgramCache programs(lab.programFiles(dir));
    ReferenceRenders r = renderForReference(renderer, programs, *q.scene, q.step);
    Surface s;
    float pv[4], nv[4];
    r.position.get(q.x, q.y, pv, 4);
    r.normal.get(q.x, q.y, nv, 4);
    s.covered = pv[3] == 2.0f;
    s.p = vec3(pv[0], pv[1], pv[2]), s.nModel = vec3(nv[0], nv[1], nv[2]);
    return s;
}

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
    for (size_t k = 0; k < scene.pictures.size() && k < 6; ++k) {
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
        std::string why = "hit";
        if (s < 0) {
            float t = dP.z == 0 ? 0 : -pP.z / dP.z;
            vec2 there = vec2(pP) + t * vec2(dP);
            why = std::fabs(dP.z) < 1e-7f ? "miss: the ray is parallel to the picture's plane"
                  : t < 0                 ? "miss: the picture's plane is behind p"
                          : format("miss: the plane is met outside the picture, at (%.3g, %.3g)", there.x, there.y);
        }
        rows.push_back({at + ": s", {s}, why});
        if (s >= 0) rows.push_back({at + ": xy", values(xy), ""});
        h.s.push_back(s), h.xy.push_back(xy);
    }
    h.nearest = f.nearest(h.s, h.best);
    rows.push_back({"nearest hit (nearer)",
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

struct Traced {
    Rows rows;
    std::vector<InspectedCheck> checks;
    std::vector<InspectedSegment> segments;
};

InspectedCheck unitCheck(const std::string& name, vec3 v) {
    double len = glm::length(glm::dvec3(v));
    return {"|" + name + "| = 1", std::fabs(len - 1) < 1e-4, format("|%s| = %.7g", name.c_str(), len)};
}

// Angles in degrees between a and b.
double angle(vec3 a, vec3 b) {
    glm::dvec3 x(a), y(b);
    double c = glm::dot(x, y) / (glm::length(x) * glm::length(y));
    return std::acos(std::clamp(c, -1.0, 1.0)) * kDegrees;
}

Traced traceMirror(Functions& f, const InspectRequest& q, const Surface& at) {
    const Scene& scene = *q.scene;
    Setup setup = setupOf(scene);
    Traced t;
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

// The stone's planes as lab 4's lab.cpp hands them to lab.frag.
std::vector<vec4> facetsOf(const std::string& mesh) {
    std::vector<vec4> planes;
    MeshData m = makeMesh(mesh);
    for (size_t i = 0; i < m.indices.size(); i += 3) {
        vec3 n = m.normals[m.indices[i]];
        vec4 plane(n, glm::dot(n, m.positions[m.indices[i]]));
        bool known = false;
        for (const vec4& p : planes) known |= glm::length(p - plane) < 1e-5f;
        if (!known) planes.push_back(plane);
    }
    return planes;
}

// One colour's path through the stone, as lab.frag's throughStone takes it.
void tracePath(Functions& f, const InspectRequest& q, const Surface& at, vec3 n, vec3 v, float eta,
               const std::string& channel, vec3 color, Traced& t) {
    const Scene& scene = *q.scene;
    Setup setup = setupOf(scene);
    const std::string& mesh = scene.objects.at(0).mesh;
    const bool faceted = mesh != "sphere" && mesh != "coarse-sphere";
    const std::vector<vec4> facets = faceted ? facetsOf(mesh) : std::vector<vec4>{};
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
    const int limit = q.step == 3 ? 0 : int(q.params.count("bounces") ? q.params.at("bounces") + 0.5f : 4);
    for (int bounce = 0; !left && bounce <= limit; ++bounce) {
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
        t.rows.push_back({c + "trapped", {1}, format("still inside after %d bounces: TRAPPED_COLOR", limit)});
        return;
    }
    PictureHits h = hitPictures(f, scene, setup, p, d, c, "d", t.rows);
    drawHit(setup, scene, p, d, h, color, channel.empty() ? "out" : channel, t.segments);
}

Traced traceStone(Functions& f, const InspectRequest& q, const Surface& at) {
    Traced t;
    Setup setup = setupOf(*q.scene);
    vec3 n = f.v3("surfaceNormal", {at.nModel});
    vec3 v = f.v3("unitTowards", {at.p, setup.eyeModel});
    float cosine = glm::dot(n, v);
    auto param = [&](const char* name, float fallback) { return q.params.count(name) ? q.params.at(name) : fallback; };
    const float index = param("index", 2.4f);
    t.rows.push_back({"n = surfaceNormal(nModel)", values(n), ""});
    t.rows.push_back({"v = unitTowards(p, eye)", values(v), ""});
    t.rows.push_back({"c = n . v", {cosine}, std::isfinite(angle(n, v)) ? format("%.4g deg", angle(n, v)) : ""});
    const bool fresnel = q.step == 5 || q.step == 6 || (q.step == 7 && param("fresnel", 1) >= 0.5f);
    if (fresnel) {
        t.rows.push_back({"schlick(c, 1/index)", {f.f("schlick", {cosine, 1.0f / index})}, "the mirror's share"});
        t.rows.push_back({"fresnelExact(c, 1/index)", {f.f("fresnelExact", {cosine, 1.0f / index})}, ""});
    }
    vec3 pw = toWorld(setup, at.p);
    t.segments.push_back({pw, pw + 0.4f * glm::normalize(glm::mat3(setup.model2world) * v), {0.3f, 1, 0.4f}, "v"});
    if (q.step == 6) return t;
    if (q.step == 7 && param("dispersion", 1) >= 0.5f) {
        const float lambda[3] = {0.65f, 0.55f, 0.45f};
        const char* names[3] = {"red", "green", "blue"};
        const vec3 colors[3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.2f}, {0.3f, 0.5f, 1}};
        for (int ch = 0; ch < 3; ++ch) {
            float eta = f.f("diamondIndex", {lambda[ch]});
            t.rows.push_back({format("%s: diamondIndex(%.2f)", names[ch], lambda[ch]), {eta}, ""});
            tracePath(f, q, at, n, v, eta, names[ch], colors[ch], t);
        }
    } else if (q.step == 1 || q.step == 2) {
        vec3 d = f.v3("refractLecture", {v, n, 1.0f / index});
        t.rows.push_back({"v' = refractLecture(v, n, 1/index)", values(d), ""});
        if (q.step == 2) {
            PictureHits h = hitPictures(f, *q.scene, setup, at.p, d, "", "v'", t.rows);
            drawHit(setup, *q.scene, at.p, d, h, {1, 0.6f, 0.2f}, "v'", t.segments);
        }
    } else {
        tracePath(f, q, at, n, v, index, "", {1, 0.6f, 0.2f}, t);
    }
    return t;
}

Traced trace(const Lab& lab, Functions& f, const InspectRequest& q, const Surface& at) {
    return lab.id == "03-mirror" ? traceMirror(f, q, at) : traceStone(f, q, at);
}

bool near(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (!(std::fabs(a[i] - b[i]) <= 1e-4 * std::max(1.0, std::fabs(b[i])))) return false;
    return true;
}

}  // namespace

bool canInspect(const Lab& lab) {
    return lab.id == "03-mirror" || lab.id == "04-diamond";
}

Inspection inspectPixel(const Lab& lab, const InspectRequest& q) {
    if (!canInspect(lab)) throw Error(lab.id + ": the inspector follows labs 3 and 4's figures; not this lab");
    if (!q.scene) throw Error("inspect: no scene");
    const Scene& scene = *q.scene;
    if (q.x < 0 || q.y < 0 || q.x >= scene.width || q.y >= scene.height)
        throw Error(format("inspect: pixel (%d, %d) is outside the %dx%d image", q.x, q.y, scene.width, scene.height));
    if (scene.objects.size() != 1) throw Error(where(scene.path) + "the inspector follows one object per scene");
    Inspection in;
    in.x = q.x, in.y = q.y;
    in.heading = format("%s, scene %s, step %d, pixel (%d, %d)", lab.id.c_str(), fs::path(scene.path).stem().c_str(),
                        q.step, q.x, q.y);
    const std::string solutions = projectRoot() + "/solutions/" + lab.id;
    const bool besideSolution = !q.solution && fs::is_directory(solutions);
    try {
        Surface at = surfaceAt(lab, q, q.shaders);
        in.covered = at.covered;
        if (!at.covered) return in;
        in.quantities.push_back({"p (model space, as interpolated)", values(at.p), {}, "", false});
        in.quantities.push_back(
            {"nModel (as interpolated)", values(at.nModel), {}, format("length %.5g", glm::length(at.nModel)), false});
        Functions yours(lab, q.shaders);
        Traced mine = trace(lab, yours, q, at);
        Rows theirs;
        if (besideSolution) {
            Functions solution(lab, solutions);
            theirs = trace(lab, solution, q, at).rows;
        }
        for (const Row& r : mine.rows) {
            InspectedQuantity quantity{r.name, r.values, {}, r.note, false};
            for (const Row& s : theirs)
                if (s.name == r.name) quantity.solution = s.values, quantity.differs = !near(r.values, s.values);
            in.quantities.push_back(quantity);
        }
        for (const Row& s : theirs)
            if (std::none_of(mine.rows.begin(), mine.rows.end(), [&](const Row& r) { return r.name == s.name; }))
                in.quantities.push_back({s.name, {}, s.values, "only in the solution's path", true});
        in.checks = mine.checks;
        in.segments = mine.segments;
    } catch (const Error& e) {
        in.error = e.what();
    }
    return in;
}

nlohmann::json inspectionJson(const Inspection& in) {
    nlohmann::json j = {{"x", in.x}, {"y", in.y}, {"covered", in.covered}, {"heading", in.heading}};
    if (!in.error.empty()) j["error"] = in.error;
    j["quantities"] = nlohmann::json::array();
    for (const InspectedQuantity& q : in.quantities) {
        nlohmann::json row = {{"name", q.name}, {"yours", q.yours}};
        if (!q.solution.empty()) row["solution"] = q.solution, row["differs"] = q.differs;
        if (!q.note.empty()) row["note"] = q.note;
        j["quantities"].push_back(row);
    }
    j["checks"] = nlohmann::json::array();
    for (const InspectedCheck& c : in.checks)
        j["checks"].push_back({{"what", c.what}, {"holds", c.holds}, {"detail", c.detail}});
    j["segments"] = nlohmann::json::array();
    for (const InspectedSegment& s : in.segments)
        j["segments"].push_back(
            {{"from", {s.from.x, s.from.y, s.from.z}}, {"to", {s.to.x, s.to.y, s.to.z}}, {"label", s.label}});
    return j;
}

}  // namespace texmap
