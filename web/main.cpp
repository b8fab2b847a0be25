// texmap-web: the labs in a browser page (page/index.html starts it).
//
//   run LAB [--scene S] [--step N] [--solution]   the runner window, in the page's canvas
//   render-steps OUT [--solution]                 each lab's scene for each step, as
//                                                 PNGs in OUT with OUT/steps.json
//                                                 (the web test compares them natively)
//   test LAB [--json FILE]                        the lab's visible function tests on
//                                                 the files in labs/, as `texmap grade`
//   bench-frames OUT [--frames N] [--warmup N]    `texmap bench-frames` in the page, on
//                                                 the solutions: OUT is JSON (web/tests/bench.py)
//
// The tree is at /texmap in the page's file system (page/site.py packs it):
// the labs, their scenes and assets, the goldens and cases a student copy
// ships. The page writes the student's edits into it; the runner reloads
// them as it does files saved natively.
#include <emscripten.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "autograder/course.h"
#include "autograder/grader.h"
#include "autograder/result_formats.h"
#include "framework/context.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/format.h"
#include "framework/framebuffer.h"
#include "framework/image.h"
#include "framework/lab.h"
#include "framework/program.h"
#include "framework/renderer.h"
#include "framework/runner.h"
#include "framework/scene.h"

namespace fs = std::filesystem;
using texmap::Lab;

namespace {

// The golden image of a scene at a step, from the lab's manifest (the
// grader's own lookup needs the plan's reader, which is native only).
std::string goldenFor(const Lab& lab, const std::string& scene, int step) {
    const std::string dir = texmap::projectRoot() + "/autograder/golden/" + lab.id;
    std::ifstream in(dir + "/manifest.json");
    if (!in) return "";
    nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
    if (manifest.is_discarded() || !manifest.contains("images")) return "";
    for (const auto& [file, image] : manifest["images"].items())
        if (image.value("scene", "") == scene && image.value("step", 0) == step) return dir + "/" + file;
    return "";
}

// What the page shows around the canvas: the labs to choose from, this
// lab's steps, and the files its editor opens (the student's, and the
// earlier lab's that this one calls), as paths under /texmap.
void tellPage(const Lab& lab) {
    nlohmann::json page = {{"id", lab.id}, {"title", lab.title}};
    for (const Lab& l : texmap::allLabs()) page["labs"].push_back({{"id", l.id}, {"title", l.title}});
    for (const auto& step : lab.steps) page["steps"].push_back(step.title);
    for (const auto& f : lab.studentFiles) page["files"].push_back("labs/" + lab.id + "/" + f);
    for (const auto& f : lab.borrowedFiles) page["files"].push_back("labs/" + f);
    const std::string text = page.dump();
    EM_ASM(
        {
            if (Module.onLab) Module.onLab(JSON.parse(UTF8ToString($0)));
        },
        text.c_str());
}

int run(texmap::RunOptions o) {
    const Lab& lab = texmap::findLab(o.lab);
    tellPage(lab);
    o.goldenFor = [&lab](const std::string& scene, int step) { return goldenFor(lab, scene, step); };
    // The page offers each screenshot as a download, and marks compile errors in its editor.
    o.saved = [](const std::string& path) {
        EM_ASM(
            {
                if (Module.onSaved) Module.onSaved(UTF8ToString($0));
            },
            path.c_str());
    };
    o.compiled = [](const std::string& error) {
        EM_ASM(
            {
                if (Module.onCompiled) Module.onCompiled(UTF8ToString($0));
            },
            error.c_str());
    };
    o.screenshotDir = "/screenshots";
    return texmap::runLab(o);
}

// One lab's scene for each of its steps, rendered as the grader renders
// them, for the web test; errors are recorded, not thrown, so one bad
// step does not hide the others.
int renderSteps(const std::string& out, bool solution) {
    auto context = texmap::createHeadless(texmap::Backend::Window);
    nlohmann::json steps = nlohmann::json::array();
    for (const Lab& lab : texmap::allLabs()) {
        texmap::ProgramCache programs(lab.programFiles(texmap::shaderDir(lab, solution, "")));
        for (int step = 1; step <= lab.lastStep(); ++step) {
            nlohmann::json s = {{"lab", lab.id}, {"step", step}};
            try {
                const std::string scene = texmap::sceneShowingStep(lab, step);
                s["scene"] = scene;
                s["golden"] = goldenFor(lab, scene, step);
                const std::string file = lab.id + "/" + scene + "@" + std::to_string(step) + ".png";
                fs::create_directories(fs::path(out) / lab.id);
                texmap::Scene loaded = texmap::loadScene(lab.scenePath(scene));
                loaded.format = texmap::ColorFormat::RGBA32F;  // as graded: float, saved as 8-bit PNG
                texmap::saveImage(texmap::renderScene(loaded, lab, programs, step), out + "/" + file);
                s["image"] = file;
            } catch (const std::exception& e) {
                s["error"] = e.what();
            }
            steps.push_back(s);
        }
    }
    std::ofstream(out + "/steps.json") << steps.dump(1) << "\n";
    std::printf("render-steps: %zu images in %s (%s)\n", steps.size(), out.c_str(), context->info().renderer.c_str());
    return 0;
}

// Each step's frame time at 1280x720, as `texmap bench-frames` measures it
// natively, on the solutions the benchmark put in the page.
int benchFrames(const std::string& out, int frames, int warmup) {
    auto context = texmap::createHeadless(texmap::Backend::Window);
    nlohmann::json steps = nlohmann::json::array();
    for (const Lab& lab : texmap::allLabs()) {
        texmap::ProgramCache programs(lab.programFiles(texmap::shaderDir(lab, true, "")));
        for (int step = 1; step <= lab.lastStep(); ++step) {
            const std::string name = texmap::sceneShowingStep(lab, step);
            texmap::Scene scene = texmap::loadScene(lab.scenePath(name));
            scene.width = 1280, scene.height = 720;
            texmap::SceneRenderer renderer(scene, lab);
            texmap::Framebuffer target(1280, 720, scene.format, scene.depth);
            const double ms = texmap::medianFrameMs(renderer, programs, step, scene.camera, target, frames, warmup);
            steps.push_back({{"lab", lab.id}, {"step", step}, {"scene", name}, {"ms", ms}});
        }
    }
    // The browser's GL_RENDERER is "WebKit WebGL" whatever draws; the debug extension names it.
    char unmasked[256] = "";
    EM_ASM(
        {
            const ext = GLctx.getExtension("WEBGL_debug_renderer_info");
            if (ext) stringToUTF8(GLctx.getParameter(ext.UNMASKED_RENDERER_WEBGL), $0, $1);
        },
        unmasked, sizeof unmasked);
    const std::string renderer = *unmasked ? unmasked : context->info().renderer;
    std::ofstream(out)
        << nlohmann::json{{"renderer", renderer}, {"frames", frames}, {"warmup", warmup}, {"steps", steps}}.dump(1)
        << "\n";
    return 0;
}

// The lab's visible function tests on the student's files in labs/, with
// the local grade's groups, verdicts and hints: the text for the page, and
// the results as JSON into `json` where given. The image tests stay native
// (`texmap grade`): the page compares its scenes with the goldens itself.
std::string testFunctions(const std::string& lab, const std::string& json) {
    // The probes draw their results into float images, which WebGL 2 does
    // only with this extension (asking for it turns it on).
    if (!EM_ASM_INT({ return GLctx.getExtension("EXT_color_buffer_float") ? 1 : 0; }))
        return "The function tests cannot run in this browser: its WebGL 2 has no EXT_color_buffer_float, and the "
               "tests read their results from float images. The lab itself runs here; run the tests with "
               "./texmap grade, or in a browser that has it (Chromium's and Firefox's do).\n";
    texmap::GradeOptions options;
    options.labs = {lab};
    options.kind = "function";
    options.backend = "window";  // the page's own context (context.h)
    options.budgetSeconds = 0;
    options.hintLevel = texmap::hintLevelFor(texmap::loadCourse(texmap::projectRoot()), "", std::time(nullptr));
    texmap::GradeResult r = texmap::gradeSubmission(texmap::projectRoot() + "/labs", options);
    if (!json.empty()) texmap::writeFileAtomic(json, texmap::formatResult(r, "json"));
    long more = 0;
    for (const texmap::TestResult& t : r.tests) more += t.metrics.value("cases_not_here", 0L);
    std::string text = texmap::formatText(r, false);
    // As the student copy's README says of its local grade: what runs here is not all.
    text +=
        "\nThe course's grader runs more: " +
        (more > 0 ? texmap::format("%ld more cases of these tests (here: the visible ones), ", more) : std::string()) +
        "the image tests (here: C compares each step with its golden image) and any hidden tests. A full "
        "score here is a good sign, not a promise.\n";
    return text;
}

}  // namespace

