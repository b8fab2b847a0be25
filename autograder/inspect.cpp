#include "autograder/inspect.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "autograder/inspect_parts.h"
#include "framework/error.h"
#include "framework/format.h"

namespace texmap {
namespace inspector {

using glm::vec3;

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

Surface surfaceAt(Functions& f, const InspectRequest& q) {
    const char* point = "in vec3 pModel; out vec4 outColor; void main() { outColor = vec4(pModel, 2.0); }\n";
    const char* normal = "in vec3 nModel; out vec4 outColor; void main() { outColor = vec4(nModel, 2.0); }\n";
    glm::vec4 pv, nv;
    renderVarying(f, q, point).get(q.x, q.y, &pv.x, 4);
    renderVarying(f, q, normal).get(q.x, q.y, &nv.x, 4);
    Surface s;
    s.covered = pv.w == 2.0f;
    s.p = vec3(pv), s.nModel = vec3(nv);
    return s;
}

}  // namespace inspector

namespace {

namespace fs = std::filesystem;
using namespace inspector;

bool near(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (!(std::fabs(a[i] - b[i]) <= 1e-4 * std::max(1.0, std::fabs(b[i])))) return false;
    return true;
}

Traced trace(const Lab& lab, Functions& f, const InspectRequest& q) {
    Traced t = lab.id == "01-filters"  ? traceFilters(f, q)
               : lab.id == "02-faces"  ? traceFaces(f, q)
               : lab.id == "03-mirror" ? traceMirror(f, q)
                                       : traceStone(f, q);
    if (t.covered) addTraceExtras(f, q, t);
    return t;
}

}  // namespace

bool canInspect(const Lab& lab) {
    return lab.id == "01-filters" || lab.id == "02-faces" || lab.id == "03-mirror" || lab.id == "04-diamond";
}

Inspection inspectPixel(const Lab& lab, const InspectRequest& q, InspectorCache* cache) {
    if (!canInspect(lab)) throw Error(lab.id + ": this lab has no inspector");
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
        Functions yours(lab, q.shaders, cache);
        Traced mine = trace(lab, yours, q);
        in.covered = mine.covered;
        if (!mine.covered) return in;
        Rows theirs;
        if (besideSolution) {
            Functions solution(lab, solutions, cache);
            InspectRequest fromSolution = q;
            fromSolution.shaders = solutions;
            theirs = trace(lab, solution, fromSolution).rows;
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
