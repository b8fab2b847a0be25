#include "autograder/output_patterns.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "framework/format.h"

namespace texmap {
namespace {

struct Answer {
    const FunctionCase* c;
    const Outputs* got;
    Outputs want;
    double tolerance;  // the plan's and the case's, as checkOutputs allows
};

const char* const kComponents[] = {"x", "y", "z", "w"};

// What float rounding may move a right answer by: a few ulps of the larger.
double rounding(double a, double b) {
    return 4e-7 * std::max(std::fabs(a), std::fabs(b));
}

// Equal within the tolerance and float rounding.
bool near(double a, double b, double tolerance) {
    return std::fabs(a - b) <= tolerance + rounding(a, b);
}

bool holdsForAll(const std::vector<Answer>& answers, const std::function<bool(const Answer&)>& holds) {
    return std::all_of(answers.begin(), answers.end(), holds);
}

// got is `expect` in every component.
bool matches(const Answer& a, const Outputs& expect) {
    for (size_t c = 0; c < a.want.size(); ++c)
        if (!near((*a.got)[c], expect[c], a.tolerance)) return false;
    return true;
}

bool whole(double k) {
    return std::fabs(k - std::round(k)) < 1e-4 * std::max(1.0, std::fabs(k));
}
bool wholeInverse(double k) {
    return std::fabs(1 / k - std::round(1 / k)) < 1e-4 * std::fabs(1 / k);
}

// "2", "-1", "1/4", "0.7071"
std::string number(double k) {
    if (whole(k)) return format("%.0f", k);
    if (wholeInverse(k)) return format("%s1/%.0f", k < 0 ? "-" : "", std::fabs(std::round(1 / k)));
    return format("%.4g", k);
}

// The k with got = k want in every answer and component, or NaN.
double commonFactor(const std::vector<Answer>& answers) {
    double k = NAN;
    for (const Answer& a : answers) {
        size_t j = 0;
        for (size_t c = 1; c < a.want.size(); ++c)
            if (std::fabs(a.want[c]) > std::fabs(a.want[j])) j = c;
        if (std::fabs(a.want[j]) < 1e-6) return NAN;
        double kj = (*a.got)[j] / a.want[j];
        if (std::isnan(k))
            k = kj;
        else if (std::fabs(kj - k) > 1e-4 * std::max(1.0, std::fabs(k)))
            return NAN;
        Outputs scaled = a.want;
        for (double& x : scaled) x *= k;
        if (!matches(a, scaled)) return NAN;
    }
    return k;
}

double length(const Outputs& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s);
}

// got and want point along one line (sign +1: the same way, -1: opposite).
bool alongOneLine(const Answer& a, double sign) {
    double lg = length(*a.got), lw = length(a.want);
    if (!(lg > 1e-6 && lw > 1e-6)) return false;
    for (size_t c = 0; c < a.want.size(); ++c)
        if (std::fabs((*a.got)[c] / lg - sign * a.want[c] / lw) > 1e-4) return false;
    return true;
}

// "In the wrong case here, ", "In all 3 wrong cases here, "
std::string inWrongCases(size_t n) {
    return n == 1 ? "In the wrong case here, " : format("In all %zu wrong cases here, ", n);
}

// "In all 3 wrong cases here, " or, where a pattern holds in many but not
// all of them (a swap inside the texture, not where a wrap joins in),
// "In 40 of the 152 wrong cases here, "; "" where it holds in too few. An
// exact swap or sign change does not happen by chance, so a quarter and
// two cases are many.
std::string inHowMany(size_t holds, size_t of) {
    if (holds == of) return inWrongCases(of);
    if (holds >= 2 && 4 * holds >= of) return format("In %zu of the %zu wrong cases here, ", holds, of);
    return "";
}

size_t countHolds(const std::vector<Answer>& answers, const std::function<bool(const Answer&)>& holds) {
    return size_t(std::count_if(answers.begin(), answers.end(), holds));
}

// One component's sign, two components exchanged, or (`directions`: the
// answer is a direction or a point, not a colour) the right line through
// the origin at the wrong length or the wrong way.
std::string componentPattern(const std::vector<Answer>& answers, size_t n, bool directions, size_t total) {
    auto count = [&](const std::function<void(Outputs&)>& change) {
        return countHolds(answers, [&](const Answer& a) {
            Outputs w = a.want;
            change(w);
            return matches(a, w);
        });
    };
    for (size_t i = 0; i < n; ++i) {
        std::string where = inHowMany(count([&](Outputs& w) { w[i] = -w[i]; }), total);
        if (!where.empty())
            return where + "your answer is the expected one except that its " + kComponents[i] +
                   " has the opposite sign.";
    }
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
            std::string where = inHowMany(count([&](Outputs& w) { std::swap(w[i], w[j]); }), total);
            if (!where.empty())
                return where + "your answer is the expected one with its " + kComponents[i] + " and " + kComponents[j] +
                       " exchanged.";
        }
    if (!directions || answers.size() != total) return "";
    std::string where = inWrongCases(total);
    if (holdsForAll(answers, [](const Answer& a) { return alongOneLine(a, 1); }))
        return where + "your answer points the expected way, but its length is not the expected one.";
    if (holdsForAll(answers, [](const Answer& a) { return alongOneLine(a, -1); }))
        return where + "your answer points exactly the opposite way to the expected one.";
    return "";
}

