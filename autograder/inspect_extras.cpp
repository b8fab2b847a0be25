// The inspector's parts that the instructor-only rows need too
// (inspect_parts.h): linked with the suites and references.
#include <map>

#include "autograder/inspect_parts.h"
#include "framework/files.h"
#include "framework/framebuffer.h"
#include "framework/renderer.h"

namespace texmap::inspector {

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

}  // namespace texmap::inspector
