// functions.h: testing one student GLSL function on its own.
//
// A suite names the function by its GLSL signature (signature.h), lists its
// cases (inputs, the outputs a double-precision C++ reference expects, and
// the call as a student would write it) and binds the textures its sampler
// inputs choose among. The probe that runs the cases is generated from the
// signature (probe.h). This file also holds the verdict on a run: which
// cases are wrong, what to show for them, and whether the outputs are those
// a known mistake gives (mistakes.h records them).
#pragma once
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "autograder/plan.h"
#include "autograder/signature.h"
#include "framework/format.h"
#include "framework/program.h"

namespace texmap {

struct FunctionCase {
    std::vector<Value> in;        // one per input parameter, in order
    std::vector<Value> expected;  // the return value (unless void), then each out parameter
    // Other answers exactly as right: a case on a boundary (the critical
    // angle itself) where a right form may round to either side of it.
    std::vector<std::vector<Value>> alsoRight;
    double tolerance = 0;  // added to the plan's tolerance: float rounding this case allows
    // Where set, one tolerance per flattened output in place of `tolerance`
    // (which is then their largest): outputs of very different sizes, each
    // judged by its own rounding (autograder/reference/rounding.h).
    std::vector<double> componentTolerance;
    std::string call;   // the call as a student would write it, for messages
    std::string group;  // what the case exercises, e.g. "negative i"
};

// Outputs of one case, flattened in the order of Signature::outputs().
using Outputs = std::vector<double>;

// A property every right answer has, checked without knowing the answer
// (|r| = 1, the angle out equals the angle in). Where a group's wrong
// answers break one, the report says so (output_patterns.h); a case whose
// expected answer lacks it (a miss, no refracted ray) is not asked.
struct OutputCheck {
    std::string broken;  // "your r is not unit length", as the report says it
    std::string kept;    // said when every clearly wrong answer keeps it ("": nothing)
    std::function<bool(const std::vector<Value>& in, const std::vector<double>& out)> holds;
};

// A property of a case's inputs (the ray meets the picture from its front,
// the mode is MIRRORED_REPEAT). Where a group's wrong cases all have it and
// its cases without it are all right, the report says so: which cases fail
// says which idea to look at.
struct CaseCondition {
    std::string says;  // "the ray meets the picture from the side its normal points to (r'_z < 0)"
    std::function<bool(const std::vector<Value>& in)> holds;
};

struct FunctionSuite {
    std::string lab, task;  // "01-filters", "L1.1"
    // The student function the plan names; empty: the signature's own.
    std::string function;
    std::string signature;  // "int wrapIndex(int i, int size, int mode)"
    // The uniforms a sampler2D input chooses among: value k is samplers[k].
    std::vector<std::string> samplers;
    std::function<std::vector<FunctionCase>()> cases;
    // With the probe in use: creates the textures it samples and sets its
    // uniforms (units 0..6). What it returns is kept until the probe has drawn.
    std::function<std::shared_ptr<void>(Program&)> bind;
    // How one case's outputs read in a message; empty: by type (showOutputs).
    std::function<std::string(const Outputs&)> show;
    // Per output float, the period of an angle-like output (0: none): such an
    // output must lie in [0, period) and is compared the short way round, so
    // u = 0 and u = 0.99999 are a hair apart, as they are on the sphere.
    std::vector<double> periods;
    // GLSL defining the signature's function in terms of the student's, for
    // a function tested as the lab uses it (a matrix applied to a point).
    std::string adapter;
    // The adapter packs several outputs into one vector (s and xy as a vec3):
    // its components are not one vector's x, y and z.
    bool packed = false;
    std::vector<OutputCheck> checks;
    std::vector<CaseCondition> conditions;

