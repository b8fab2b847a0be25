// isolate.h: a function test that counts only its own function's work.
// Where the grader has the solutions (an instructor's grade, grade-all,
// Gradescope), the function under test is compiled with the course's own
// versions of the other student functions it reaches, so one wrapIndex bug
// costs wrapIndex's points and not also those of every sampler that calls
// it. A student copy has no solutions: there the callers' tests say which
// failing function they depend on (root_cause.h).
#pragma once
#include <set>
#include <string>
#include <vector>

#include "autograder/functions.h"
#include "autograder/plan.h"
#include "framework/lab.h"

namespace texmap {

struct IsolatedFunction {
    std::vector<ShaderFile> files;      // the fragment's function files, for compileProbe's `functions`
    std::vector<std::string> replaced;  // the student functions the course's versions stand in for
};

// The lab's function files from `shaderDir` with every function of
// `taskFunctions` that `function` reaches (in the student's calls, then in
// the solution's) taken from `solutionDir` instead. `replaced` is empty when
// it reaches none, or when the files cannot be read that way (then grade
// as usual).
IsolatedFunction isolateFunction(const Lab& lab, const std::string& shaderDir, const std::string& solutionDir,
                                 const std::string& function, const std::set<std::string>& taskFunctions);

// The suite's probe: where solutions/ holds the lab (and `shaderDir` is
// not it), with the course's own versions of the other student functions
// (the plan's function tests' functions) it reaches, named in
// `isolatedFrom`; else, or where that does not compile, the student's own.
Program isolatedProbe(const Lab& lab, const TestPlan& plan, const FunctionSuite& suite, const std::string& shaderDir,
                      std::vector<std::string>& isolatedFrom);

// For the tests: where `name` is defined at the top level of GLSL `text`
// (comments already blanked), by the offset of its name.
std::vector<size_t> definitionsOf(const std::string& text, const std::string& name);

}  // namespace texmap
