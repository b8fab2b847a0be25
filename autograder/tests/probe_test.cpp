// Function tests with any inputs: signatures of every type, `out` and
// `inout` parameters and void functions, run through a generated probe
// against the same functions computed here in C++.
#include "autograder/probe.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "framework/context.h"
#include "framework/error.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

TEST(Signature, ReadsEveryTypeAndQualifier) {
    Signature s = parseSignature("bool intersectPicture(vec3 pModel, vec3 rModel, mat4 model2picture, out vec2 uv)");
    EXPECT_EQ(s.name, "intersectPicture");
    EXPECT_EQ(s.returns, GlslType::Bool);
    ASSERT_EQ(s.params.size(), 4u);
    EXPECT_TRUE(s.params[3].out);
    EXPECT_FALSE(s.params[3].in);
    EXPECT_EQ(s.inputs(), (std::vector<GlslType>{GlslType::Vec3, GlslType::Vec3, GlslType::Mat4}));
    EXPECT_EQ(s.outputs(), (std::vector<GlslType>{GlslType::Bool, GlslType::Vec2}));
    Signature v = parseSignature("void refractEye(in vec3 v, inout vec3 n, float eta, out bool total, out ivec4 k)");
    EXPECT_EQ(v.inputs(), (std::vector<GlslType>{GlslType::Vec3, GlslType::Vec3, GlslType::Float}));
    EXPECT_EQ(v.outputs(), (std::vector<GlslType>{GlslType::Vec3, GlslType::Bool, GlslType::IVec4}));
    EXPECT_EQ(parseSignature("mat3 uprightTextureMatrix()").params.size(), 0u);
    EXPECT_EQ(componentCount(GlslType::Mat4), 16);
    EXPECT_EQ(componentCount(GlslType::Mat3), 9);
}

TEST(Signature, RefusesWhatItCannotCarry) {
    for (const char* bad : {"vec4 f(sampler3D t)", "vec4 f(float)", "f(float x)", "vec4 f(out sampler2D t)",
                            "sampler2D f(float x)", "vec4 f(float x", "dvec4 f(float x)"})
        EXPECT_THROW(parseSignature(bad), Error) << bad;
}

TEST(Signature, ShowsValuesAsGlslWritesThem) {
    double m[9] = {1, 0, 0, 0, -1, 0, 0, 1, 1};
    EXPECT_EQ(showValue(GlslType::Mat3, m), "mat3((1, 0, 0), (0, -1, 0), (0, 1, 1))");
    double b = 1, v[2] = {0.25, -3};
    EXPECT_EQ(showValue(GlslType::Bool, &b), "true");
    EXPECT_EQ(showValue(GlslType::Vec2, v), "(0.25, -3)");
}

// Lab 3's intersection and lab 4's refraction have these shapes; the test
// writes its own GLSL for them, so it depends on no lab's solution.
const char* kFunctions = R"(
bool hitPlane(vec3 p, vec3 r, mat4 model2picture, out vec2 uv) {
    vec4 q = model2picture * vec4(p, 1.0);
    vec4 d = model2picture * vec4(r, 0.0);
    float s = -q.z / d.z;
    uv = (q + s * d).xy;
    return s >= 0.0;
}
void bend(vec3 v, inout vec3 n, ivec2 k, bool flip, mat3 m, out float len, out ivec3 code) {
    n = m * (flip ? -n : n) + v;
    len = float(k.x * k.y);
    code = ivec3(k, k.x - k.y);
}
)";

FunctionSuite suite(const std::string& signature, std::function<std::vector<FunctionCase>()> cases) {
    FunctionSuite s;
    s.lab = "01-filters", s.task = "L0.0", s.signature = signature, s.cases = std::move(cases);
    s.parsed = parseSignature(signature);
    return s;
}

std::vector<Outputs> run(const FunctionSuite& s, const std::vector<FunctionCase>& cases) {
    const Lab& lab = findLab(s.lab);
    Program probe = compileProbe(lab, s, test::referenceShaders(lab), {{"probe_test functions", kFunctions}});
    EXPECT_EQ(checkCaseShapes(s, cases), "");
    return runProbe(s, probe, cases);
}

TEST(Probe, CarriesMatricesPointsAndOutParameters) {
    auto context = createHeadless();
    std::vector<FunctionCase> cases;
    // More than one row of 64 cases, and a matrix per case.
    for (int i = 0; i < 150; ++i) {
        glm::mat4 m = glm::rotate(glm::mat4(1), 0.01f * float(i), glm::vec3(0.3f, 1, 0.2f));
        m = glm::translate(m, glm::vec3(0.1f * float(i % 7), -0.5f, 2));
        glm::vec3 p(0.01f * float(i), 1, -1), r(0.2f, -0.1f, float(i % 3) - 1.5f);
        glm::dvec4 q = glm::dmat4(m) * glm::dvec4(p, 1), d = glm::dmat4(m) * glm::dvec4(r, 0);
        double s = -q.z / d.z;
        FunctionCase c;
        c.in = {p, r, m};
        c.expected = {s >= 0, glm::dvec2(q + s * d)};
        c.tolerance = 1e-3 * (1 + std::fabs(s));
        cases.push_back(c);
    }
    FunctionSuite s = suite("bool hitPlane(vec3 p, vec3 r, mat4 model2picture, out vec2 uv)",
                            [] { return std::vector<FunctionCase>{}; });
    std::vector<Outputs> out = run(s, cases);
    FunctionCheck check = checkOutputs(s, cases, out, 0);
    EXPECT_EQ(check.wrong, 0) << caseLine(s, cases[size_t(std::max(0L, check.firstWrong()))],
                                          out[size_t(std::max(0L, check.firstWrong()))]);
    EXPECT_EQ(check.total, 150);
}