// The same single component wrong in every answer, the rest right (an
// angle-like component compared the short way round, as checkOutputs does).
std::string oneComponentOff(const std::vector<Answer>& answers, size_t n, const std::vector<double>& periods) {
    auto off = [&](const Answer& a, size_t c) {
        double d = std::fabs((*a.got)[c] - a.want[c]), p = c < periods.size() ? periods[c] : 0;
        if (p > 0) d = std::min(std::fmod(d, p), p - std::fmod(d, p));
        return d > a.tolerance + rounding((*a.got)[c], a.want[c]);
    };
    for (size_t c = 0; c < n; ++c)
        if (holdsForAll(answers, [&](const Answer& a) {
                for (size_t k = 0; k < n; ++k)
                    if (off(a, k) != (k == c)) return false;
                return true;
            }))
            return inWrongCases(answers.size()) + "only the " + kComponents[c] +
                   " of your answer is off; the rest is right.";
    return "";
}

// The first of the suite's checks that the wrong answers break, in how
// many of those it applies to; or, when every answer is clearly wrong, one
// that they all keep.
std::string checkedPattern(const FunctionSuite& suite, const std::vector<Answer>& answers, size_t total,
                           bool clearlyWrong) {
    for (const OutputCheck& check : suite.checks) {
        size_t broken = 0;
        for (const Answer& a : answers) broken += check.holds(a.c->in, a.want) && !check.holds(a.c->in, *a.got);
        if (!broken) continue;
        if (broken == total) return inWrongCases(broken) + check.broken + ".";
        return format("In %zu of the %zu wrong cases here, ", broken, total) + check.broken + ".";
    }
    for (const OutputCheck& check : suite.checks)
        if (clearlyWrong && answers.size() == total && !check.kept.empty() &&
            holdsForAll(answers,
                        [&](const Answer& a) { return check.holds(a.c->in, a.want) && check.holds(a.c->in, *a.got); }))
            return inWrongCases(answers.size()) + check.kept + ".";
    return "";
}

// The first condition that holds for every wrong case of `group` and for
// some, not all, of its cases, those without it all being right.
std::string conditionPattern(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                             const std::vector<bool>& wrong, const std::string& group) {
    for (const CaseCondition& condition : suite.conditions) {
        size_t inGroup = 0, with = 0, wrongWith = 0, wrongWithout = 0;
        for (size_t i = 0; i < cases.size(); ++i) {
            if (!group.empty() && cases[i].group != group) continue;
            bool holds = condition.holds(cases[i].in);
            ++inGroup, with += holds;
            if (wrong[i]) ++(holds ? wrongWith : wrongWithout);
        }
        if (wrongWith && !wrongWithout && with < inGroup)
            return "Every wrong case here is one where " + condition.says + "; the cases here without that are right.";
    }
    return "";
}

