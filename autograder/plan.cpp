#include "plan.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "error.h"
#include "files.h"
#include "format.h"
#include "glsl_calls.h"
#include "program.h"
#include "tasks.h"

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

// An array of strings at `key` (empty when absent).
template <class Fail>
static std::vector<std::string> strings(const toml::table* t, const char* key, const Fail& failAt) {
    std::vector<std::string> out;
    const toml::node_view<const toml::node> node = (*t)[key];
    if (!node) return out;
    const toml::array* list = node.as_array();
    if (!list) failAt(node.node()->source(), std::string(key) + " must be an array of strings");
    for (const toml::node& n : *list) {
        if (!n.is_string()) failAt(n.source(), std::string(key) + " must be an array of strings");
        out.push_back(*n.value<std::string>());
    }
    return out;
}

TestPlan loadPlan(const std::string& path) {
    TestPlan plan;
    plan.path = path;
    toml::table root;
    auto failAt = [&](const toml::source_region& at, const std::string& message) -> void {
        throw Error(where(path, int(at.begin.line), int(at.begin.column)) + message);
    };
    try {
        root = toml::parse(readTextFile(path), path);
    } catch (const toml::parse_error& e) {
        failAt(e.source(), std::string(e.description()));
    }
    plan.lab = root["lab"].value_or(std::string());
    if (plan.lab.empty()) failAt(root.source(), "the plan needs lab = \"NN-name\"");
    double defaultTime = root["time_limit"].value_or(10.0);
    for (const char* kind : {"image", "function"}) {
        const toml::array* list = root[kind].as_array();
        if (root[kind] && !list) failAt(root[kind].node()->source(), std::string("write tests as [[") + kind + "]]");
        if (!list) continue;
        for (const toml::node& n : *list) {
            const toml::table* t = n.as_table();
            if (!t) failAt(n.source(), "each test must be a table");
            TestSpec s;
            s.kind = kind;
            s.line = int(t->source().begin.line);
            s.name = (*t)[std::string(kind) == "image" ? "scene" : "name"].value_or(std::string());
            if (s.name.empty()) failAt(t->source(), std::string(kind) == "image" ? "missing scene" : "missing name");
            s.step = (*t)["step"].value_or(0);
            s.points = (*t)["points"].value_or(1.0);
            s.visibility = (*t)["visibility"].value_or(std::string("visible"));
            s.timeLimit = (*t)["time_limit"].value_or(defaultTime);
            s.fail = (*t)["fail"].value_or(s.fail);
            s.failPercent = (*t)["failpercent"].value_or(s.failPercent);
            s.hardFail = (*t)["hardfail"].value_or(s.hardFail);
            s.tolerance = (*t)["tolerance"].value_or(0.0);
            s.hint = (*t)["hint"].value_or(std::string());
            s.task = (*t)["task"].value_or(std::string());
            if (!s.task.empty() && !isTaskId(s.task))
                failAt(t->source(), "task must be a task id such as \"L1.3\", not \"" + s.task + "\"");
            s.uses = strings(t, "uses", failAt);
            if (s.uses.empty() && !s.task.empty()) s.uses = {s.task};
            for (const std::string& u : s.uses)
                if (!isTaskId(u)) failAt(t->source(), "uses must list task ids such as \"L1.3\"");
            s.contract = strings(t, "contract", failAt);
            s.advice = strings(t, "advice", failAt);
            s.partialFrom = (*t)["partial_from"].value_or(s.partialFrom);
            s.failCost = (*t)["fail_cost"].value_or(s.failCost);
            if (const toml::array* groups = (*t)["group"].as_array()) {
                double sum = 0;
                for (const toml::node& g : *groups) {
                    const toml::table* gt = g.as_table();
                    if (!gt) failAt(g.source(), "write groups as [[function.group]]");
                    CaseGroup c;
                    c.line = int(gt->source().begin.line);
                    c.name = (*gt)["name"].value_or(std::string());
                    c.share = (*gt)["share"].value_or(0.0);
                    c.stiff = (*gt)["stiff"].value_or(false);
                    c.hint = (*gt)["hint"].value_or(std::string());
                    c.contract = strings(gt, "contract", failAt);
                    if (c.name.empty() || !(c.share > 0)) failAt(gt->source(), "a group needs a name and a share > 0");
                    for (auto&& [key, value] : *gt) {
                        static const std::vector<std::string> known = {"name", "share", "stiff", "hint", "contract"};
                        if (std::find(known.begin(), known.end(), std::string(key.str())) == known.end())
                            failAt(key.source(), "unknown key '" + std::string(key.str()) + "' in a group");
                    }
                    sum += c.share;
                    s.groups.push_back(c);
                }
                if (std::fabs(sum - 1) > 1e-9) failAt(t->source(), format("the group shares add up to %g, not 1", sum));
            }
            const std::vector<std::string> visibilities = {"visible", "hidden", "after_due_date", "after_published"};
            if (std::find(visibilities.begin(), visibilities.end(), s.visibility) == visibilities.end())
                failAt(t->source(), "visibility must be visible, hidden, after_due_date or after_published");
            if (!(s.points >= 0) || !(s.timeLimit > 0) || s.timeLimit > 120)
                failAt(t->source(), "points must be >= 0 and time_limit between 0 and 120 seconds");
            for (auto&& [key, value] : *t) {
                static const std::vector<std::string> known = {
                    "scene", "name",        "step",         "points",    "visibility", "time_limit",
                    "fail",  "failpercent", "hardfail",     "tolerance", "hint",       "task",
                    "uses",  "group",       "partial_from", "fail_cost", "contract",   "advice"};
                if (std::find(known.begin(), known.end(), std::string(key.str())) == known.end())
                    failAt(key.source(), "unknown key '" + std::string(key.str()) + "'");
            }
            plan.tests.push_back(s);
        }
    }
    if (const toml::array* rules = root["rule"].as_array())
        for (const toml::node& n : *rules) {
            const toml::table* t = n.as_table();
            if (!t) failAt(n.source(), "write rules as [[rule]]");
            LabRule r;
            r.line = int(t->source().begin.line);
            r.name = (*t)["name"].value_or(std::string());
            r.why = (*t)["why"].value_or(std::string());
            r.functions = strings(t, "functions", failAt);
            r.forbid = strings(t, "forbid", failAt);
            if (r.name.empty() || r.functions.empty() || r.forbid.empty())
                failAt(t->source(), "a rule needs a name, functions and forbid");
            for (const std::string& f : r.forbid)
                if (!isTrackedBuiltin(f))
                    failAt(t->source(),
                           "forbid names '" + f + "', which is no built-in the rule check knows (glsl_calls.cpp)");
            plan.rules.push_back(r);
        }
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
