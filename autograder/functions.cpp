#include "autograder/functions.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <unordered_set>

#include "framework/error.h"
#include "framework/files.h"
#include "framework/lab.h"

namespace texmap {

static std::vector<FunctionSuite>& suites() {
    static std::vector<FunctionSuite> all;
    return all;
}

static std::map<std::string, CaseGenerator>& generators() {
    static std::map<std::string, CaseGenerator> all;
    return all;
}

bool registerCaseGenerator(const std::string& lab, const std::string& task, CaseGenerator generate) {
    generators()[lab + " " + task] = std::move(generate);
    return true;
}

bool hasCaseGenerator(const std::string& lab, const std::string& task) {
    return generators().count(lab + " " + task) > 0;
}

std::string recordedCasesPath(const std::string& lab) {
    return projectRoot() + "/autograder/cases/" + lab + ".json";
}

// JSON has no NaN or infinity: those travel as strings.
static nlohmann::json number(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    return x;
}

static double number(const nlohmann::json& j) {
    if (j.is_number()) return j.get<double>();
    std::string s = j.get<std::string>();
    if (s == "nan") return NAN;
    if (s == "inf" || s == "-inf") return s == "inf" ? INFINITY : -INFINITY;
    throw Error("not a number: " + s);
}

static nlohmann::json values(const std::vector<Value>& vs) {
    nlohmann::json out = nlohmann::json::array();
    for (const Value& v : vs) {
        nlohmann::json one = nlohmann::json::array();
        for (double x : v.v) one.push_back(number(x));
        out.push_back(one);
    }
    return out;
}

static std::vector<Value> values(const nlohmann::json& j) {
    std::vector<Value> out;
    for (const nlohmann::json& one : j) {
        Value v;
        for (const nlohmann::json& x : one) v.v.push_back(number(x));
        out.push_back(v);
    }
    return out;
}

nlohmann::json recordVisibleCases(const FunctionSuite& suite, size_t perGroup) {
    std::vector<FunctionCase> all = suite.cases();
    std::map<std::string, std::vector<size_t>> byGroup;
    for (size_t i = 0; i < all.size(); ++i) byGroup[all[i].group].push_back(i);
    std::vector<size_t> keep;
    for (auto& [group, index] : byGroup) {
        size_t n = std::min(perGroup, index.size());
        for (size_t k = 0; k < n; ++k) keep.push_back(index[n == 1 ? 0 : k * (index.size() - 1) / (n - 1)]);
    }
    std::sort(keep.begin(), keep.end());
    nlohmann::json cases = nlohmann::json::array();
    for (size_t i : keep) {
        const FunctionCase& c = all[i];
        nlohmann::json j = {{"in", values(c.in)},
                            {"expected", values(c.expected)},
                            {"tolerance", c.tolerance},
                            {"call", c.call},
                            {"group", c.group}};
        for (const std::vector<Value>& other : c.alsoRight) j["also_right"].push_back(values(other));
        if (!c.componentTolerance.empty()) j["component_tolerance"] = c.componentTolerance;
        cases.push_back(j);
    }
    return {{"function", suite.name()}, {"all", all.size()}, {"cases", cases}};
}

// The recorded file, read once: {"lab", "suites": {task: recordVisibleCases}}.
static const nlohmann::json& recorded(const std::string& lab) {
    static std::map<std::string, nlohmann::json> read;
    auto it = read.find(lab);
    if (it != read.end()) return it->second;
    std::string path = recordedCasesPath(lab);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(readTextFile(path, 64 << 20)).at("suites");
    } catch (const std::exception& e) {
        throw Error(where(path) + "cannot read the recorded cases (" + e.what() +
                    "): this copy has neither them nor the references");
    }
    return read[lab] = j;
}