TEST(Probe, CarriesIntegersBoolsAndInoutParameters) {
    auto context = createHeadless();
    std::vector<FunctionCase> cases;
    for (int i = -40; i < 40; ++i) {
        glm::vec3 v(0.5f, float(i), -2), n(1, 2, 3);
        glm::ivec2 k(i, 3 - i);
        bool flip = i % 2 != 0;
        glm::mat3 m(2, 0, 0, 0, 1, 0, 1, 0, 1);
        FunctionCase c;
        c.in = {v, n, k, flip, m};
        glm::dvec3 bent = glm::dmat3(m) * (flip ? -glm::dvec3(n) : glm::dvec3(n)) + glm::dvec3(v);
        c.expected = {bent, double(k.x * k.y), glm::ivec3(k, k.x - k.y)};
        cases.push_back(c);
    }
    FunctionSuite s =
        suite("void bend(vec3 v, inout vec3 n, ivec2 k, bool flip, mat3 m, out float len, out ivec3 code)", nullptr);
    std::vector<Outputs> out = run(s, cases);
    FunctionCheck check = checkOutputs(s, cases, out, 1e-5);
    EXPECT_EQ(check.wrong, 0) << caseLine(s, cases[size_t(std::max(0L, check.firstWrong()))],
                                          out[size_t(std::max(0L, check.firstWrong()))]);
    EXPECT_EQ(s.showOutputs(out[0]), "n = (5.5, -38, 1), len = -1720, code = (-40, 43, -83)");
}

TEST(Probe, AWrongAnswerIsSeenInEveryOutput) {
    auto context = createHeadless();
    FunctionCase c;
    c.in = {glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::mat4(1)};
    c.expected = {true, glm::dvec2(0, 0)};
    FunctionSuite s = suite("bool hitPlane(vec3 p, vec3 r, mat4 model2picture, out vec2 uv)", nullptr);
    std::vector<FunctionCase> cases = {c, c, c};
    cases[1].expected = {false, glm::dvec2(0, 0)};  // the flag differs
    cases[2].expected = {true, glm::dvec2(0, 1)};   // the out parameter differs
    std::vector<Outputs> out = run(s, cases);
    FunctionCheck check = checkOutputs(s, cases, out, 1e-6);
    EXPECT_EQ(check.caseWrong, (std::vector<bool>{false, true, true}));
    EXPECT_EQ(check.wrong, 2);
}

// A case on a boundary accepts each of its right answers, and only those,
// and says both when it is wrong.
// A suite of one signature and no probe, for checkOutputs alone; its one
// case f(1) with the given answer.
FunctionSuite checkedOnly(const char* signature, FunctionCase& c, std::vector<Value> expected) {
    FunctionSuite s;
    s.signature = signature;
    s.parsed = parseSignature(s.signature);
    c.in = {1.0f};
    c.expected = std::move(expected);
    c.call = "f(1)";
    return s;
}

TEST(Probe, ACaseWithTwoRightAnswersAcceptsEitherAndNothingElse) {
    FunctionCase c;
    FunctionSuite s = checkedOnly("vec3 f(float x)", c, {glm::dvec3(-1, 0, 0)});
    c.alsoRight = {{glm::dvec3(0)}};
    std::vector<FunctionCase> cases = {c, c, c, c};
    std::vector<Outputs> out = {{-1, 0, 0}, {0, 0, 0}, {-1, 0, 0.5}, {NAN, 0, 0}};
    FunctionCheck check = checkOutputs(s, cases, out, 1e-6);
    EXPECT_EQ(check.caseWrong, (std::vector<bool>{false, false, true, true}));
    EXPECT_EQ(check.nonFinite, 1);
    EXPECT_EQ(caseLine(s, cases[2], out[2]), "f(1) returned (-1, 0, 0.5), expected (-1, 0, 0) or (0, 0, 0)");
}

// Outputs of very different sizes, each judged by its own tolerance: x near
// 1e-4 off by 1% is wrong although y near 1e4 may move by far more.
TEST(Probe, EachOutputWithItsOwnToleranceIsJudgedByItsOwnSize) {
    FunctionCase c;
    FunctionSuite s = checkedOnly("vec2 f(float x)", c, {glm::dvec2(3e-4, 2e4)});
    c.componentTolerance = {1e-10, 1e-2};
    c.tolerance = 1e-2;
    std::vector<FunctionCase> cases = {c, c, c};
    std::vector<Outputs> out = {{3e-4 + 5e-11, 2e4 + 5e-3}, {3e-4 + 3e-6, 2e4}, {3e-4, 2e4 + 2e-2}};
    FunctionCheck check = checkOutputs(s, cases, out, 0);
    EXPECT_EQ(check.caseWrong, (std::vector<bool>{false, true, true}));
    EXPECT_NEAR(check.caseUsed[0], 0.5, 1e-3);
    EXPECT_GT(check.caseUsed[1], 1);
}

}  // namespace
}  // namespace texmap
