// batch.h: grading a class. Every folder in SUBMISSIONS is one student.
// Each result is written atomically to OUT/students/<name>/result.json
// with the key it was graded under (the submission's content hash and the
// grader's plans and goldens), so a rerun after a crash, a kill -9 or a late
// submission regrades only what changed. OUT/gradebook.csv is rewritten
// atomically at the end.
#pragma once
#include <map>
#include <string>

#include "autograder/grader.h"

namespace texmap {

struct BatchOptions {
    std::string submissions, out;
    int jobs = 1;
    bool report = false;  // an HTML report per student
    bool quiet = false;   // no line per student
    GradeOptions grade;
    // The labs graded for these students, where not grade.labs (texmap
    // mutants: each known mistake only on its own lab).
    std::map<std::string, std::vector<std::string>> labsOf;
    // The tasks whose tests are graded for these students (grade.tasks for
    // one): texmap mutants grades each change on the tests it can affect.
    std::map<std::string, std::vector<std::string>> tasksOf;
};

struct BatchSummary {
    int graded = 0, reused = 0, failed = 0;
    double seconds = 0;
};

BatchSummary gradeAll(const BatchOptions& options);
// What a result depends on besides the submission: plans, goldens, mistakes.
std::string graderKey();

}  // namespace texmap
