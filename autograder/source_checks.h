// source_checks.h: what the grader reads from a submission's source before
// it runs anything: functions left as shipped (0 points, "not written yet",
// never partial credit for a stub that happens to be right somewhere) and
// the lab's rules broken (plan.h's LabRule), read from the call graph of
// every program the grader compiles from the files, as glslang parses it
// (glsl_calls.h). Where that graph cannot be read, the rule's tasks are
// refused with the reason: a rule is never passed unchecked. The probe's second look at the rules, by behaviour, is in
// the worker: a sampler that answers differently when only the texture's own sampler state changes is calling the
// hardware.
#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "autograder/plan.h"
#include "framework/lab.h"

namespace texmap {

// For `texmap goldens`: each tagged task's function in the shipped stubs
// (labs/) and the hash of its body, comments and spacing aside:
// {"L1.1": {"function": "wrapIndex", "stub": "3f2a..."}, ...}.
nlohmann::json recordStubs(const Lab& lab);

struct SourceFindings {
    std::map<std::string, std::string> unwritten;  // task -> its function, still the stub
    std::map<std::string, std::string> broken;     // task -> which rule, and how
    std::map<std::string, std::string> unchecked;  // task -> why its rule could not be checked
    std::set<std::string> labWide;                 // tasks whose rule has scope "lab"
    // What keeps a test of task `own` that uses `uses` from being graded, or
    // "": a function it uses still the stub, or a rule broken (or left
    // unchecked) by `own`'s function, or by one it uses whose rule's scope
    // is the lab (plan.h's LabRule::scope).
    std::string blocking(const std::vector<std::string>& uses, const std::string& own) const;
    // Whether that is a rule left unchecked (the verdict is then "refused").
    bool refuses(const std::vector<std::string>& uses, const std::string& own) const;
    std::vector<std::string> ruled(const std::vector<std::string>& uses, const std::string& own) const;
};

// `stubs` is what recordStubs wrote into the lab's golden manifest (an empty
// object: no stub is recognised, the rules are still checked).
SourceFindings checkSource(const Lab& lab, const TestPlan& plan, const std::string& shaderDir,
                           const nlohmann::json& stubs);

}  // namespace texmap
