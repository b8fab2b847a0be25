// `texmap bench-grade`: how long grading takes, against what it cannot take
// less than. Medians over runs; a benchmark, never a test.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "batch.h"
#include "context.h"
#include "functions.h"
#include "graded.h"
#include "grader.h"
#include "probe.h"
#include "renderer.h"
#include "stats.h"
#include "verbs.h"

namespace texmap {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One context, every distinct program compiled once and drawn once: the
// least any grader of these tests must spend, measured in a child process
// so this one never holds a GL context before forking graders.
static double lowerBound() {
    int fds[2];
    if (pipe(fds) != 0) return -1;
    pid_t pid = fork();
    if (pid == 0) {
        auto t0 = Clock::now();
        auto context = createHeadless();
        for (const TestPlan& plan : loadPlans(projectRoot())) {
            const Lab& lab = findLab(plan.lab);
            std::string dir = shaderDir(lab, true, "");
            Program program = loadProgram(lab.programFiles(dir));
            for (const TestSpec& t : plan.tests) {
                if (t.kind == "image") {
                    renderGraded(gradedRender(lab, t), lab, program);
                } else if (const FunctionSuite* suite = findFunctionSuite(lab.id, t.name)) {
                    Program probe = compileProbe(lab, *suite, dir);
                    runProbe(*suite, probe, suite->cases());
                }
            }
        }
        double seconds = since(t0);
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

static int benchGrade(int runs, int batch) {
    std::string solutions = projectRoot() + "/solutions";
    std::vector<double> lower, full;
    for (int i = 0; i < runs; ++i) lower.push_back(lowerBound());
    size_t tests = 0;
    for (int i = 0; i < runs; ++i) {
        auto t0 = Clock::now();
        tests = gradeSubmission(solutions, GradeOptions{}).tests.size();
        full.push_back(since(t0));
    }
    std::printf(
        "one full submission (%zu tests), median of %d: %.2f s; lower bound %.2f s "
        "(one context, each distinct program compiled and drawn once)\n",
        tests, runs, median(full), median(lower));
    fs::path tmp = fs::temp_directory_path() / ("texmap-bench-" + std::to_string(getpid()));
    fs::create_directories(tmp / "class");
    for (int s = 0; s < batch; ++s)
        fs::copy(solutions, tmp / "class" / ("student" + std::to_string(s)), fs::copy_options::recursive);
    for (int jobs : {1, 2}) {
        BatchOptions o;
        o.submissions = (tmp / "class").string();
        o.out = (tmp / ("out" + std::to_string(jobs))).string();
        o.jobs = jobs;
        o.quiet = true;
        auto t0 = Clock::now();
        BatchSummary summary = gradeAll(o);
        double seconds = since(t0);
        std::printf(
            "batch of %d with --jobs %d: %.1f s (%.2f s a student; lower bound %.1f s for the batch on one core)%s\n",
            batch, jobs, seconds, seconds / batch, median(lower) * batch, summary.failed ? ", SOME FAILED" : "");
    }
    fs::remove_all(tmp);
    return 0;
}

void addBenchVerbs(CLI::App& app, Verbs& verbs) {
    auto runs = std::make_shared<int>(3), batch = std::make_shared<int>(50);
    CLI::App* b =
        app.add_subcommand("bench-grade", "Benchmark grading: one submission, and a batch with --jobs 1 and 2");
    b->add_option("--runs", *runs, "Runs for the medians")->check(CLI::Range(1, 50));
    b->add_option("--batch", *batch, "Students in the batch")->check(CLI::Range(1, 1000));
    verbs.add(b, [runs, batch] { return benchGrade(*runs, *batch); });
}

}  // namespace texmap