// What the wrong answers themselves share.
std::string answersPattern(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                           const std::vector<Outputs>& outputs, const std::vector<bool>& wrong,
                           const std::string& group, double tolerance) {
    std::vector<GlslType> types = suite.parsed.outputs();
    for (GlslType t : types)
        if (t == GlslType::Bool || t == GlslType::Sampler2D) return "";
    // The wrong cases with finite answers; `answers`: those off by more
    // than float rounding of a right idea could make them (what such
    // answers share says something about the idea; a precision problem's
    // share nothing worth saying).
    std::vector<Answer> finite, answers;
    size_t total = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        if (!wrong[i] || (!group.empty() && cases[i].group != group)) continue;
        ++total;
        Answer a{&cases[i], &outputs[i], suite.flatten(cases[i].expected), tolerance + cases[i].tolerance};
        if (a.got->size() != a.want.size() || a.want.empty()) return "";
        bool isFinite = true;
        for (size_t c = 0; c < a.want.size(); ++c) isFinite &= std::isfinite((*a.got)[c]) && std::isfinite(a.want[c]);
        if (!isFinite) continue;
        finite.push_back(a);
        for (size_t c = 0; c < a.want.size(); ++c)
            if (std::fabs((*a.got)[c] - a.want[c]) > 1e-3 * std::max(1.0, std::fabs(a.want[c]))) {
                answers.push_back(a);
                break;
            }
    }
    if (finite.empty()) return "";
    // One vector (an adapter's packing of several outputs has no x and y
    // to speak of).
    bool sampled = false;
    for (GlslType t : suite.parsed.inputs()) sampled |= t == GlslType::Sampler2D;
    size_t n = types.size() == 1 && !suite.packed && !isIntegral(types[0]) ? size_t(componentCount(types[0])) : 0;
    if (n > 4) n = 0;
    bool periodic = std::any_of(suite.periods.begin(), suite.periods.end(), [](double p) { return p > 0; });
    if (answers.size() < total) {
        // Some answers are not finite or are near right: only a swap or a
        // sign in many of the rest, or a property they break, is worth saying.
        if (n >= 2 && !periodic && !answers.empty()) {
            std::string p = componentPattern(answers, n, false, total);
            if (!p.empty()) return p;
        }
        return checkedPattern(suite, finite, total, false);
    }
    // An angle compared the short way round has no factor or offset to speak of.
    if (!periodic) {
        std::string where = inWrongCases(answers.size());
        double k = commonFactor(answers);
        // A factor says something when it is a plain number (2, 1/4, -1) or
        // shared by several answers; one answer's 0.8358 is chance.
        if (std::isfinite(k) && std::fabs(k) > 1e-6 && std::fabs(k - 1) > 1e-3 &&
            (whole(k) || wholeInverse(k) || answers.size() >= 3)) {
            if (std::fabs(k + 1) < 1e-4) return where + "your answer is the expected one with its sign reversed.";
            return where + "your answer is " + number(k) + " times the expected one.";
        }
        // An offset, like a factor: one answer always has one, so it takes
        // several, or an index one off.
        if (answers[0].want.size() == 1) {
            double offset = (*answers[0].got)[0] - answers[0].want[0];
            bool oneOff = isIntegral(types[0]) && std::fabs(offset) == 1;
            if ((answers.size() >= 2 || oneOff) &&
                holdsForAll(answers, [&](const Answer& a) { return matches(a, {a.want[0] + offset}); }))
                return where + "your answer is " + number(std::fabs(offset)) + (offset > 0 ? " more" : " less") +
                       " than the expected one.";
        }
        if (n >= 2) {
            std::string p = componentPattern(answers, n, !sampled && n < 4, total);
            if (!p.empty()) return p;
        }
    }
    if (n >= 2) {
        std::string p = oneComponentOff(answers, n, suite.periods);
        if (!p.empty()) return p;
    }
    return checkedPattern(suite, answers, total, true);
}

}  // namespace

std::string outputPattern(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                          const std::vector<Outputs>& outputs, const std::vector<bool>& wrong, const std::string& group,
                          double tolerance) {
    std::string which = conditionPattern(suite, cases, wrong, group);
    std::string what = answersPattern(suite, cases, outputs, wrong, group, tolerance);
    return which.empty() || what.empty() ? which + what : which + " " + what;
}

}  // namespace texmap