// The page's Tests button: the text it shows, or why none could be made.
extern "C" EMSCRIPTEN_KEEPALIVE const char* texmap_test(const char* lab, const char* json) {
    static std::string text;
    try {
        text = testFunctions(lab, json);
    } catch (const std::exception& e) {
        text = std::string("the tests could not run: ") + e.what() + "\n";
    }
    return text.c_str();
}

// The page sizes the canvas to the space it has (in CSS pixels).
extern "C" EMSCRIPTEN_KEEPALIVE void texmap_resize(int width, int height) {
    if (GLFWwindow* window = glfwGetCurrentContext()) glfwSetWindowSize(window, width, height);
}

// The page wrote a student file (its editor saved, or the student's folder changed).
extern "C" EMSCRIPTEN_KEEPALIVE void texmap_reload() {
    texmap::reloadStudentFiles();
}

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    texmap::setGlslDialect(texmap::GlslDialect::Es300);
    CLI::App app{"Texmap Labs in a browser"};
    app.require_subcommand(1);
    texmap::RunOptions o;
    CLI::App* r = app.add_subcommand("run", "Open a lab in the page's canvas");
    r->add_option("lab", o.lab)->required();
    r->add_option("--scene", o.scene);
    r->add_option("--step", o.step);
    r->add_flag("--solution", o.solution);
    std::string out;
    bool solution = false;
    CLI::App* rs = app.add_subcommand("render-steps", "Render each lab's scene for each step");
    rs->add_option("out", out)->required();
    rs->add_flag("--solution", solution);
    int frames = 30, warmup = 5;
    CLI::App* bf = app.add_subcommand("bench-frames", "Each step's frame time at 1280x720, on the solutions");
    bf->add_option("out", out)->required();
    bf->add_option("--frames", frames)->check(CLI::Range(1, 10000));
    bf->add_option("--warmup", warmup)->check(CLI::Range(0, 1000));
    std::string json;
    CLI::App* t = app.add_subcommand("test", "Run a lab's visible function tests on labs/");
    t->add_option("lab", o.lab)->required();
    t->add_option("--json", json, "Also write the results as JSON here");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (r->parsed()) return run(o);
        if (bf->parsed()) return benchFrames(out, frames, warmup);
        if (t->parsed()) {
            auto context = texmap::createHeadless(texmap::Backend::Window);
            std::fputs(testFunctions(o.lab, json).c_str(), stdout);
            return 0;
        }
        return renderSteps(out, solution);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        EM_ASM(
            {
                if (Module.onFailed) Module.onFailed(UTF8ToString($0));
            },
            e.what());
        return 1;
    }
}
