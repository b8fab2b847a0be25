// probe.h: the shader that runs one function suite's cases.
//
// The probe is generated from the suite's signature: a main that reads case
// i's inputs from a float texture (case i fills the 2x2 quad (i % 32, i / 32)
// of the target, its floats in texels i % 32 * slots + k of row i / 32),
// calls the student's function and writes its outputs, four floats a draw. It is compiled
// after the lab's library files and the student's files, so it sees exactly
// what the lab's own main shader sees.
#pragma once
#include <string>
#include <vector>

#include "autograder/functions.h"
#include "framework/lab.h"

namespace texmap {

std::string probeSource(const FunctionSuite& suite);
// The probe with the student files from `shaderDir`; `extra` files come
// after them (a test's own function under the same signature).
Program compileProbe(const Lab& lab, const FunctionSuite& suite, const std::string& shaderDir,
                     const std::vector<ShaderFile>& extra = {});
// The probe with these function files (the lab's, with the student's, in
// order) instead of those read from a folder: an isolated function (isolate.h).
Program compileProbe(const FunctionSuite& suite, std::vector<ShaderFile> functions,
                     const std::vector<ShaderFile>& extra = {});
// Draws one pixel per case and returns each case's outputs.
std::vector<Outputs> runProbe(const FunctionSuite& suite, Program& probe, const std::vector<FunctionCase>& cases);

// A suite's cases run through a compiled probe and checked: what the grader
// scores, `texmap goldens` records of a mistake, and the bench times.
struct SuiteRun {
    std::vector<FunctionCase> cases;
    std::vector<Outputs> outputs;
    FunctionCheck check;
};
SuiteRun runSuite(const FunctionSuite& suite, Program& probe, double tolerance);

}  // namespace texmap
