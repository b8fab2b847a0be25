// The framework's verbs: run, demo, info, render, bench-context.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/verbs.h"
#include "autograder/graded.h"
#include "autograder/inspect.h"
#include "framework/context.h"
#include "framework/error.h"
#include "framework/image.h"
#include "framework/lab.h"
#include "framework/lecture_calls.h"
#include "framework/renderer.h"
#include "framework/runner.h"
#include "framework/stats.h"

namespace texmap {

static int info() {
    for (Backend b : allBackends()) {
        BackendReport r = probeBackend(b);
        if (r.available)
            std::printf("%-7s available  GL %s | %s | max anisotropy %.0f\n", backendName(b), r.info.version.c_str(),
                        r.info.renderer.c_str(), r.info.maxAnisotropy);
        else
            std::printf("%-7s unavailable: %s\n", backendName(b), r.whyNot.c_str());
    }
    std::printf("labs:");
    for (const Lab& lab : allLabs()) std::printf(" %s", lab.id.c_str());
    std::printf("\nroot: %s\n", projectRoot().c_str());
    return 0;
}

struct RenderOptions {
    std::vector<std::string> args;  // [LAB] SCENE
    std::string out, shaders, backend = "auto";
    bool solution = false, traceGl = false, json = false, asWebGl = false;
    int step = -1;
    std::string inspect;  // "X,Y": the inspector at that pixel instead of (or as well as) the image
};

// `render --inspect X,Y`: the inspector's numbers for one pixel, as text or JSON.
static int inspect(const Lab& lab, const Scene& scene, int step, const RenderOptions& o, const std::string& dir) {
    int x = 0, y = 0;
    char comma = 0;
    std::istringstream in(o.inspect);
    if (!(in >> x >> comma >> y) || comma != ',' || !in.eof())
        throw Error("--inspect: \"" + o.inspect + "\" is not a pixel X,Y (from the image's top-left)");
    InspectRequest q;
    q.scene = &scene, q.step = step, q.x = x, q.y = y, q.shaders = dir, q.solution = o.solution;
    Inspection found = inspectPixel(lab, q);
    std::fputs(o.json ? (inspectionJson(found).dump(2) + "\n").c_str() : inspectionText(found).c_str(), stdout);
    return found.error.empty() ? 0 : 1;
}

static int render(const RenderOptions& o) {
    const Lab* lab = o.args.size() == 2 ? &findLab(o.args[0]) : nullptr;
    if (!lab) {
        Scene named = loadScene(o.args.back());
        if (named.lab.empty())
            throw Error(where(o.args.back()) + "the scene names no lab: give one, as in `texmap render LAB SCENE`");
        lab = &findLab(named.lab);
    }
    GradedRender g = gradedRender(*lab, o.args.back(), o.step);
    const Scene& scene = g.scene;
    const int step = g.step;
    preferQuickCompiles();  // one picture, drawn once
    setWebGlRules(o.asWebGl);
    auto context = createHeadless(parseBackend(o.backend));
    // For the file written at the end (and any picture the scene reads), while
    // the program compiles: after the context, as the loader opens its driver too.
    startLoadingImageFiles();
    std::string dir = shaderDir(*lab, o.solution, o.shaders);
    checkStudentFiles(*lab, dir);
    if (!o.inspect.empty() && o.out.empty()) return inspect(*lab, scene, step, o, dir);
    if (o.out.empty()) throw Error("render: give -o FILE for the image (or --inspect X,Y for one pixel's numbers)");
    ProgramCache programs(lab->programFiles(dir));
    GlCallLog calls;
    std::optional<RecordGlCalls> recording;
    if (o.traceGl) recording.emplace(calls);
    Image image = renderScene(scene, *lab, programs, step);  // in the scene's own format
    recording.reset();
    long bad = scene.format == ColorFormat::RGBA32F ? countNonFinite(image) : 0;
    saveImage(image, o.out);
    std::printf("%s: %dx%d, lab %s step %d, %s (%s)%s\n", o.out.c_str(), scene.width, scene.height, lab->id.c_str(),
                step, context->info().backend.c_str(), context->info().renderer.c_str(),
                bad ? (", " + std::to_string(bad) + " NaN/Inf pixels").c_str() : "");
    if (o.traceGl) {
        std::printf("GL calls of lecture section 1.1 for %s (framework/lecture_calls.cpp):\n", scene.path.c_str());
        for (const std::string& call : calls.calls) std::printf("  %s\n", call.c_str());
    }
    return o.inspect.empty() ? 0 : inspect(*lab, scene, step, o, dir);
}

// One measurement in a fresh child process, so every run pays for loading
// the driver as a student's first run does.
static bool measureOnce(Backend backend, double& createMs, double& frameMs) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    finishLoadingImageFiles();  // no child inherits a half-opened loader
    pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        double result[2] = {-1, -1};
        try {
            auto t0 = std::chrono::steady_clock::now();
            auto context = createHeadless(backend);
            auto t1 = std::chrono::steady_clock::now();
            const Lab& lab = allLabs().front();
            Scene scene = loadScene(lab.scenePath("bench"));
            ProgramCache programs(lab.programFiles(shaderDir(lab, true, "")));
            renderScene(scene, lab, programs, lab.stepFor(scene));
            auto t2 = std::chrono::steady_clock::now();
            result[0] = std::chrono::duration<double, std::milli>(t1 - t0).count();
            result[1] = std::chrono::duration<double, std::milli>(t2 - t1).count();
        } catch (const Error& e) {
            std::fprintf(stderr, "%s\n", e.what());
        }
        ssize_t ignored = write(fds[1], result, sizeof result);
        (void)ignored;
        _exit(0);
    }
    close(fds[1]);
    double result[2] = {-1, -1};
    bool ok = read(fds[0], result, sizeof result) == sizeof result && result[0] >= 0;
    close(fds[0]);
    waitpid(pid, nullptr, 0);
    createMs = result[0], frameMs = result[1];
    return ok;
}

