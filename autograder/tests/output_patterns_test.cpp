// What a group's wrong answers have in common (output_patterns.h), on
// answers made up here: each pattern found where it holds for every wrong
// case of the group, and nothing said where it does not.
#include "autograder/output_patterns.h"

#include <gtest/gtest.h>

#include <cmath>

namespace texmap {
namespace {

struct Made {
    FunctionSuite suite;
    std::vector<FunctionCase> cases;
    std::vector<Outputs> outputs;
    std::vector<bool> wrong;
    void add(std::vector<double> expected, std::vector<double> got, const std::string& group = "g") {
        FunctionCase c;
        c.in = {Value(1.0)};
        Value v;
        v.v = expected;
        c.expected = {v};
        c.call = "f(1.0)";
        c.group = group;
        cases.push_back(c);
        outputs.push_back(got);
        bool differs = false;
        for (size_t i = 0; i < got.size(); ++i) differs |= !(std::fabs(got[i] - expected[i]) <= 1e-6);
        wrong.push_back(differs);
    }
    std::string pattern(const std::string& group = "g") const {
        return outputPattern(suite, cases, outputs, wrong, group, 1e-6);
    }
};

Made returning(const std::string& signature) {
    Made m;
    m.suite.signature = signature;
    m.suite.parsed = parseSignature(signature);
    return m;
}

TEST(OutputPatterns, TheSameFactorInEveryWrongCase) {
    Made m = returning("float f(float x)");
    m.add({0.25}, {0.5});
    m.add({-1.5}, {-3.0});
    m.add({2}, {2});  // right: not part of the pattern
    EXPECT_EQ(m.pattern(), "In all 2 wrong cases here, your answer is 2 times the expected one.");
    m.add({1}, {2.5});
    EXPECT_EQ(m.pattern(), "");
}

TEST(OutputPatterns, AFactorBelowOneReadsAsAFraction) {
    Made m = returning("vec3 f(float x)");
    m.add({0.4, 0, -0.8}, {0.1, 0, -0.2});
    EXPECT_EQ(m.pattern(), "In the wrong case here, your answer is 1/4 times the expected one.");
}

TEST(OutputPatterns, TheSignReversed) {
    Made m = returning("float f(float x)");
    m.add({0.3}, {-0.3});
    m.add({-2}, {2});
    EXPECT_EQ(m.pattern(), "In all 2 wrong cases here, your answer is the expected one with its sign reversed.");
}

TEST(OutputPatterns, TheSameOffset) {
    Made m = returning("int f(float x)");
    m.add({3}, {4});
    m.add({7}, {8});
    m.add({0}, {1});
    EXPECT_EQ(m.pattern(), "In all 3 wrong cases here, your answer is 1 more than the expected one.");
}

TEST(OutputPatterns, OneComponentsSignAndTwoComponentsExchanged) {
    Made flip = returning("vec3 f(float x)");
    flip.add({0.6, 0.8, 0}, {0.6, -0.8, 0});
    flip.add({0, 0.6, 0.8}, {0, -0.6, 0.8});
    EXPECT_EQ(flip.pattern(),
              "In all 2 wrong cases here, your answer is the expected one except that its y has "
              "the opposite sign.");
    Made swap = returning("vec2 f(float x)");
    swap.add({0.25, 0.75}, {0.75, 0.25});
    swap.add({0.5, 0.1}, {0.1, 0.5});
    EXPECT_EQ(swap.pattern(), "In all 2 wrong cases here, your answer is the expected one with its x and y exchanged.");
}

TEST(OutputPatterns, ASwapInMostWrongCasesIsSaidWithItsCount) {
    Made m = returning("vec4 f(float x)");
    m.add({0.5, 0.36, 0, 1}, {0.36, 0.5, 0, 1});
    m.add({0.2, 0.7, 0, 1}, {0.7, 0.2, 0, 1});
    m.add({0.3, 0.5, 0, 1}, {0.25, 0.15, 0, 1});  // where a wrap joins in: no swap
    EXPECT_EQ(m.pattern(),
              "In 2 of the 3 wrong cases here, your answer is the expected one with its x and y exchanged.");
    for (int k = 0; k < 6; ++k) m.add({0.3, 0.6, 0, 1}, {0.1 * k, 0.1, 0, 1});
    EXPECT_EQ(m.pattern(), "");  // 2 of 9: too few to speak of
}

TEST(OutputPatterns, OneAnswersFactorOnlyWhenItIsAPlainNumber) {
    Made m = returning("float f(float x)");
    m.add({0.5447099}, {0.4552903});
    EXPECT_EQ(m.pattern(), "");
    m.add({0.2}, {0.2 * 0.4552903 / 0.5447099});
    m.add({3}, {3 * 0.4552903 / 0.5447099});
    EXPECT_EQ(m.pattern(), "In all 3 wrong cases here, your answer is 0.8358 times the expected one.");
}

TEST(OutputPatterns, OnlyOneComponentOffAngleLikeOnesTheShortWayRound) {
    Made m = returning("vec2 f(float x)");
    m.suite.periods = {1, 0};
    m.add({0.25, 0.125}, {0.25, 0.038});
    m.add({0, 0.5}, {0.9999999, 0.3});  // u = 0 and 0.9999999 are a hair apart
    EXPECT_EQ(m.pattern(), "In all 2 wrong cases here, only the y of your answer is off; the rest is right.");
    m.add({0.5, 0.5}, {0.6, 0.5});
    EXPECT_EQ(m.pattern(), "");
}

TEST(OutputPatterns, TheRightDirectionAtTheWrongLength) {
    Made m = returning("vec3 f(float x)");
    m.add({0, 0, 1}, {0, 0, 3});
    m.add({0.6, 0.8, 0}, {1.2, 1.6, 0});  // a different factor: no common one
    EXPECT_EQ(
        m.pattern(),
        "In all 2 wrong cases here, your answer points the expected way, but its length is not the expected one.");
    Made opposite = returning("vec3 f(float x)");
    opposite.add({0, 0, 1}, {0, 0, -3});
    opposite.add({0.6, 0.8, 0}, {-1.2, -1.6, 0});
    EXPECT_EQ(opposite.pattern(),
              "In all 2 wrong cases here, your answer points exactly the opposite way to the expected one.");
}

TEST(OutputPatterns, NothingWhereTheAnswersShareNoPattern) {
    Made m = returning("vec3 f(float x)");
    m.add({0, 0, 1}, {0.1, 0.2, 0.3});
    m.add({1, 0, 0}, {0, 1, 0});
    EXPECT_EQ(m.pattern(), "");
}

TEST(OutputPatterns, NothingForAnswersWithinRoundingOrNotFinite) {
    Made rounding = returning("float f(float x)");
    rounding.add({1e6}, {1e6 + 0.01});  // wrong by the tolerance, right within float rounding
    EXPECT_EQ(rounding.pattern(), "");
    Made nan = returning("float f(float x)");
    nan.add({1}, {2});
    nan.add({1}, {NAN});
    EXPECT_EQ(nan.pattern(), "");
}

TEST(OutputPatterns, OnlyTheGroupsOwnCasesAndNoneForAnglesOrTruthValues) {
    Made m = returning("float f(float x)");
    m.add({1}, {2}, "a");
    m.add({1}, {5}, "b");
    EXPECT_EQ(m.pattern("a"), "In the wrong case here, your answer is 2 times the expected one.");
    EXPECT_EQ(m.pattern(""), "");  // every case: 2 and 5 times share nothing
    m.suite.periods = {1};
    EXPECT_EQ(m.pattern("a"), "");
    Made truth = returning("bool f(float x)");
    truth.add({1}, {0});
    EXPECT_EQ(truth.pattern(), "");
}

// A property of every right answer: here, that the answer is positive.
OutputCheck positive() {
    return {"your answer is not positive", "your answer is positive, but not the expected one",
            [](const std::vector<Value>&, const std::vector<double>& out) { return out[0] > 0; }};
}

TEST(OutputPatterns, ACheckBrokenInEveryOrSomeWrongCases) {
    Made m = returning("vec2 f(float x)");
    m.suite.checks = {positive()};
    m.add({1, 0}, {-1, 0.5});
    m.add({2, 0}, {-0.5, 0.1});
    EXPECT_EQ(m.pattern(), "In all 2 wrong cases here, your answer is not positive.");
    m.add({3, 0}, {2, 0.3});
    EXPECT_EQ(m.pattern(), "In 2 of the 3 wrong cases here, your answer is not positive.");
}

TEST(OutputPatterns, ACheckKeptOnlyWhereEveryAnswerIsClearlyWrong) {
    Made m = returning("vec2 f(float x)");
    m.suite.checks = {positive()};
    m.add({1, 0}, {3, 0.5});
    m.add({2, 0}, {0.5, 0.1});
    EXPECT_EQ(m.pattern(), "In all 2 wrong cases here, your answer is positive, but not the expected one.");
    Made close = returning("vec2 f(float x)");
    close.suite.checks = {positive()};
    close.add({1, 0}, {1.0002, 0});  // a precision problem keeps every property: nothing to say
    EXPECT_EQ(close.pattern(), "");
}

TEST(OutputPatterns, ACheckIsNotAskedWhereTheExpectedAnswerLacksIt) {
    Made m = returning("vec2 f(float x)");
    m.suite.checks = {positive()};
    m.add({-1, 0}, {-2, 0.5});  // a "miss": the check does not apply
    m.add({-1, 0}, {3, 0.2});
    EXPECT_EQ(m.pattern(), "");
}

// Which cases fail: said when every wrong case has the property and the
// cases without it are all right, and not when wrong cases lie on both sides
// or every case of the group has it.
TEST(OutputPatterns, WhichInputsTheWrongCasesShare) {
    Made m = returning("float f(float x)");
    m.suite.conditions = {{"x is negative", [](const std::vector<Value>& in) { return in[0].v[0] < 0; }}};
    auto add = [&](double x, double expected, double got) {
        m.add({expected}, {got});
        m.cases.back().in = {Value(x)};
    };
    add(-1, 0.3, 0.9), add(-2, 0.7, 0.8), add(1, 0.5, 0.5), add(2, 0.1, 0.1);
    EXPECT_EQ(m.pattern(), "Every wrong case here is one where x is negative; the cases here without that are right.");
    add(3, 0.2, 0.6);
    EXPECT_EQ(m.pattern(), "");
    Made all = returning("float f(float x)");
    all.suite.conditions = m.suite.conditions;
    all.add({0.35}, {0.9});
    all.cases.back().in = {Value(-1.0)};
    EXPECT_EQ(all.pattern(), "");
}

}  // namespace
}  // namespace texmap
