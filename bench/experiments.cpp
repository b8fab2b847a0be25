#include "bench/experiments.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bench/methods.h"
#include "bench/metrics.h"
#include "bench/report.h"
#include "bench/truth.h"
#include "framework/error.h"
#include "framework/format.h"
#include "framework/lab.h"
#include "framework/renderer.h"

namespace texmap::bench {

namespace fs = std::filesystem;

std::vector<std::string> sceneNames() {
    return {"floor-90", "floor-30", "floor-10", "floor-3", "one-axis", "rotated-45", "closeup"};
}

static std::string textureToml(const std::string& texture) {
    std::string head = "[[texture]]\nname = \"tex1\"\n";
    if (texture == "checker") return head + "procedural = \"checker\"\nsize = [256, 256]\ncells = 32\n";
    if (texture == "sinusoid") return head + "procedural = \"sinusoid\"\nsize = [256, 256]\n";
    if (texture == "photo") return head + "file = \"" + projectRoot() + "/labs/02-faces/assets/astronaut.png\"\n";
    throw Error("bench: unknown texture '" + texture + "' (checker, photo or sinusoid)");
}

std::string sceneToml(const std::string& name, const std::string& texture, int size) {
    std::string s = format("lab = \"01-filters\"\n[image]\nwidth = %d\nheight = %d\nbackground = [0.55, 0.7, 0.9, 1]\n",
                           size, size);
    std::string object = "[[object]]\nmesh = \"square\"\ntextures = [\"tex1\"]\n";
    if (name.rfind("floor-", 0) == 0) {
        // A floor 16 units across, 16 repeats of the texture, seen from 3
        // units away at `elevation` degrees above it: about 2.5 texels a
        // pixel where the eye looks, at 256 pixels.
        double a = std::stod(name.substr(6)) * 3.14159265358979323846 / 180;
        s += format("[camera]\neye = [0, %.9f, %.9f]\ntarget = [0, 0, 0]\nfovy = 45\n%s", 3 * std::sin(a),
                    3 * std::cos(a), std::abs(std::cos(a)) < 1e-6 ? "up = [0, 0, -1]\n" : "");
        object += "rotate = [-90, 1, 0, 0]\nscale = [8, 8, 1]\nuv_scale = [16, 16]\n";
    } else if (name == "one-axis") {
        // The square fills the picture: 8 texels a pixel across s, 1 down t.
        object += "uv_scale = [8, 1]\n";
    } else if (name == "rotated-45") {
        // 8 by 2 texels a pixel along the square's sides, turned 45 degrees.
        object += "rotate = [45, 0, 0, 1]\nuv_scale = [8, 2]\n";
    } else if (name == "closeup") {
        // 32 texels across: 8 pixels a texel at 256 pixels.
        object += "uv_scale = [0.125, 0.125]\nuv_offset = [0.3, 0.1]\n";
    } else {
        throw Error("bench: unknown scene '" + name + "'");
    }
    return s + textureToml(texture) + object;
}

// Shared by every case of one context: lab 1's solution programs, compiled
// once per variant.
struct Lab1 {
    const Lab& lab = findLab("01-filters");
    ProgramCache programs{lab.programFiles(shaderDir(lab, true, ""))};
};

// Moves the texture by `frame` steps of a fraction of a texel.
static void moveTo(Scene& scene, const glm::mat3& start, int frame, int texW, int texH) {
    scene.objects[0].texMatrix = start;
    scene.objects[0].texMatrix[2] +=
        glm::vec3(0.37f * float(frame) / float(texW), 0.23f * float(frame) / float(texH), 0);
}

struct Case {
    std::string experiment, scene, texture;
    int size;
    int positions;
};

// What measure() and runBackends() report progress through.
struct Step {
    std::function<void(const std::string&)> progress;
};

static std::vector<Row> measure(const Case& k, Lab1& lab1, const std::vector<Method>& methods, const Options& opts,
                                const Step& o, const std::string& backend, double* analytic,
                                Results* truthsOf = nullptr) {
    std::string path = projectRoot() + "/bench/" + k.scene + "-" + k.texture + ".toml";
    Scene scene = parseScene(sceneToml(k.scene, k.texture, k.size), path);
    Image texture = loadTextureImage(scene, *scene.texture("tex1"));
    const glm::mat3 start = scene.objects[0].texMatrix;
    std::vector<Picture> truths;
    double convergence = 0;
    for (int f = 0; f < k.positions; ++f) {
        moveTo(scene, start, f, texture.width, texture.height);
        Truth t = groundTruth(PlaneView(scene, 0, k.size, k.size, texture.width, texture.height), texture);
        if (!t.accepted())
            std::fprintf(stderr, "bench: %s %s %dx%d: the ground truth did not converge (N against 2N: %.2e)\n",
                         k.scene.c_str(), k.texture.c_str(), k.size, k.size, t.convergence);
        convergence = std::max(convergence, t.convergence);
        if (truthsOf) {
            truthsOf->truthLargest = std::max(truthsOf->truthLargest, t.largest);
            truthsOf->truthRefined += t.refined, truthsOf->truthUnsettled += t.unsettled;
        }
        truths.push_back(std::move(t.picture));
    }
    if (analytic && k.scene == "one-axis" && k.texture == "sinusoid")
        for (const Picture& p : truths)
            for (size_t i = 0; i < p.rgb.size(); ++i)
                if (p.covered[i]) *analytic = std::max(*analytic, std::abs(p.rgb[i].x - 0.5));
    moveTo(scene, start, 0, texture.width, texture.height);
    PlaneView view(scene, 0, k.size, k.size, texture.width, texture.height);
    MethodRunner runner(scene, lab1.lab, lab1.programs);
    std::vector<Row> rows;
    for (const Method& m : methods) {
        std::vector<Image> images;
        for (int f = 0; f < k.positions; ++f) {
            moveTo(scene, start, f, texture.width, texture.height);
            images.push_back(runner.render(m));
        }
        moveTo(scene, start, 0, texture.width, texture.height);
        FrameTimes t = runner.time(m, opts.warmup, opts.frames, opts.budget);
        Row r;
        r.experiment = k.experiment, r.scene = k.scene, r.texture = k.texture, r.backend = backend;
        r.method = m.name, r.path = pathName(m.path), r.size = k.size;
        Errors e = errors(truths[0], images[0]);
        r.rmse = e.rmse, r.largest = e.largest, r.nonFinite = e.nonFinite;
        r.flicker = flicker(truths, images);
        r.contrast = contrast(truths[0], images[0]), r.truthContrast = contrast(truths[0]);
        r.ssim = ssim(truths[0], images[0]);
        r.fetches = fetchesPerPixel(m, view, texture.width, texture.height);
        r.ms = t.ms, r.gpuMs = t.gpuMs, r.truthConvergence = convergence;
        rows.push_back(r);
        if (o.progress) o.progress(k.experiment + ": " + k.scene + " " + k.texture + " " + m.name);
    }
    return rows;
}

// Each backend in a child process: a process holds one kind of context, and
// none is made in this one before the children are done.
static void runBackends(const Options& opts, const Step& o, Results& out, int size) {
    for (Backend b : opts.backends) {
        fs::path file = fs::temp_directory_path() / format("texmap-bench-%d-%s.csv", int(getpid()), backendName(b));
        finishLoadingImageFiles();  // no child inherits a half-opened loader
        pid_t pid = fork();
        if (pid < 0) {
            out.unavailable.push_back(std::string(backendName(b)) + ": cannot start a process for it (fork failed)");
            continue;
        }
        if (pid == 0) {
            int status = 0;
            try {
                auto context = createHeadless(b);
                Lab1 lab1;
                Program::setWarnings(false);
                std::vector<Row> rows =
                    measure({"backends", "floor-10", "checker", size, 1}, lab1,
                            filterMethods(context->info().anisotropy), opts, Step{}, backendName(b), nullptr);
                std::ofstream(file) << rowsCsv(rows);
            } catch (const std::exception& e) {
                std::ofstream(file) << "unavailable: " << e.what() << "\n";
                status = 1;
            }
            std::fflush(nullptr);
            _exit(status);
        }
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        fs::remove(file);
        std::string s = text.str();
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || s.rfind("unavailable: ", 0) == 0) {
            std::string why = s.rfind("unavailable: ", 0) == 0 ? s.substr(13) : "the process ended abnormally";
            while (!why.empty() && why.back() == '\n') why.pop_back();
            why = why.substr(0, why.find('\n'));
            std::string name = backendName(b);
            out.unavailable.push_back(why.rfind(name + ":", 0) == 0 ? why : name + ": " + why);
        } else {
            for (Row& r : parseRowsCsv(s)) out.rows.push_back(r);
        }
        if (o.progress) o.progress(std::string("backends: ") + backendName(b));
    }
}