    Signature parsed;  // filled in by registerFunctionSuite
    const std::string& name() const { return function.empty() ? parsed.name : function; }
    std::string showOutputs(const Outputs& out) const;
    Outputs flatten(const std::vector<Value>& values) const;  // expected values, as outputs
};

// Parses the signature; throws Error if it or a field is wrong. A suite
// without `cases` gets them by its lab and task: from the generator the
// references register, else from the recorded visible cases.
bool registerFunctionSuite(FunctionSuite suite);

// Where cases come from. In the instructor's repository the references in
// autograder/reference/ register a generator per task, computing every case
// and its expected outputs in double precision. A student copy has no
// references: its cases are the visible share export-student recorded in
// autograder/cases/<lab>.json, and the rest run only where the course grades.
using CaseGenerator = std::function<std::vector<FunctionCase>()>;
bool registerCaseGenerator(const std::string& lab, const std::string& task, CaseGenerator generate);
bool hasCaseGenerator(const std::string& lab, const std::string& task);
std::string recordedCasesPath(const std::string& lab);
// Per group at most `perGroup` cases, evenly spread over the group (so its
// extremes are in), as the recorded file holds them.
nlohmann::json recordVisibleCases(const FunctionSuite& suite, size_t perGroup);
// How many of the suite's cases this copy does not have (0 with the references).
long casesNotHere(const FunctionSuite& suite);
// Every suite's cases made now, in this process: before a batch forks its
// graders, so that they share one copy instead of each making its own.
void prepareFunctionCases();
const FunctionSuite* findFunctionSuite(const std::string& lab, const std::string& name);
std::vector<const FunctionSuite*> functionSuites(const std::string& lab);

// Every case's inputs and expected outputs against the signature: the first
// problem, or "" (a mismatch is a bug in the suite, never the student's).
std::string checkCaseShapes(const FunctionSuite& suite, const std::vector<FunctionCase>& cases);

struct FunctionCheck {
    long wrong = 0, total = 0, nonFinite = 0;
    double maxError = 0;            // over all cases, NaN counted as infinite
    std::vector<bool> caseWrong;    // per case
    std::vector<double> caseError;  // per case: the largest difference, infinite for NaN
    std::vector<double> caseUsed;   // per case: the share of its tolerance used (over 1: wrong)
    long firstWrong() const;        // -1 when none
};
FunctionCheck checkOutputs(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                           const std::vector<Outputs>& outputs, double tolerance);
// One group of a function test's cases, as graded (plan.h's CaseGroup).
struct GroupResult {
    std::string name, hint;
    bool stiff = false;
    long total = 0, wrong = 0;
    double share = 0, earned = 0;    // of the test's points
    long simplest = -1, worst = -1;  // wrong cases: smallest inputs, largest error
};
struct FunctionScore {
    double points = 0;                // to the hundredth, rounded down
    std::vector<GroupResult> groups;  // in the plan's order
    std::string problem;              // a case in a group the plan does not list: the grader's bug
};
// The test's points from its groups: a group with every case right earns its
// share; a stiff group with a wrong case earns nothing; another failing group
// earns its share less spec.failCost, scaled by how far its share of right
// cases is above spec.partialFrom.
FunctionScore scoreFunction(const TestSpec& spec, const std::vector<FunctionCase>& cases, const FunctionCheck& check);

// "CALL returned X, expected Y".
std::string caseLine(const FunctionSuite& suite, const FunctionCase& c, const Outputs& got);

// A known mistake's outputs on its first wrong cases (at most
// kRecordedWrongCases): [[case index, [output floats]], ...], NaN and
// infinity as null.
constexpr size_t kRecordedWrongCases = 32;
nlohmann::json recordWrongOutputs(const std::vector<Outputs>& outputs, const FunctionCheck& check);
// Whether `outputs` are those recorded, within the tolerances, and, given
// `wrong` (the student's wrong cases), wrong on the same cases as far as
// the record goes.
bool matchesRecordedOutputs(const nlohmann::json& recorded, const std::vector<FunctionCase>& cases,
                            const std::vector<Outputs>& outputs, double tolerance, const std::vector<bool>& wrong = {});

}  // namespace texmap
