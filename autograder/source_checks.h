// source_checks.h: what the grader reads from a submission's source before
// it runs anything: functions left as shipped (0 points, "not written yet",
// never partial credit for a stub that happens to be right somewhere) and
// the lab's rules broken (plan.h's LabRule, followed through helpers and
// #defines). The probe's second look at the rules, by behaviour, is in the
// worker: a sampler that answers differently when only the texture's own
// sampler state changes is calling the hardware.
#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "lab.h"
#include "plan.h"

namespace texmap {

// For `texmap goldens`: each tagged task's function in the shipped stubs
// (labs/) and the hash of its body, comments and spacing aside:
// {"L1.1": {"function": "wrapIndex", "stub": "3f2a..."}, ...}.
nlohmann::json recordStubs(const Lab& lab);

struct SourceFindings {
    std::map<std::string, std::string> unwritten;  // task -> its function, still the stub
    std::map<std::string, std::string> broken;     // task -> which rule, and how
    // What keeps a test that uses these tasks from being graded, or "".
    std::string blocking(const std::vector<std::string>& tasks) const;
};

// `stubs` is what recordStubs wrote into the lab's golden manifest.
SourceFindings checkSource(const Lab& lab, const TestPlan& plan, const std::string& shaderDir,
                           const nlohmann::json& stubs);

}  // namespace texmap