static std::vector<FunctionCase> casesOf(const std::string& lab, const std::string& task) {
    auto g = generators().find(lab + " " + task);
    if (g != generators().end()) return g->second();
    const nlohmann::json& suites = recorded(lab);
    if (!suites.contains(task)) throw Error(where(recordedCasesPath(lab)) + "no cases recorded for " + task);
    std::vector<FunctionCase> out;
    for (const nlohmann::json& j : suites[task].at("cases")) {
        FunctionCase c;
        c.in = values(j.at("in")), c.expected = values(j.at("expected"));
        for (const nlohmann::json& other : j.value("also_right", nlohmann::json::array()))
            c.alsoRight.push_back(values(other));
        c.tolerance = j.at("tolerance").get<double>();
        if (j.contains("component_tolerance"))
            c.componentTolerance = j["component_tolerance"].get<std::vector<double>>();
        c.call = j.at("call").get<std::string>(), c.group = j.at("group").get<std::string>();
        out.push_back(std::move(c));
    }
    return out;
}

long casesNotHere(const FunctionSuite& suite) {
    if (hasCaseGenerator(suite.lab, suite.task)) return 0;
    const nlohmann::json& task = recorded(suite.lab).value(suite.task, nlohmann::json::object());
    return task.value("all", 0L) - long(task.value("cases", nlohmann::json::array()).size());
}

bool registerFunctionSuite(FunctionSuite suite) {
    suite.parsed = parseSignature(suite.signature);
    if (!suite.cases) suite.cases = [lab = suite.lab, task = suite.task] { return casesOf(lab, task); };
    bool samplerInput = false;
    for (const GlslParam& p : suite.parsed.params) samplerInput |= p.type == GlslType::Sampler2D;
    if (samplerInput && suite.samplers.empty())
        throw Error("function suite " + suite.parsed.name + ": a sampler2D input needs the samplers it chooses among");
    // The same inputs twice would count one mistake twice. Made once per
    // process: a batch makes them before it forks, and every grade shares them.
    auto cases = std::move(suite.cases);
    auto made = std::make_shared<std::vector<FunctionCase>>();
    auto done = std::make_shared<bool>(false);
    suite.cases = [cases, made, done] {
        if (*done) return *made;
        std::vector<FunctionCase> all = cases(), unique;
        unique.reserve(all.size());
        std::unordered_set<std::string> seen;  // the floats' bits, as the probe gets them (NaN too)
        seen.reserve(all.size());
        std::string key;
        for (FunctionCase& c : all) {
            key.clear();
            for (const Value& v : c.in)
                for (double x : v.v) {
                    float f = float(x);
                    key.append(reinterpret_cast<const char*>(&f), sizeof f);
                }
            if (seen.insert(key).second) unique.push_back(std::move(c));
        }
        *made = std::move(unique);
        *done = true;
        return *made;
    };
    suites().push_back(std::move(suite));
    return true;
}

void prepareFunctionCases() {
    for (const auto& s : suites()) s.cases();
}

const FunctionSuite* findFunctionSuite(const std::string& lab, const std::string& name) {
    for (const auto& s : suites())
        if (s.lab == lab && s.name() == name) return &s;
    return nullptr;
}

std::vector<const FunctionSuite*> functionSuites(const std::string& lab) {
    std::vector<const FunctionSuite*> out;
    for (const auto& s : suites())
        if (s.lab == lab) out.push_back(&s);
    return out;
}

Outputs FunctionSuite::flatten(const std::vector<Value>& values) const {
    Outputs out;
    for (const Value& v : values) out.insert(out.end(), v.v.begin(), v.v.end());
    return out;
}

std::string FunctionSuite::showOutputs(const Outputs& out) const {
    if (show) return show(out);
    std::vector<GlslType> types = parsed.outputs();
    std::vector<std::string> names = parsed.outputNames();
    std::string s;
    size_t k = 0;
    for (size_t i = 0; i < types.size(); ++i) {
        if (k + size_t(componentCount(types[i])) > out.size()) break;
        s += (i ? ", " : "") + (names[i].empty() ? "" : names[i] + " = ") + showValue(types[i], &out[k]);
        k += size_t(componentCount(types[i]));
    }
    return s;
}

