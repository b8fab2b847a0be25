// `texmap bench-grade`: how long grading takes, cold (a student's files are
// always new to the driver) and warm, against the least it can take; and
// `texmap bench-frames`: the time per frame of every lecture step at
// 1280x720. Medians over runs; benchmarks, never tests.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/verbs.h"
#include "autograder/batch.h"
#include "autograder/functions.h"
#include "autograder/graded.h"
#include "autograder/grader.h"
#include "autograder/inspect.h"
#include "autograder/mistakes.h"
#include "autograder/probe.h"
#include "framework/context.h"
#include "framework/files.h"
#include "framework/format.h"
#include "framework/framebuffer.h"
#include "framework/renderer.h"
#include "framework/room.h"
#include "framework/stats.h"

namespace texmap {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The labs benchmarked (empty: all of them); --lab.
static std::vector<std::string> chosenLabs;

static bool chosen(const std::string& lab) {
    return chosenLabs.empty() || std::find(chosenLabs.begin(), chosenLabs.end(), lab) != chosenLabs.end();
}

// `texmap grade`'s --lab options for the chosen labs.
static std::string labArguments() {
    std::string args;
    for (const std::string& lab : chosenLabs) args += " --lab " + lab;
    return args;
}

static double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Mesa reads this when a context is made, in each worker: set here, before
// any is forked, it holds for everything below.
static void coldCache(bool cold) {
    if (cold)
        setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    else
        unsetenv("MESA_SHADER_CACHE_DISABLE");
}

// The cold floor: one context, each distinct program variant the graded
// tests need compiled once (each lab's step programs, each function's probe)
// and each graded scene and probe drawn once, all in one process with no
// comparing, reporting or isolation. Measured in a child, so this process
// never holds a GL context before forking graders.
static double floorSeconds() {
    int fds[2];
    if (pipe(fds) != 0) return -1;
    finishLoadingImageFiles();  // no child inherits a half-opened loader
    pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        double seconds = -1;
        try {
            auto t0 = Clock::now();
            preferQuickCompiles();  // as the grader's workers compile
            auto context = createHeadless();
            for (const TestPlan& plan : loadPlans(projectRoot())) {
                if (!chosen(plan.lab)) continue;
                const Lab& lab = findLab(plan.lab);
                std::string dir = shaderDir(lab, true, "");
                ProgramCache programs(lab.programFiles(dir));
                for (const TestSpec& t : plan.tests) {
                    if (t.kind == "image") {
                        renderGraded(gradedRender(lab, t), lab, programs);
                    } else if (const FunctionSuite* suite = findFunctionSuite(lab.id, t.name)) {
                        Program probe = compileProbe(lab, *suite, dir);
                        runProbe(*suite, probe, suite->cases());
                    }
                }
            }
            seconds = since(t0);
        } catch (const Error& e) {
            std::fprintf(stderr, "%s\n", e.what());
        }
        ssize_t ignored = write(fds[1], &seconds, sizeof seconds);
        (void)ignored;
        _exit(0);
    }
    close(fds[1]);
    double seconds = -1;
    if (read(fds[0], &seconds, sizeof seconds) != sizeof seconds) seconds = -1;
    close(fds[0]);
    waitpid(pid, nullptr, 0);
    return seconds;
}

// A whole `texmap grade` process, as a student runs it.
static double wholeProcess(const std::string& args) {
    auto t0 = Clock::now();
    std::string self = fs::read_symlink("/proc/self/exe").string();
    std::string command = "\"" + self + "\" " + args + " > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) return -1;
    return since(t0);
}

// Submissions for the benchmark: the solutions, and the solutions with one
// known mistake each (every `stride`-th of all labs' mistakes).
struct Submissions {
    fs::path root;
    std::vector<fs::path> failing;
};

static Submissions makeSubmissions(int failingCount) {
    Submissions s;
    s.root = fs::temp_directory_path() / ("texmap-bench-" + std::to_string(getpid()));
    fs::create_directories(s.root);
    std::vector<std::pair<const Lab*, SolutionChange>> all;
    for (const Lab& lab : allLabs())
        if (chosen(lab.id))
            for (SolutionChange& m : loadMistakes(lab)) all.emplace_back(&lab, std::move(m));
    size_t stride = std::max<size_t>(1, all.size() / size_t(std::max(1, failingCount)));
    for (size_t i = 0; i < all.size() && int(s.failing.size()) < failingCount; i += stride) {
        fs::path dir = s.root / ("mistake-" + all[i].second.name);
        fs::copy(projectRoot() + "/solutions", dir, fs::copy_options::recursive);
        fs::remove_all(dir / all[i].first->id);
        writeMistake(*all[i].first, all[i].second, shaderDir(*all[i].first, true, ""),
                     (dir / all[i].first->id).string());
        s.failing.push_back(dir);
    }
    return s;
}

