#include "autograder/plan.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "autograder/glsl_calls.h"
#include "autograder/tasks.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/format.h"
#include "framework/toml_reader.h"

namespace texmap {

std::string TestSpec::id() const {
    return kind + ":" + name + (step ? "@" + std::to_string(step) : "");
}

double TestPlan::maxScore() const {
    double sum = 0;
    for (const auto& t : tests) sum += t.points;
    return sum;
}

std::string planPath(const std::string& root, const std::string& lab) {
    return root + "/autograder/plans/" + lab + ".toml";
}

// The keys each kind of test may have beside the common ones: an image
// test's tolerances are not a function test's, and the other way round.
static void readImageKeys(TomlReader& r, TestSpec& s) {
    s.fail = r.number("fail", s.fail, 0, 1);
    s.failPercent = r.number("failpercent", s.failPercent, 0, 100);
    s.hardFail = r.number("hardfail", s.hardFail, 0, 2);
}

static void readFunctionKeys(TomlReader& r, TestSpec& s) {
    s.tolerance = r.number("tolerance", 0.0, 0, 1e30);
    s.partialFrom = r.number("partial_from", s.partialFrom, 0, 1);
    s.failCost = r.number("fail_cost", s.failCost, 0, 1);
    const std::vector<const toml::table*> groups = r.tables("group");
    double sum = 0;
    for (const toml::table* t : groups) {
        TomlReader g(*t, r.path(), "group.");
        CaseGroup c;
        c.line = int(t->source().begin.line);
        c.name = g.string("name", "", true);
        c.share = g.number("share", 0, 0, 1);
        if (!(c.share > 0)) g.failHere("a group needs a share > 0");
        c.stiff = g.boolean("stiff", false);
        c.hint = g.string("hint", "");
        c.contract = g.strings("contract");
        g.finish();
        sum += c.share;
        s.groups.push_back(c);
    }
    if (!groups.empty() && std::fabs(sum - 1) > 1e-9) r.failHere(format("the group shares add up to %g, not 1", sum));
}

TestPlan loadPlan(const std::string& path) {
    TestPlan plan;
    plan.path = path;
    const toml::table root = parseToml(readTextFile(path), path);
    TomlReader top(root, path, "");
    plan.lab = top.string("lab", "", true);
    const double defaultTime = top.number("time_limit", 10.0, 0.001, 120);
    for (const char* kind : {"image", "function"}) {
        const bool image = std::string(kind) == "image";
        for (const toml::table* t : top.tables(kind)) {
            TomlReader r(*t, path, std::string(kind) + ".");
            TestSpec s;
            s.kind = kind;
            s.line = int(t->source().begin.line);
            s.name = r.string(image ? "scene" : "name", "", true);
            s.step = r.integer("step", 0, 0, 64);
            s.points = r.number("points", 1.0, 0, 1e6);
            s.visibility = r.string("visibility", "visible");
            s.timeLimit = r.number("time_limit", defaultTime, 0.001, 120);
            s.hint = r.string("hint", "");
            s.task = r.string("task", "");
            if (!s.task.empty() && !isTaskId(s.task))
                r.fail(*r.node("task"), "task must be a task id such as \"L1.3\", not \"" + s.task + "\"");
            s.uses = r.strings("uses");
            if (s.uses.empty() && !s.task.empty()) s.uses = {s.task};
            for (const std::string& u : s.uses)
                if (!isTaskId(u)) r.fail(*r.node("uses"), "uses must list task ids such as \"L1.3\"");
            s.contract = r.strings("contract");
            s.advice = r.strings("advice");
            image ? readImageKeys(r, s) : readFunctionKeys(r, s);
            const std::vector<std::string> visibilities = {"visible", "hidden", "after_due_date", "after_published"};
            if (std::find(visibilities.begin(), visibilities.end(), s.visibility) == visibilities.end())
                r.fail(*r.node("visibility"), "visibility must be visible, hidden, after_due_date or after_published");
            r.finish();
            plan.tests.push_back(s);
        }
    }
    for (const toml::table* t : top.tables("rule")) {
        TomlReader r(*t, path, "rule.");
        LabRule rule;
        rule.line = int(t->source().begin.line);
        rule.name = r.string("name", "", true);
        rule.why = r.string("why", "");
        rule.functions = r.strings("functions");
        rule.forbid = r.strings("forbid");
        rule.scope = r.string("scope", "task");
        if (rule.scope != "task" && rule.scope != "lab")
            r.fail(*r.node("scope"), "scope must be \"task\" (the rule costs its task's own tests) or \"lab\"");
        if (rule.functions.empty() || rule.forbid.empty()) r.failHere("a rule needs functions and forbid");
        for (const std::string& f : rule.forbid)
            if (!isTrackedBuiltin(f))
                r.fail(*r.node("forbid"),
                       "forbid names '" + f + "', which is no built-in the rule check knows (glsl_calls.cpp)");
        r.finish();
        plan.rules.push_back(rule);
    }
    top.finish();
    return plan;
}

std::vector<TestPlan> loadPlans(const std::string& root) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(root + "/autograder/plans", ec))
        if (e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    std::vector<TestPlan> plans;
    for (const auto& f : files) plans.push_back(loadPlan(f));
    return plans;
}

}  // namespace texmap