std::string checkCaseShapes(const FunctionSuite& suite, const std::vector<FunctionCase>& cases) {
    std::vector<GlslType> in = suite.parsed.inputs(), out = suite.parsed.outputs();
    auto fits = [](const std::vector<Value>& values, const std::vector<GlslType>& types) {
        if (values.size() != types.size()) return false;
        for (size_t i = 0; i < types.size(); ++i)
            if (values[i].v.size() != size_t(componentCount(types[i]))) return false;
        return true;
    };
    for (const FunctionCase& c : cases) {
        if (!fits(c.in, in)) return c.call + ": its inputs do not fit " + suite.signature;
        if (!fits(c.expected, out)) return c.call + ": its expected outputs do not fit " + suite.signature;
        for (const std::vector<Value>& other : c.alsoRight)
            if (!fits(other, out)) return c.call + ": an answer it also accepts does not fit " + suite.signature;
    }
    return "";
}

long FunctionCheck::firstWrong() const {
    auto it = std::find(caseWrong.begin(), caseWrong.end(), true);
    return it == caseWrong.end() ? -1 : long(it - caseWrong.begin());
}

// How far one output is from what it expects; an angle-like output (period
// p > 0) is compared the short way round and must lie in [0, p).
static double componentError(double got, double want, double period) {
    if (got == want) return 0;  // also an infinity the contract asks for
    double d = std::fabs(got - want);
    if (period > 0)
        d = got < 0 || got >= period ? INFINITY : std::min(std::fmod(d, period), period - std::fmod(d, period));
    return d;
}

// The largest difference of a case's outputs from what it expects, and
// (`scaled`) the largest as a share of each output's own tolerance `scale`;
// NaN and an infinity not expected count as infinitely far.
static double caseError(const Outputs& got, const Outputs& want, const std::vector<double>& periods,
                        const std::vector<double>& scale, bool& finite, double& scaled) {
    double worst = 0;
    finite = true, scaled = 0;
    for (size_t k = 0; k < want.size() && k < got.size(); ++k) {
        if (got[k] != want[k] && !std::isfinite(got[k])) finite = false;
        double d = componentError(got[k], want[k], k < periods.size() ? periods[k] : 0);
        worst = std::max(worst, d);
        if (k < scale.size()) scaled = std::max(scaled, d / scale[k]);  // 0 / 0 (NaN) leaves it
    }
    if (!finite) scaled = INFINITY;
    return finite ? worst : INFINITY;
}

FunctionCheck checkOutputs(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                           const std::vector<Outputs>& outputs, double tolerance) {
    FunctionCheck check;
    check.total = long(cases.size());
    check.caseWrong.assign(cases.size(), false);
    check.caseError.assign(cases.size(), 0);
    check.caseUsed.assign(cases.size(), 0);
    for (size_t i = 0; i < cases.size(); ++i) {
        const FunctionCase& c = cases[i];
        // Each output within the plan's tolerance plus the case's, or plus
        // its own where the case has one per output (outputs of their own
        // sizes).
        std::vector<double> scale(outputs[i].size(), tolerance + c.tolerance);
        for (size_t k = 0; k < c.componentTolerance.size() && k < scale.size(); ++k)
            scale[k] = tolerance + c.componentTolerance[k];
        // The nearest of the answers the case accepts.
        bool finite;
        double used;
        double error = caseError(outputs[i], suite.flatten(c.expected), suite.periods, scale, finite, used);
        for (const std::vector<Value>& other : c.alsoRight) {
            bool otherFinite;
            double otherUsed;
            double e = caseError(outputs[i], suite.flatten(other), suite.periods, scale, otherFinite, otherUsed);
            if (e < error) error = e, finite = otherFinite;
            used = std::min(used, otherUsed);
        }
        check.caseError[i] = error;
        if (!finite) check.nonFinite++;
        check.maxError = std::max(check.maxError, error);
        check.caseUsed[i] = used;
        check.caseWrong[i] = !(used <= 1);
        if (check.caseWrong[i]) check.wrong++;
    }
    return check;
}

std::string caseLine(const FunctionSuite& suite, const FunctionCase& c, const Outputs& got) {
    std::string expected = suite.showOutputs(suite.flatten(c.expected));
    for (const std::vector<Value>& other : c.alsoRight) expected += " or " + suite.showOutputs(suite.flatten(other));
    return c.call + " returned " + suite.showOutputs(got) + ", expected " + expected;
}