static double gradeSeconds(const std::string& dir, int labsAtOnce) {
    GradeOptions o;
    o.labsAtOnce = labsAtOnce;
    o.labs = chosenLabs;
    auto t0 = Clock::now();
    gradeSubmission(dir, o);
    return since(t0);
}

static void gradingTable(bool cold, int runs, const Submissions& subs, double floor) {
    coldCache(cold);
    const std::string solutions = projectRoot() + "/solutions";
    const std::string grade = "grade --solution" + labArguments();
    if (!cold) gradeSeconds(solutions, 2), wholeProcess(grade);  // fills the cache
    std::vector<double> side, one, whole;
    for (int i = 0; i < runs; ++i) {
        side.push_back(gradeSeconds(solutions, 2));
        one.push_back(gradeSeconds(solutions, 1));
        whole.push_back(wholeProcess(grade));
    }
    std::vector<double> failing;
    for (const fs::path& dir : subs.failing) {
        if (!cold) gradeSeconds(dir.string(), 2);
        std::vector<double> t;
        for (int i = 0; i < runs; ++i) t.push_back(gradeSeconds(dir.string(), 2));
        failing.push_back(median(t));
    }
    std::printf("\n%s shader cache%s, median of %d:\n", cold ? "cold" : "warm",
                cold ? " (MESA_SHADER_CACHE_DISABLE=true)" : " (the same files graded once before)", runs);
    std::printf("  solutions, labs side by side (texmap grade's default)   %6.2f s\n", median(side));
    std::printf("  solutions, one lab at a time (grade-all's way)          %6.2f s\n", median(one));
    std::printf("  solutions, the whole `texmap grade --solution` process  %6.2f s\n", median(whole));
    if (!failing.empty())
        std::printf(
            "  failing submissions (%zu, one known mistake each)        %6.2f s median, %.2f s worst: "
            "%.2fx the solutions\n",
            failing.size(), median(failing), *std::max_element(failing.begin(), failing.end()),
            median(failing) / median(side));
    if (cold)
        std::printf(
            "  cold floor (defined below)                              %6.2f s: labs side by side are "
            "%.2fx it, one at a time %.2fx\n",
            floor, median(side) / floor, median(one) / floor);
}

// Distinct submissions (a comment of their own in every student file), a
// known mistake in every fifth, graded as a class with 1 and 2 jobs, cold.
static void batchTable(int batch, const Submissions& subs) {
    coldCache(true);
    fs::path cls = subs.root / "class";
    fs::create_directories(cls);
    for (int i = 0; i < batch; ++i) {
        fs::path from = i % 5 == 4 && !subs.failing.empty() ? subs.failing[size_t(i / 5) % subs.failing.size()]
                                                            : fs::path(projectRoot() + "/solutions");
        fs::path to = cls / ("student" + std::to_string(i));
        fs::copy(from, to, fs::copy_options::recursive);
        for (const auto& e : fs::recursive_directory_iterator(to))
            if (e.is_regular_file() && e.path().extension() == ".glsl")
                std::ofstream(e.path(), std::ios::app) << "// student " << i << "\n";
    }
    std::printf("\nclass of %d distinct submissions (every fifth with a known mistake), cold:\n", batch);
    double first = 0;
    for (int jobs : {1, 2}) {
        BatchOptions o;
        o.submissions = cls.string();
        o.out = (subs.root / ("out" + std::to_string(jobs))).string();
        o.jobs = jobs;
        o.quiet = true;
        auto t0 = Clock::now();
        BatchSummary summary = gradeAll(o);
        double seconds = since(t0);
        if (jobs == 1) first = seconds;
        std::printf("  texmap grade-all --jobs %d   %6.1f s (%.2f s a student)%s%s\n", jobs, seconds, seconds / batch,
                    jobs == 2 ? format(", %.2fx faster than --jobs 1", first / seconds).c_str() : "",
                    summary.failed ? ", SOME FAILED" : "");
    }
}

static int benchGrade(int runs, int batch, int failing, bool batchOnly) {
    Submissions subs = makeSubmissions(failing);
    std::string labs;
    for (const TestPlan& plan : loadPlans(projectRoot()))
        if (chosen(plan.lab)) labs += (labs.empty() ? "" : ", ") + plan.lab;
    if (labs.empty())
        throw Error("bench-grade: no test plan for the labs asked for (--lab); texmap info lists the labs");
    std::printf("grading %s, this machine: %ld cores\n", labs.c_str(), sysconf(_SC_NPROCESSORS_ONLN));
    if (!batchOnly) {
        coldCache(true);
        std::vector<double> floors;
        for (int i = 0; i < runs; ++i) floors.push_back(floorSeconds());
        double floor = median(floors);
        gradingTable(true, runs, subs, floor);
        gradingTable(false, runs, subs, floor);
        std::printf(
            "\ncold floor: one process, one context; each lab's step programs and each function's probe compiled "
            "once (its cases generated), each graded scene and each probe drawn once; no comparing, reporting or "
            "isolation (median of %d: %.2f s)\n",
            runs, floor);
    }
    if (batch > 0) batchTable(batch, subs);
    fs::remove_all(subs.root);
    coldCache(false);
    return 0;
}

