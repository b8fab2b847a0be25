// grader.h: grading one submission. Each lab's tests run in a child process
// (worker.cpp) with a wall-clock bound per test and a memory limit, so an
// endless loop, a driver crash or a compile error costs that lab's tests and
// nothing else. Grading reads the goldens in autograder/golden/, never
// solutions/.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lab.h"
#include "plan.h"

namespace texmap {

enum class Verdict { Pass, Fail, CompileError, Timeout, Crash, Missing, Refused };
// "pass", "fail", "compile-error", "timeout", "crash", "missing", "refused"
const char* verdictName(Verdict v);
Verdict parseVerdict(const std::string& name);

struct TestResult {
    std::string lab, id, kind, name, visibility = "visible";
    double score = 0, maxScore = 0, seconds = 0;
    Verdict verdict = Verdict::Fail;
    std::string output;  // what the student reads: the metric against its bound, and a hint
    nlohmann::json metrics = nlohmann::json::object();
};

struct GradeOptions {
    std::string backend = "auto";
    std::string reportDir;          // images for the HTML report, when set
    std::vector<std::string> labs;  // only these (empty: every lab with a plan)
    bool matchMistakes = true;
    double memoryLimitMiB = 4096;
    double setupSeconds = 30;  // context creation and compiling, per worker
    float lodShift = 0;        // added to every texture's LOD bias in image tests (graded.h)
    // Labs graded at once, each in its own worker: one student's grade on a
    // laptop uses its cores; a class batch keeps 1 and runs submissions side by side.
    int labsAtOnce = 1;
    // Compare failed images with the known mistakes' images only until one
    // image test of a worker names a mistake: `texmap mutants` checks only
    // the report's first hint, which those later matches cannot change.
    bool stopMatchingOnceNamed = false;
};

struct GradeResult {
    std::string submission, hash, renderer;
    std::vector<TestResult> tests;
    std::vector<std::string> ignored, notes;
    double seconds = 0;
    double score() const;
    double maxScore() const;
};

GradeResult gradeSubmission(const std::string& dir, const GradeOptions& options);

nlohmann::json toJson(const TestResult& t);
TestResult testFromJson(const nlohmann::json& j);
nlohmann::json toJson(const GradeResult& r);
GradeResult gradeFromJson(const nlohmann::json& j);

// The worker side (worker.cpp): runs plan.tests[from, to) and writes one
// JSON line per event to `fd`. Never returns.
[[noreturn]] void runWorker(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, size_t from, size_t to,
                            int fd, const GradeOptions& options);

}  // namespace texmap
