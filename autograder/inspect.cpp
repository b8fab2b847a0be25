#include "autograder/inspect.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "autograder/inspect_parts.h"
#include "autograder/reference/picture_reference.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/format.h"
#include "framework/framebuffer.h"
#include "framework/renderer.h"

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

namespace {
std::map<std::string, std::vector<TraceExtra>>& extras() {
    static std::map<std::string, std::vector<TraceExtra>> all;
    return all;
}
}  // namespace

bool registerTraceExtra(const std::string& lab, TraceExtra extra) {
    extras()[lab].push_back(std::move(extra));
    return true;
}

void addTraceExtras(Functions& f, const InspectRequest& q, Traced& t) {
    for (const TraceExtra& extra : extras()[f.lab().id]) extra(f, q, t);
}

Row* findRow(Rows& rows, const std::string& name) {
    for (Row& r : rows)
        if (r.name == name) return &r;
    return nullptr;
}

Image renderVarying(const Lab& lab, const InspectRequest& q, const std::string& dir, const std::string& main,
                    int step) {
    if (step < 0) step = q.step;
    SceneRenderer renderer(*q.scene, lab);
    for (const auto& [name, value] : q.params) renderer.params()[name] = value;
    const ProgramFiles files = lab.programFiles(dir);
    std::vector<ShaderFile> vertex = {{files.vertex[0], readTextFile(files.vertex[0])}};
    std::vector<ShaderFile> fragment = lab.functionFiles(dir);
    fragment.push_back({"the inspector's main", main});
    Program program = compileProgram(vertex, fragment, renderer.defines(step));
    Framebuffer target(q.scene->width, q.scene->height, ColorFormat::RGBA32F, q.scene->depth);
    target.bind();
    renderer.draw(program, step, q.scene->camera, q.scene->width, q.scene->height);
    return target.read();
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

Inspection inspectPixel(const Lab& lab, const InspectRequest& q) {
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
        Functions yours(lab, q.shaders);
        Traced mine = trace(lab, yours, q);
        in.covered = mine.covered;
        if (!mine.covered) return in;
        Rows theirs;
        if (besideSolution) {
            Functions solution(lab, solutions);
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