// How large a case's inputs are, for "the simplest failing case".
static double inputSize(const FunctionCase& c) {
    double size = 0;
    for (const Value& v : c.in)
        for (double x : v.v) size += std::isfinite(x) ? std::fabs(x) : 1e30;
    return size;
}

FunctionScore scoreFunction(const TestSpec& spec, const std::vector<FunctionCase>& cases, const FunctionCheck& check) {
    FunctionScore score;
    std::vector<CaseGroup> groups = spec.groups;
    if (groups.empty()) groups.push_back(CaseGroup{"all cases", 1, false, "", {}, 0});
    for (const CaseGroup& g : groups) {
        GroupResult r;
        r.name = g.name, r.hint = g.hint, r.stiff = g.stiff, r.share = g.share;
        score.groups.push_back(r);
    }
    for (size_t i = 0; i < cases.size(); ++i) {
        GroupResult* g = nullptr;
        for (GroupResult& r : score.groups)
            if (spec.groups.empty() || r.name == cases[i].group) g = &r;
        if (!g) {
            score.problem = "the case " + cases[i].call + " is in group '" + cases[i].group +
                            "', which the plan does not list for " + spec.name;
            return score;
        }
        g->total++;
        if (!check.caseWrong[i]) continue;
        g->wrong++;
        if (g->simplest < 0 || inputSize(cases[i]) < inputSize(cases[size_t(g->simplest)])) g->simplest = long(i);
        if (g->worst < 0 || check.caseError[i] > check.caseError[size_t(g->worst)]) g->worst = long(i);
    }
    double sum = 0;
    for (GroupResult& g : score.groups) {
        if (g.total == 0) {
            score.problem = "the plan's group '" + g.name + "' of " + spec.name + " has no cases";
            return score;
        }
        double right = double(g.total - g.wrong) / double(g.total);
        if (g.wrong == 0)
            g.earned = g.share;
        else if (g.stiff)
            g.earned = 0;
        else
            g.earned = std::max(0.0, (right - spec.partialFrom) / (1 - spec.partialFrom)) *
                       std::max(0.0, g.share - spec.failCost);
        sum += g.earned;
    }
    score.points = std::floor(spec.points * sum * 100 + 1e-9) / 100;
    return score;
}

nlohmann::json recordWrongOutputs(const std::vector<Outputs>& outputs, const FunctionCheck& check) {
    nlohmann::json wrong = nlohmann::json::array();
    for (size_t i = 0; i < outputs.size() && wrong.size() < kRecordedWrongCases; ++i)
        if (check.caseWrong[i]) wrong.push_back({i, outputs[i]});  // nlohmann writes NaN and infinity as null
    return wrong;
}

bool matchesRecordedOutputs(const nlohmann::json& recorded, const std::vector<FunctionCase>& cases,
                            const std::vector<Outputs>& outputs, double tolerance, const std::vector<bool>& wrong) {
    if (!recorded.is_array() || recorded.empty()) return false;
    // Wrong exactly where the mistake is, over the cases its record covers
    // (all of them, where it has fewer than the most it keeps): a mistake
    // wrong on a few of the cases this one gets wrong is another mistake.
    if (!wrong.empty()) {
        size_t covered = recorded.size() < kRecordedWrongCases ? wrong.size() : recorded.back()[0].get<size_t>() + 1;
        std::vector<bool> theirs(std::min(covered, wrong.size()), false);
        for (const auto& entry : recorded)
            if (entry[0].get<size_t>() < theirs.size()) theirs[entry[0].get<size_t>()] = true;
        for (size_t i = 0; i < theirs.size(); ++i)
            if (theirs[i] != wrong[i]) return false;
    }
    for (const auto& entry : recorded) {
        size_t i = entry[0].get<size_t>();
        if (i >= outputs.size() || entry[1].size() != outputs[i].size()) return false;
        for (size_t k = 0; k < outputs[i].size(); ++k) {
            const auto& w = entry[1][k];
            double got = outputs[i][k];
            bool same = w.is_number() ? std::fabs(got - w.get<double>()) <= tolerance + cases[i].tolerance + 1e-6
                                      : !std::isfinite(got);
            if (!same) return false;
        }
    }
    return true;
}

}  // namespace texmap
