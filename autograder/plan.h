// plan.h: a lab's test plan, autograder/plans/NN-name.toml: which scenes
// are compared with their golden images, which student functions are run on
// input grids, the points, tolerances and visibility of each, and a hint a
// student can act on when it fails.
#pragma once
#include <string>
#include <vector>

namespace texmap {

// A function test's cases in one group (FunctionCase::group): what they
// exercise, their share of the test's points, how they are credited and
// what to tell a student whose cases there fail.
struct CaseGroup {
    std::string name;    // as the suite labels its cases: "negative i"
    double share = 0;    // of the test's points; a plan's shares add up to 1
    bool stiff = false;  // all or nothing
    std::string hint;    // shown when this group fails
    // The clauses of the task's contract (the comment above the stub) these
    // cases test, each quoted as a phrase of its sentence (tasks.h checks
    // that every sentence has one).
    std::vector<std::string> contract;
    int line = 0;
};

// A rule of the lab (no hardware sampler in lab 1's samplers): `functions`
// and everything they call must not call any of `forbid`.
struct LabRule {
    std::string name, why;
    // Which tests a break costs: "task", the tests of the task whose function
    // breaks it (its function test, and image tests of its step); "lab",
    // every test that uses that function.
    std::string scope = "task";
    std::vector<std::string> functions, forbid;
    int line = 0;
};

// Gradescope's names: visible, hidden, after_due_date, after_published.
// "hidden" and "after_*" tests are left out of the student export.
struct TestSpec {
    std::string kind;  // "image" or "function"
    std::string name;  // scene name, or function name
    int step = 0;      // image: lecture step (0: the scene's own)
    double points = 1;
    std::string visibility = "visible";
    double timeLimit = 10;  // seconds for this test alone
    // Image tolerances, as idiff: a pixel fails above `fail`; the test fails
    // when more than `failPercent` % of pixels fail or any exceeds `hardFail`.
    double fail = 0.02, failPercent = 0.5, hardFail = 1.01;
    double tolerance = 0;  // function: allowed absolute error per component
    std::string hint;
    std::string task;  // the task it checks, "L1.3" (tasks.h)
    // every task whose function this test runs: an image's step, or a function
    // and what it calls (default: task)
    std::vector<std::string> uses;
    // function: the case groups; a group's partial credit starts above
    // `partialFrom` of its cases right, and a failing group always costs at
    // least `failCost` of the test (or all of its share, if smaller)
    std::vector<CaseGroup> groups;
    double partialFrom = 0.5, failCost = 0.15;
    // Contract phrases an image test checks (as a group's `contract`), and
    // phrases of sentences that advise rather than promise ("GLSL matrices
    // are built column by column"), which no case can test.
    std::vector<std::string> contract, advice;
    int line = 0;            // in the plan file, for messages
    std::string id() const;  // "image:plane" or "function:wrapIndex"
    bool isPublic() const { return visibility == "visible"; }
};

struct TestPlan {
    std::string path, lab;
    std::vector<TestSpec> tests;
    std::vector<LabRule> rules;
    double maxScore() const;
};

TestPlan loadPlan(const std::string& path);  // throws Error with file:line:column
std::string planPath(const std::string& root, const std::string& lab);
// Every plan under root/autograder/plans, in lab order.
std::vector<TestPlan> loadPlans(const std::string& root);

}  // namespace texmap
