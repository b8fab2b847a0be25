// plan.h: a lab's test plan, autograder/plans/NN-name.toml: which scenes
// are compared with their golden images, which student functions are run on
// input grids, the points, tolerances and visibility of each, and a hint a
// student can act on when it fails.
#pragma once
#include <string>
#include <vector>

namespace texmap {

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
    std::string task;        // the task it checks, "L1.3" (tasks.h)
    int line = 0;            // in the plan file, for messages
    std::string id() const;  // "image:plane" or "function:wrapIndex"
    bool isPublic() const { return visibility == "visible"; }
};

struct TestPlan {
    std::string path, lab;
    std::vector<TestSpec> tests;
    double maxScore() const;
};

TestPlan loadPlan(const std::string& path);  // throws Error with file:line:column
std::string planPath(const std::string& root, const std::string& lab);
// Every plan under root/autograder/plans, in lab order.
std::vector<TestPlan> loadPlans(const std::string& root);

}  // namespace texmap
