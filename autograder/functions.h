// functions.h: testing one student GLSL function on its own.
//
// A probe (autograder/probes/<lab>/<name>.frag) is a tiny main that reads
// one case per pixel from two float textures (cases0, cases1), calls the
// student's function and writes what it returned. It is compiled after the
// lab's library files and the student's files, so it sees exactly what the
// lab's own main shader sees. The expected values come from C++ double
// precision references of the GL rules (autograder/reference/<lab>.cpp).
#pragma once
#include <glm/glm.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lab.h"
#include "program.h"

namespace texmap {

struct FunctionCase {
    glm::vec4 in0{0}, in1{0};  // what the probe reads for this case
    glm::dvec4 expected{0};
    double tolerance = 0;  // added to the plan's tolerance: float rounding this case allows
    std::string call;      // the call as a student would write it, for messages
};

struct FunctionSuite {
    std::string lab, name;  // name: the student function, and the probe's file name
    int components = 4;     // how many output components are compared
    std::function<std::vector<FunctionCase>()> cases;
    // With the probe in use: creates the textures it samples and sets its
    // uniforms. What it returns is kept alive until the probe has drawn.
    std::function<std::shared_ptr<void>(Program&)> bind;
    // How an output is shown to a student ("7", "(0.25, 0.5)", ...).
    std::function<std::string(const glm::dvec4&)> show;
};

bool registerFunctionSuite(FunctionSuite suite);
const FunctionSuite* findFunctionSuite(const std::string& lab, const std::string& name);
std::vector<const FunctionSuite*> functionSuites(const std::string& lab);

// The probe program for `suite`, with the student files from `shaderDir`.
Program compileProbe(const Lab& lab, const FunctionSuite& suite, const std::string& shaderDir);
// Draws one pixel per case and returns what the function returned.
std::vector<glm::vec4> runProbe(const FunctionSuite& suite, Program& probe, const std::vector<FunctionCase>& cases);

struct FunctionCheck {
    long wrong = 0, total = 0, nonFinite = 0;
    double maxError = 0;      // over all cases, NaN counted as infinite
    long firstWrong = -1;     // index of the first wrong case
};
FunctionCheck checkOutputs(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                           const std::vector<glm::vec4>& outputs, double tolerance);

std::string showNumbers(const glm::dvec4& v, int components);
// printf into a string, for the suites' call descriptions.
std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

}  // namespace texmap
