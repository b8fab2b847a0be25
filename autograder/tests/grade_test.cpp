// Whole-submission grading: the solution earns full marks on every backend
// and with llvmpipe's narrower vector path; the shipped stubs grade without
// a crash and score low.
#include <gtest/gtest.h>

#include <cstdlib>

#include "grader.h"
#include "grader_test_util.h"

namespace texmap {
namespace {

std::string failures(const GradeResult& r) {
    std::string s;
    for (const auto& t : r.tests)
        if (t.verdict != Verdict::Pass) s += t.lab + " " + t.id + ": " + t.output + "\n";
    return s;
}

class SolutionGrade : public ::testing::TestWithParam<Backend> {};

TEST_P(SolutionGrade, EarnsFullMarks) {
    // Never make a GL context in this process: the grader forks, and a fork
    // of a process with llvmpipe's threads running can deadlock.
    if (!test::backendWorksInChild(GetParam())) GTEST_SKIP() << "backend not available";
    GradeOptions o;
    o.backend = backendName(GetParam());
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/solutions", o);
    EXPECT_EQ(r.score(), r.maxScore()) << failures(r);
    EXPECT_GT(r.maxScore(), 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, SolutionGrade, ::testing::Values(Backend::OSMesa, Backend::EGL),
                         test::backendParamName);

TEST(SolutionGrade, EarnsFullMarksWith128BitVectors) {
    // Stands in for a CPU without AVX2: llvmpipe then compiles 4-wide code.
    setenv("LP_NATIVE_VECTOR_WIDTH", "128", 1);
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/solutions", GradeOptions{});
    unsetenv("LP_NATIVE_VECTOR_WIDTH");
    EXPECT_NE(r.renderer.find("128 bits"), std::string::npos) << r.renderer;
    EXPECT_EQ(r.score(), r.maxScore()) << failures(r);
}

TEST(StubGrade, EveryTestRunsAndScoresLowWithoutCrashing) {
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/labs", GradeOptions{});
    ASSERT_FALSE(r.tests.empty());
    for (const auto& t : r.tests) {
        EXPECT_TRUE(t.verdict == Verdict::Pass || t.verdict == Verdict::Fail) << t.id << ": " << t.output;
        EXPECT_FALSE(t.output.empty()) << t.id;
    }
    EXPECT_LT(r.score(), 0.2 * r.maxScore());
    // Image tests of unfinished work say so.
    bool placeholderHint = false;
    for (const auto& t : r.tests) placeholderHint |= t.output.find("TODO placeholder") != std::string::npos;
    EXPECT_TRUE(placeholderHint);
}

}  // namespace
}  // namespace texmap
