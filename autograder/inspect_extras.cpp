// The inspector's parts that the instructor-only rows need too
// (inspect_parts.h): linked with the suites and references.
#include <map>

#include "framework/error.h"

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

Functions::Functions(const Lab& lab, std::string dir, InspectorCache* cache)
    : lab_(lab), dir_(std::move(dir)), cache_(cache ? cache : &own_) {
    // Compiled programs are the same only for the same text: a saved file makes new ones.
    std::string text;
    for (const ShaderFile& f : lab_.functionFiles(dir_)) text += f.path + "\n" + f.text;
    sources_ = dir_ + "|" + std::to_string(std::hash<std::string>()(text));
}

Functions::~Functions() = default;

Program& Functions::program(const std::string& key, const std::function<Program()>& compile) {
    const std::string full = sources_ + "|" + key;
    auto it = cache_->programs.find(full);
    if (it == cache_->programs.end()) it = cache_->programs.emplace(full, compile()).first;
    return it->second;
}

std::vector<Outputs> Functions::run(const std::string& suiteLab, const std::string& name,
                                    const std::vector<std::vector<Value>>& inputs,
                                    const std::function<std::shared_ptr<void>(Program&)>& bind) {
    const FunctionSuite* suite = findFunctionSuite(suiteLab, name);
    if (!suite) throw Error("the inspector needs " + suiteLab + "'s function suite for " + name);
    Program& probe = program("probe " + name, [&] { return compileProbe(lab_, *suite, dir_); });
    std::vector<FunctionCase> cases(inputs.size());
    for (size_t i = 0; i < inputs.size(); ++i) cases[i].in = inputs[i];
    if (!bind) return runProbe(*suite, probe, cases);
    FunctionSuite rebound = *suite;
    rebound.bind = bind;
    return runProbe(rebound, probe, cases);
}

SceneRenderer& Functions::renderer(const InspectRequest& q) {
    if (!renderer_ || rendered_ != q.scene) {
        renderer_ = std::make_unique<SceneRenderer>(*q.scene, lab_);
        rendered_ = q.scene;
    }
    for (const auto& [name, value] : q.params) renderer_->params()[name] = value;
    return *renderer_;
}

Image renderVarying(Functions& f, const InspectRequest& q, const std::string& main, int step) {
    if (step < 0) step = q.step;
    SceneRenderer& renderer = f.renderer(q);
    const std::string defines = renderer.defines(step);
    Program& program = f.program("main " + defines + main, [&] {
        const ProgramFiles files = f.lab().programFiles(f.dir());
        std::vector<ShaderFile> vertex = {{files.vertex[0], readTextFile(files.vertex[0])}};
        std::vector<ShaderFile> fragment = f.lab().functionFiles(f.dir());
        fragment.push_back({"the inspector's main", main});
        return compileProgram(vertex, fragment, defines);
    });
    Framebuffer target(q.scene->width, q.scene->height, ColorFormat::RGBA32F, q.scene->depth);
    target.bind();
    renderer.draw(program, step, q.scene->camera, q.scene->width, q.scene->height);
    return target.read();
}

}  // namespace texmap::inspector