// Every lecture step of every lab at 1280x720: the scene that names the
// step, else the lab's first scene; frames after a warm-up, each ended by
// glFinish, so the time is the whole frame's.
// Also, per step: the frame with the window's room (the hung pictures) and
// the inspector's rays of the centre pixel drawn over it, and how long the
// inspector takes for that pixel (one right click: its probes compiled and
// run, the solution's beside the student's files, here both the solution).
static int benchFrames(int frames, int warmup) {
    auto context = createHeadless();
    Program::setWarnings(false);
    std::printf("frame time per lecture step at 1280x720, median of %d frames after %d (glFinish in each), %s\n",
                frames, warmup, context->info().renderer.c_str());
    std::printf("%-11s %4s  %-20s %9s %7s %14s %17s\n", "lab", "step", "scene", "ms/frame", "fps", "+room+rays ms",
                "inspect ms 1st/re");
    RoomOverlay room;
    InspectorCache cache;  // as the window keeps it: the first click compiles, the rest reuse
    for (const Lab& lab : allLabs()) {
        std::string dir = shaderDir(lab, true, "");
        ProgramCache programs(lab.programFiles(dir));
        for (int step = 1; step <= lab.lastStep(); ++step) {
            std::string name = sceneShowingStep(lab, step);
            Scene scene = loadScene(lab.scenePath(name));
            scene.width = 1280, scene.height = 720;
            SceneRenderer renderer(scene, lab);
            Inspection inspected;
            std::vector<double> inspectMs;
            double firstInspect = -1;
            if (canInspect(lab))
                for (int i = 0; i < 4; ++i) {
                    InspectRequest q;
                    q.scene = &scene, q.step = step, q.x = 640, q.y = 360, q.shaders = dir, q.solution = true;
                    q.params = renderer.params();
                    auto t0 = Clock::now();
                    inspected = inspectPixel(lab, q, &cache);
                    (i == 0 ? firstInspect : inspectMs.emplace_back()) = since(t0) * 1000;
                }
            Framebuffer target(1280, 720, scene.format, scene.depth);
            const double m = medianFrameMs(renderer, programs, step, scene.camera, target, frames, warmup);
            const double withOverlays =
                medianFrameMs(renderer, programs, step, scene.camera, target, frames, warmup, [&] {
                    room.drawPictures(scene, renderer, scene.camera, 1280, 720);
                    room.drawSegments(inspected.segments, scene.camera, 1280, 720);
                });
            std::printf("%-11s %4d  %-20s %9.2f %7.1f %14.2f %17s%s\n", lab.id.c_str(), step, name.c_str(), m, 1000 / m,
                        withOverlays,
                        inspectMs.empty() ? "-" : format("%.0f / %.0f", firstInspect, median(inspectMs)).c_str(),
                        1000 / withOverlays < 30 ? "  (under 30 fps)" : "");
        }
    }
    return 0;
}

void addBenchVerbs(CLI::App& app, Verbs& verbs) {
    auto runs = std::make_shared<int>(3), batch = std::make_shared<int>(50), failing = std::make_shared<int>(6);
    auto batchOnly = std::make_shared<bool>(false);
    CLI::App* b = app.add_subcommand(
        "bench-grade", "Benchmark grading, cold and warm: solutions, failing submissions, the floor, a class batch");
    b->add_option("--runs", *runs, "Runs for the medians")->check(CLI::Range(1, 50));
    b->add_option("--batch", *batch, "Students in the class batch (0: none)")->check(CLI::Range(0, 1000));
    b->add_option("--failing", *failing, "Failing submissions, one known mistake each")->check(CLI::Range(0, 100));
    b->add_flag("--batch-only", *batchOnly, "Only the class batch");
    b->add_option("--lab", chosenLabs, "Only this lab (repeatable; the class batch grades all labs)");
    verbs.add(b, [runs, batch, failing, batchOnly] { return benchGrade(*runs, *batch, *failing, *batchOnly); });

    auto frames = std::make_shared<int>(100), warmup = std::make_shared<int>(10);
    CLI::App* f = app.add_subcommand("bench-frames", "Benchmark the time per frame of every lecture step at 1280x720");
    f->add_option("--frames", *frames, "Frames measured per step")->check(CLI::Range(1, 10000));
    f->add_option("--warmup", *warmup, "Frames drawn first and not measured")->check(CLI::Range(0, 1000));
    verbs.add(f, [frames, warmup] { return benchFrames(*frames, *warmup); });
}

}  // namespace texmap
