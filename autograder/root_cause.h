// root_cause.h: one bug is named once, at its root. After a lab's tests
// have run, each failing test that uses a student function failing its own
// test points at the deepest such function (one that calls no other failing
// student function, in the student's own call graph), drops the general
// hints that are about other mistakes, and keeps a known mistake only where
// that mistake's own function test agrees.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "autograder/grader.h"
#include "autograder/plan.h"
#include "framework/lab.h"
#include "framework/program.h"

namespace texmap {

// Which functions each function calls, by name, as the student wrote them.
using CallsByName = std::map<std::string, std::set<std::string>>;

// The student's calls from their files, macros expanded (glsl_source.h);
// empty where no function can be read (then the plan's `uses` stand in).
CallsByName studentCalls(const std::vector<ShaderFile>& files);

// Every function `from` reaches, itself only if it recurses.
std::set<std::string> reachable(const CallsByName& calls, const std::string& from);

// `tests` are the lab's results, one per entry of `plan.tests` in order.
void explainFailures(const TestPlan& plan, std::vector<TestResult>& tests, const CallsByName& calls);

// A lab that runs another lab's student file (lab 4's images call the lab 3
// functions): an image that fails with no root in its own lab points at the
// earliest failing function test of the borrowed lab, where that lab was
// graded too; where it was not, a note says to grade it.
void pointAtBorrowedLabs(const std::vector<const Lab*>& labs, GradeResult& result);

// "L1.3" before "L1.10"; any other id after every task.
bool taskBefore(const std::string& a, const std::string& b);

}  // namespace texmap
