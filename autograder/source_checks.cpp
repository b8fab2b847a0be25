#include "autograder/source_checks.h"

#include <algorithm>
#include <set>

#include "autograder/glsl_calls.h"
#include "autograder/glsl_source.h"
#include "autograder/graded.h"
#include "autograder/tasks.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/renderer.h"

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

// The fragment stages the grader compiles from these files, as preambles:
// the function tests' probes (no defines) and each image test's program
// (its scene's defines). A student's #if on STEP is read as each reads it.
static std::set<std::string> gradedPreambles(const Lab& lab, const TestPlan& plan) {
    std::set<std::string> defines = {""};
    for (const TestSpec& t : plan.tests) {
        if (t.kind != "image") continue;
        try {
            GradedRender g = gradedRender(lab, t);
            defines.insert(sceneDefines(g.scene, lab, g.step));
        } catch (const Error&) {
            // That test reports its scene's error itself.
        }
    }
    return defines;
}

SourceFindings checkSource(const Lab& lab, const TestPlan& plan, const std::string& shaderDir,
                           const nlohmann::json& stubs) {
    SourceFindings found;
    std::map<std::string, std::string> taskOf;  // function -> task, from the plan's function tests
    for (const TestSpec& t : plan.tests)
        if (t.kind == "function" && !t.task.empty()) taskOf[t.name] = t.task;
    for (auto& [task, entry] : stubs.items()) taskOf.emplace(entry.value("function", ""), task);
    try {
        // The lab's own helpers count too; the student's files come last, so
        // their definitions are the ones kept. So are a borrowed lab's files.
        std::string borrowed;
        for (const std::string& f : lab.borrowedFiles) borrowed += readTextFile(lab.borrowedPath(shaderDir, f)) + "\n";
        GlslSource all =
            readGlsl(readAll(lab.folder(), lab.libraryFiles) + borrowed + readAll(shaderDir, lab.studentFiles));
        for (auto& [task, entry] : stubs.items()) {
            auto f = all.functions.find(entry.value("function", ""));
            if (f != all.functions.end() && hashBytes(f->second.body) == entry.value("stub", ""))
                found.unwritten[task] = f->first;
        }
    } catch (const std::exception&) {
        // Stubs unrecognised: each test then grades what the files do.
    }
    if (plan.rules.empty()) return found;
    // Every program the tests compile, read as the compiler reads it: a
    // forbidden call in any of them breaks the rule.
    std::map<std::string, std::vector<std::string>> calls;  // function -> its ways to a forbidden call
    std::string unreadable;
    try {
        std::vector<ShaderFile> functions = lab.functionFiles(shaderDir);
        std::vector<ShaderFile> whole = functions;
        whole.push_back({lab.folder() + "/lab.frag", readTextFile(lab.folder() + "/lab.frag")});
        for (const std::string& defines : gradedPreambles(lab, plan)) {
            GlslCallGraph graph = readCallGraph("#version 330 core\n" + defines, defines.empty() ? functions : whole);
            for (const LabRule& rule : plan.rules)
                for (const std::string& function : rule.functions) {
                    // Another task's function answers for its own calls.
                    std::set<std::string> others;
                    for (const auto& [name, task] : taskOf)
                        if (name != function) others.insert(name);
                    auto ways = forbiddenCalls(graph, function, {rule.forbid.begin(), rule.forbid.end()}, others);
                    for (const std::string& w : ways)
                        if (std::find(calls[function].begin(), calls[function].end(), w) == calls[function].end())
                            calls[function].push_back(w);
                }
        }
    } catch (const std::exception& e) {
        unreadable = e.what();
    }
    for (const LabRule& rule : plan.rules)
        for (const std::string& function : rule.functions) {
            if (!taskOf.count(function)) continue;
            const std::string& task = taskOf[function];
            if (rule.scope == "lab") found.labWide.insert(task);
            if (!unreadable.empty()) {
                found.unchecked[task] = "the lab's rule \"" + rule.name + "\" could not be checked, so " + function +
                                        " is not graded: the grader's GLSL reader stopped at " + unreadable +
                                        ". Make the file compile as GLSL 3.30 core, or ask your instructor.";
                continue;
            }
            if (calls[function].empty()) continue;
            std::string how;
            for (const std::string& c : calls[function]) how += (how.empty() ? "" : "; ") + c;
            found.broken[task] = "breaks the lab's rule \"" + rule.name + "\": " + how + ". " + rule.why +
                                 (rule.scope == "lab" ? " (This rule costs every test that uses " + function + ".)"
                                                      : " (This costs " + task + "'s own tests only.)");
        }
    return found;
}

std::vector<std::string> SourceFindings::ruled(const std::vector<std::string>& uses, const std::string& own) const {
    std::vector<std::string> tasks = {own};
    for (const std::string& t : uses)
        if (t != own && labWide.count(t)) tasks.push_back(t);
    return tasks;
}

bool SourceFindings::refuses(const std::vector<std::string>& uses, const std::string& own) const {
    std::vector<std::string> tasks = ruled(uses, own);
    for (const std::string& t : tasks)
        if (broken.count(t)) return false;
    for (const std::string& t : tasks)
        if (unchecked.count(t)) return true;
    return false;
}

std::string SourceFindings::blocking(const std::vector<std::string>& uses, const std::string& own) const {
    std::vector<std::string> tasks = ruled(uses, own);
    for (const std::string& t : tasks)
        if (broken.count(t)) return broken.at(t);
    for (const std::string& t : tasks)
        if (unchecked.count(t)) return unchecked.at(t);
    std::string names;
    for (const std::string& t : uses)
        if (unwritten.count(t)) names += (names.empty() ? "" : ", ") + unwritten.at(t) + " (" + t + ")";
    return names.empty() ? "" : "not written yet (its body is still the stub's): " + names;
}

}  // namespace texmap
