// grader.h: grading one submission. Each lab's tests run in a child process
// (worker.cpp) with a processor-time bound per test (the worker's threads,
// the driver's included: the same whatever else the machine runs), a
// wall-clock backstop, a memory limit and one budget for the whole
// submission, so an endless loop, a driver crash or a compile error costs
// that lab's tests and nothing else. Grading reads the goldens in autograder/golden/, never
// solutions/.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "autograder/plan.h"
#include "framework/lab.h"

namespace texmap {

enum class Verdict { Pass, Fail, CompileError, Timeout, Crash, Missing, Refused };
// Every verdict once, in the enum's order: its name in results and its
// column in the gradebook. A verdict added above and not here fails to compile.
struct VerdictName {
    Verdict verdict;
    const char* name;    // "compile-error"
    const char* column;  // "compile_error"
};
inline constexpr VerdictName kVerdicts[] = {
    {Verdict::Pass, "pass", "passed"},
    {Verdict::Fail, "fail", "failed"},
    {Verdict::CompileError, "compile-error", "compile_error"},
    {Verdict::Timeout, "timeout", "timeout"},
    {Verdict::Crash, "crash", "crash"},
    {Verdict::Missing, "missing", "missing"},
    {Verdict::Refused, "refused", "refused"},
};
inline constexpr size_t kVerdictCount = sizeof kVerdicts / sizeof kVerdicts[0];
static_assert(kVerdictCount == size_t(Verdict::Refused) + 1, "a verdict without a name");
constexpr bool verdictsInOrder() {
    for (size_t i = 0; i < kVerdictCount; ++i)
        if (size_t(kVerdicts[i].verdict) != i) return false;
    return true;
}
static_assert(verdictsInOrder(), "kVerdicts must list the verdicts in the enum's order");
const char* verdictName(Verdict v);
Verdict parseVerdict(const std::string& name);  // throws Error for a name not in kVerdicts

// A hint and how much it gives away: level 1 says what the outputs show and
// the idea involved; level 2 (a known mistake's fix) says what to change,
// and is shown only where the course turns it on (course.h).
struct Hint {
    std::string kind;  // "mistake", "placeholder", "group", "outputs", "test", "depends"
    int level = 1;
    std::string text;
    std::string mistake, task;  // a known mistake's name and task, for kind "mistake"
    std::string group;          // for kind "group": the case group it is about
    // A known mistake that changes its own function's outputs (it has a
    // recorded signature there): named on an image only if that test saw them.
    bool changesOutputs = false;
};
inline Hint levelOneHint(const std::string& kind, const std::string& text, const std::string& group = "") {
    Hint h;
    h.kind = kind, h.text = text, h.group = group;
    return h;
}

// A case group of a function test with wrong cases: its cases and points,
// and its simplest and worst wrong case as the student reads them.
struct FailingGroup {
    std::string name;
    long wrong = 0, total = 0;
    bool stiff = false;
    double earned = 0, worth = 0;  // points
    std::string simplest, worst;   // worst is empty when it is the simplest
};

// One test's result, as structure: the formats (result_formats.h) turn it
// into text, JSON, JUnit, Gradescope's results and the HTML report, each at
// the hint level the course allows. Nothing after the worker edits text.
struct TestResult {
    std::string lab, id, kind, name, visibility = "visible";
    std::string task;  // the task it checks, "L1.3"
    double score = 0, maxScore = 0, seconds = 0;
    Verdict verdict = Verdict::Fail;
    std::string summary;                // one line: the metric against its bound, or why it did not run
    std::vector<std::string> details;   // further lines: the worst pixel, the cases that were NaN
    std::vector<FailingGroup> groups;   // function tests: each group with wrong cases
    std::vector<Hint> hints;            // most specific first
    std::vector<std::string> mistakes;  // known mistakes named (their hints are in `hints`), best first
    // The student function to fix first, when another function this test
    // uses fails its own test: its task and name (the deepest such).
    std::string rootTask, rootFunction;
    std::string rootLab;  // the lab whose test that is: this one, or a lab whose file this lab borrows
    // Student functions this function test ran with the course's own
    // versions of, so that only its own function's work counts.
    std::vector<std::string> isolatedFrom;
    nlohmann::json metrics = nlohmann::json::object();
    bool named(const std::string& mistake) const;
    // A failing function test that fails some group that is not stiff: it
    // gets ordinary inputs wrong, not only extreme ones (1e-30, the critical
    // angle itself), and scenes are made of ordinary inputs. A test without
    // groups counts as ordinary.
    bool failsOrdinaryInputs() const;
};

// A result of `test` in lab `lab` with this verdict and summary: full
// points for a pass, none otherwise (a function test sets its own).
TestResult resultOf(const std::string& lab, const TestSpec& test, Verdict v, const std::string& summary);

struct GradeOptions {
    std::string backend = "auto";
    std::string reportDir;          // images for the HTML report, when set
    std::vector<std::string> labs;  // only these (empty: every lab with a plan)
    // Only the tests that check or use one of these tasks (empty: every
    // test): a change to one function is graded on what it can affect.
    std::vector<std::string> tasks;
    // Only tests of this kind, "image" or "function" (empty: both): the page
    // runs the function tests, and compares its own scenes with the goldens.
    std::string kind;
    // Which failed tests are compared with the known mistakes' recorded
    // outputs: all (a report names every known mistake it shows), or, for
    // image tests, only until one names a mistake (`texmap mutants` checks
    // only the report's first hint, which later matches cannot change; each
    // image match costs an image load), or none.
    enum class Matching { All, UntilNamed, None };
    Matching matchMistakes = Matching::All;
    // Where the solutions are: each function test runs with the course's own
    // versions of the other student functions it calls (isolate.h).
    bool isolateFunctions = true;
    int hintLevel = 1;  // the most a report shows: 1 the idea, 2 also a known mistake's fix (course.h)
    double memoryLimitMiB = 4096;
    double setupSeconds = 30;  // context creation and compiling, per worker
    float lodShift = 0;        // added to every texture's LOD bias in image tests (graded.h)
    // Labs graded at once, each in its own worker: one student's grade on a
    // laptop uses its cores; a class batch keeps 1 and runs submissions side by side.
    int labsAtOnce = 1;
    // The whole submission's time, wall clock: past it the tests not yet run
    // are timeouts with a message, and the results are still written
    // (Gradescope shows nothing at all for a run it has to kill).
    double budgetSeconds = 420;
    // Set by the grader, not by a course: when the budget ends (steady clock,
    // seconds), and the share of each test's time limit a worker started
    // after a timeout in the lab gets (1: the whole limit).
    double deadline = 0, limitScale = 1;
};

struct GradeResult {
    std::string submission, hash, renderer;
    int hintLevel = 1;  // as GradeOptions::hintLevel: what the formats show
    std::vector<TestResult> tests;
    std::vector<std::string> ignored, notes;
    double seconds = 0;
    double score() const;
    double maxScore() const;
};

GradeResult gradeSubmission(const std::string& dir, const GradeOptions& options);

// A test's bound on processor time: its plan's time_limit, scaled by
// options.limitScale, never under a second.
double timeLimitOf(const TestSpec& test, const GradeOptions& options);
// Seconds of processor time this process has used, all its threads together.
double processorSeconds();
// Makes a child process die with its parent (Linux: PR_SET_PDEATHSIG), so a
// grader killed with -9 leaves no worker running; call right after fork().
void dieWithParent(pid_t parent);

nlohmann::json toJson(const TestResult& t);
TestResult testFromJson(const nlohmann::json& j);
nlohmann::json toJson(const GradeResult& r);
GradeResult gradeFromJson(const nlohmann::json& j);

// The worker side (worker.cpp): runs plan.tests[from, to) and writes one
// JSON line per event to `fd`. Never returns.
[[noreturn]] void runWorker(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, size_t from, size_t to,
                            int fd, const GradeOptions& options);
// The same in this process, on the GL context current here, returning the
// status runWorker exits with: where no process can be forked (the page,
// which has one context and no fork) and the tests are the student's own.
int runWorkerHere(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, size_t from, size_t to, int fd,
                  const GradeOptions& options);

}  // namespace texmap
