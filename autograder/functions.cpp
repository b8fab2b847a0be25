#include "functions.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "error.h"

namespace texmap {

static std::vector<FunctionSuite>& suites() {
    static std::vector<FunctionSuite> all;
    return all;
}

bool registerFunctionSuite(FunctionSuite suite) {
    suite.parsed = parseSignature(suite.signature);
    bool samplerInput = false;
    for (const GlslParam& p : suite.parsed.params) samplerInput |= p.type == GlslType::Sampler2D;
    if (samplerInput && suite.samplers.empty())
        throw Error("function suite " + suite.parsed.name + ": a sampler2D input needs the samplers it chooses among");
    // The same inputs twice would count one mistake twice.
    auto cases = std::move(suite.cases);
    suite.cases = [cases] {
        std::vector<FunctionCase> all = cases(), unique;
        std::set<std::vector<uint32_t>> seen;  // the floats' bits, as the probe gets them (NaN too)
        for (FunctionCase& c : all) {
            std::vector<uint32_t> key;
            for (const Value& v : c.in)
                for (double x : v.v) {
                    float f = float(x);
                    uint32_t bits;
                    std::memcpy(&bits, &f, sizeof bits);
                    key.push_back(bits);
                }
            if (seen.insert(key).second) unique.push_back(std::move(c));
        }
        return unique;
    };
    suites().push_back(std::move(suite));
    return true;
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
    }
    return "";
}

long FunctionCheck::firstWrong() const {
    auto it = std::find(caseWrong.begin(), caseWrong.end(), true);
    return it == caseWrong.end() ? -1 : long(it - caseWrong.begin());
}

// The largest difference of a case's outputs from what it expects; NaN and
// an infinity not expected count as infinitely far.
static double caseError(const Outputs& got, const Outputs& want, const std::vector<double>& periods, bool& finite) {
    double worst = 0;
    finite = true;
    for (size_t k = 0; k < want.size() && k < got.size(); ++k) {
        if (got[k] == want[k]) continue;  // also an infinity the contract asks for
        if (!std::isfinite(got[k])) finite = false;
        double d = std::fabs(got[k] - want[k]), p = k < periods.size() ? periods[k] : 0;
        if (p > 0) d = got[k] < 0 || got[k] >= p ? INFINITY : std::min(std::fmod(d, p), p - std::fmod(d, p));
        worst = std::max(worst, d);
    }
    return finite ? worst : INFINITY;
}

FunctionCheck checkOutputs(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                           const std::vector<Outputs>& outputs, double tolerance) {
    FunctionCheck check;
    check.total = long(cases.size());
    check.caseWrong.assign(cases.size(), false);
    check.caseError.assign(cases.size(), 0);
    for (size_t i = 0; i < cases.size(); ++i) {
        bool finite;
        double error = caseError(outputs[i], suite.flatten(cases[i].expected), suite.periods, finite);
        check.caseError[i] = error;
        if (!finite) check.nonFinite++;
        check.maxError = std::max(check.maxError, error);
        if (!(error <= tolerance + cases[i].tolerance)) check.caseWrong[i] = true, check.wrong++;
    }
    return check;
}

std::string caseLine(const FunctionSuite& suite, const FunctionCase& c, const Outputs& got) {
    return c.call + " returned " + suite.showOutputs(got) + ", expected " +
           suite.showOutputs(suite.flatten(c.expected));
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
    for (size_t i = 0; i < outputs.size() && wrong.size() < 32; ++i)
        if (check.caseWrong[i]) wrong.push_back({i, outputs[i]});  // nlohmann writes NaN and infinity as null
    return wrong;
}

bool matchesRecordedOutputs(const nlohmann::json& recorded, const std::vector<FunctionCase>& cases,
                            const std::vector<Outputs>& outputs, double tolerance) {
    if (!recorded.is_array() || recorded.empty()) return false;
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
