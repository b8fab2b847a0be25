#include "source_checks.h"

#include <set>

#include "files.h"
#include "glsl_source.h"
#include "tasks.h"

namespace texmap {

static std::string readAll(const std::string& dir, const std::vector<std::string>& files) {
    std::string text;
    for (const std::string& f : files) text += readTextFile(dir + "/" + f) + "\n";
    return text;
}

nlohmann::json recordStubs(const Lab& lab) {
    nlohmann::json out = nlohmann::json::object();
    GlslSource stub = readGlsl(readAll(lab.folder(), lab.studentFiles));
    for (const Task& t : taskIndex(lab)) {
        auto f = stub.functions.find(t.function);
        if (f != stub.functions.end()) out[t.id] = {{"function", t.function}, {"stub", hashBytes(f->second.body)}};
    }
    return out;
}

SourceFindings checkSource(const Lab& lab, const TestPlan& plan, const std::string& shaderDir,
                           const nlohmann::json& stubs) {
    SourceFindings found;
    // The lab's own helpers count too (a student may call one that samples);
    // the student's files come last, so their definitions are the ones kept.
    // So are a borrowed earlier lab's files (lab 3's mirror.glsl for lab 4):
    // a helper there that calls a forbidden function is still that call.
    std::string borrowed;
    for (const std::string& f : lab.borrowedFiles) borrowed += readTextFile(lab.borrowedPath(shaderDir, f)) + "\n";
    GlslSource all =
        readGlsl(readAll(lab.folder(), lab.libraryFiles) + borrowed + readAll(shaderDir, lab.studentFiles));
    std::map<std::string, std::string> taskOf;  // function -> task
    for (auto& [task, entry] : stubs.items()) {
        std::string function = entry.value("function", "");
        taskOf[function] = task;
        auto f = all.functions.find(function);
        if (f != all.functions.end() && hashBytes(f->second.body) == entry.value("stub", ""))
            found.unwritten[task] = function;
    }
    for (const LabRule& rule : plan.rules) {
        std::set<std::string> forbid(rule.forbid.begin(), rule.forbid.end());
        for (const std::string& function : rule.functions) {
            std::vector<std::string> calls = forbiddenCalls(all, function, forbid);
            if (calls.empty() || !taskOf.count(function)) continue;
            std::string how;
            for (const std::string& c : calls) how += (how.empty() ? "" : "; ") + c;
            found.broken[taskOf[function]] = "breaks the lab's rule \"" + rule.name + "\": " + how + ". " + rule.why;
        }
    }
    return found;
}

std::string SourceFindings::blocking(const std::vector<std::string>& tasks) const {
    for (const std::string& t : tasks)
        if (broken.count(t)) return broken.at(t);
    std::string names;
    for (const std::string& t : tasks)
        if (unwritten.count(t)) names += (names.empty() ? "" : ", ") + unwritten.at(t) + " (" + t + ")";
    return names.empty() ? "" : "not written yet (its body is still the stub's): " + names;
}

}  // namespace texmap