Results runExperiments(const Options& o) {
    Results out;
    const bool filters = std::count(o.labs.begin(), o.labs.end(), "01-filters") > 0;
    const int size = o.quick ? 64 : 256;
    const std::vector<int> sizes = o.quick ? std::vector<int>{32, 64} : std::vector<int>{128, 256, 512, 1024};
    const std::vector<std::string> scenes = o.quick ? std::vector<std::string>{"floor-10", "one-axis"} : sceneNames();
    const std::vector<std::string> textures = {"checker", "photo", "sinusoid"};
    ShadingOptions so;
    so.quick = o.quick, so.warmup = o.warmup, so.frames = o.frames, so.budget = o.budget;
    so.labs.clear();
    for (const std::string& lab : o.labs)
        if (lab != "01-filters") so.labs.push_back(lab);
    // Units: each backend, each method of each case (the method count is
    // known once a context says whether it filters anisotropically), each
    // shading row.
    const int cases = filters ? int(scenes.size() * textures.size() + sizes.size()) : 0;
    int done = 0, total = (filters ? int(o.backends.size()) : 0) + cases * 20 + shadingUnits(so);
    Step step{[&](const std::string& what) {
        if (o.progress) o.progress(++done, total, what);
    }};
    so.progress = step.progress;
    if (filters) runBackends(o, step, out, size);
    auto context = createHeadless();
    Program::setWarnings(false);
    out.renderer = context->info().renderer;
    if (filters) {
        Lab1 lab1;
        std::vector<Method> methods = filterMethods(context->info().anisotropy);
        total = done + cases * int(methods.size()) + shadingUnits(so);
        const std::string backend = context->info().backend;
        for (const std::string& scene : scenes)
            for (const std::string& texture : textures)
                for (Row& r : measure({"filters", scene, texture, size, o.positions}, lab1, methods, o, step, backend,
                                      &out.analyticLargest, &out))
                    out.rows.push_back(r);
        for (int s : sizes)
            for (Row& r : measure({"growth", "floor-10", "checker", s, 1}, lab1, methods, o, step, backend, nullptr))
                out.rows.push_back(r);
        markPareto(out.rows);
    }
    out.shading = runShadingExperiments(so);
    return out;
}

void markPareto(std::vector<Row>& rows) {
    auto key = [](const Row& r) {
        return r.experiment + "|" + r.scene + "|" + r.texture + "|" + std::to_string(r.size) + "|" + r.backend;
    };
    std::map<std::string, std::vector<Row*>> cases;
    for (Row& r : rows) cases[key(r)].push_back(&r);
    for (auto& [ignored, group] : cases)
        for (Row* a : group) {
            a->pareto = true;
            for (const Row* b : group) {
                if (a == b) continue;
                // Ties: errors within the truth's tolerance, times within kTimeTie.
                bool better = b->rmse < a->rmse - kTruthTolerance, noWorse = b->rmse <= a->rmse + kTruthTolerance;
                bool noSlower = b->ms <= a->ms * kTimeTie, faster = b->ms * kTimeTie < a->ms;
                if ((noSlower && better) || (faster && noWorse)) {
                    a->pareto = false;
                    break;
                }
            }
        }
}

}  // namespace texmap::bench