static int benchContext(int runs) {
    if (allLabs().empty()) throw Error("bench-context needs a lab to draw its first frame");
    std::printf("context creation and first frame (lab %s, scenes/bench.toml), %d fresh processes each\n",
                allLabs().front().id.c_str(), runs);
    std::printf("%-8s %14s %14s %14s\n", "backend", "create median", "frame median", "create min..max");
    for (Backend b : allBackends()) {
        std::vector<double> create, frame;
        for (int i = 0; i < runs; ++i) {
            double c, f;
            if (measureOnce(b, c, f)) create.push_back(c), frame.push_back(f);
        }
        if (create.empty()) {
            std::printf("%-8s unavailable\n", backendName(b));
            continue;
        }
        std::printf("%-8s %11.1f ms %11.1f ms %8.1f..%.1f ms\n", backendName(b), median(create), median(frame),
                    *std::min_element(create.begin(), create.end()), *std::max_element(create.begin(), create.end()));
    }
    return 0;
}

// The window compares with a golden image where no solution is at hand,
// and inspects a pixel (right click) where the lab has an inspector.
static RunOptions withGoldens(RunOptions o) {
    o.goldenFor = [lab = o.lab](const std::string& scene, int step) { return goldenFor(findLab(lab), scene, step); };
    if (canInspect(findLab(o.lab)))
        // Its probes stay compiled between clicks; the window drops it before its context goes.
        o.inspector = [lab = o.lab, cache = std::make_shared<InspectorCache>()](const InspectRequest& q) {
            return inspectPixel(findLab(lab), q, cache.get());
        };
    return o;
}

static void addRunVerbs(CLI::App& app, Verbs& verbs) {
    auto o = std::make_shared<RunOptions>();
    CLI::App* run = app.add_subcommand("run", "Open a lab in a window: hot reload, compare, steps, screenshots");
    run->add_option("lab", o->lab, "Lab, e.g. 01-filters (or 01, or filters)")->required();
    run->add_option("--scene", o->scene, "Scene to open first (name in the lab's scenes/)");
    run->add_flag("--solution", o->solution, "Run the solution instead of your files");
    run->add_option("--shaders", o->shaders, "Run the student files in this folder (a submission)");
    run->add_option("--step", o->step, "Lecture step to start at");
    run->add_option("--screenshot-dir", o->screenshotDir,
                    "Where the S key saves PNGs (default: screenshots/, git-ignored)");
    run->get_option("--solution")->excludes("--shaders");
    verbs.add(run, [o] { return runLab(withGoldens(*o)); });

    auto d = std::make_shared<RunOptions>();
    CLI::App* demo = app.add_subcommand(
        "demo", "Step through a lab's lecture steps, for class: the solution, or your files where there is none");
    demo->add_option("lab", d->lab, "Lab, e.g. 01-filters")->required();
    demo->add_option("--step", d->step, "Step to show first (Left/Right move on)");
    demo->add_option("--scene", d->scene, "Scene to open first");
    demo->add_option("--screenshot-dir", d->screenshotDir,
                     "Where the S key saves PNGs (default: screenshots/, git-ignored)");
    verbs.add(demo, [d] {
        // A student copy has no solutions/: the walk-through then runs on the student's own files.
        d->solution = std::filesystem::is_directory(projectRoot() + "/solutions/" + d->lab);
        d->lecture = true;
        return runLab(withGoldens(*d));
    });
}

void addFrameworkVerbs(CLI::App& app, Verbs& verbs) {
    addRunVerbs(app, verbs);
    verbs.add(app.add_subcommand("info", "List the headless backends (GL version, renderer) and the labs"), info);

    auto o = std::make_shared<RenderOptions>();
    CLI::App* r = app.add_subcommand("render", "Render a scene headlessly to an image file");
    r->add_option("args", o->args, "[LAB] SCENE: a scene file, or a scene name in the lab's scenes/")
        ->required()
        ->expected(1, 2);
    r->add_option("-o,--out", o->out, "Output image (PNG, EXR, ...)");
    r->add_option("--inspect", o->inspect,
                  "X,Y: print the lecture's quantities at this pixel (labs 3 and 4), from your functions");
    r->add_flag("--json", o->json, "With --inspect: print them as JSON");
    r->add_flag("--solution", o->solution, "Use solutions/ instead of the student files in labs/");
    r->add_option("--shaders", o->shaders, "Use the student files in this folder (a submission)");
    r->add_option("--step", o->step, "Lecture step to show (default: the scene's, else the last)");
    r->add_option("--backend", o->backend, "Headless backend")->check(CLI::IsMember(backendChoices()));
    r->add_flag("--as-webgl", o->asWebGl,
                "Render as the browser page does: WebGL 2's rules (no border colour, no LOD bias, seamless cube "
                "maps)");
    r->add_flag("--trace-gl", o->traceGl,
                "Print the texture calls made for the scene (framework/lecture_calls.cpp), with their values");
    r->get_option("--solution")->excludes("--shaders");
    verbs.add(r, [o] { return render(*o); });

    auto runs = std::make_shared<int>(7);
    CLI::App* b = app.add_subcommand("bench-context", "Benchmark context creation and first frame per backend");
    b->add_option("--runs", *runs, "Fresh processes per backend")->check(CLI::Range(1, 100));
    verbs.add(b, [runs] { return benchContext(*runs); });
}

}  // namespace texmap
