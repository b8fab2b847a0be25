// Whole-submission grading: the solution earns full marks on every backend,
// with llvmpipe's narrower vector path and with LLVM's optimisations on; the
// shipped stubs grade without a crash and score low.
#include <gtest/gtest.h>

#include <cstdlib>

#include "autograder/grader.h"
#include "autograder/tests/grader_test_util.h"
#include "framework/image.h"

namespace texmap {
namespace {

std::string failures(const GradeResult& r) {
    std::string s;
    for (const auto& t : r.tests)
        if (t.verdict != Verdict::Pass) s += t.lab + " " + t.id + ": " + test::said(t) + "\n";
    return s;
}

class SolutionGrade : public ::testing::TestWithParam<Backend> {};

TEST_P(SolutionGrade, EarnsFullMarks) {
    // Never make a GL context in this process: the grader forks, and a fork
    // of a process with llvmpipe's threads running can deadlock. The hidden
    // window gets a private X server (another process, no GL here).
    if (GetParam() == Backend::Window) test::ensureDisplay();
    if (!test::backendWorksInChild(GetParam())) GTEST_SKIP() << "backend not available";
    GradeOptions o;
    o.backend = backendName(GetParam());
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/solutions", o);
    EXPECT_EQ(r.score(), r.maxScore()) << failures(r);
    EXPECT_GT(r.maxScore(), 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, SolutionGrade, ::testing::ValuesIn(allBackends()), test::backendParamName);

TEST(SolutionGrade, EarnsFullMarksWith128BitVectors) {
    // Stands in for a CPU without AVX2: llvmpipe then compiles 4-wide code.
    setenv("LP_NATIVE_VECTOR_WIDTH", "128", 1);
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/solutions", GradeOptions{});
    unsetenv("LP_NATIVE_VECTOR_WIDTH");
    EXPECT_NE(r.renderer.find("128 bits"), std::string::npos) << r.renderer;
    EXPECT_EQ(r.score(), r.maxScore()) << failures(r);
}

// The grader and `texmap goldens` compile with llvmpipe's quick code
// generator (preferQuickCompiles); a student's window compiles optimised
// code. An empty GALLIVM_PERF keeps every optimisation. The cache is off in
// both, so each process compiles its own code rather than reading any.
TEST(SolutionGrade, EarnsFullMarksWithLLVMsOptimisationsOn) {
    setenv("GALLIVM_PERF", "", 1);
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/solutions", GradeOptions{});
    unsetenv("GALLIVM_PERF");
    unsetenv("MESA_SHADER_CACHE_DISABLE");
    EXPECT_EQ(r.score(), r.maxScore()) << failures(r);
}

TEST(QuickCompiles, DrawTheSamePixelsAsOptimisedCode) {
    // One scene a lab, at the step it is graded at (lab 1's sampler, lab 2's
    // seam, lab 3's cube map, lab 4's whole diamond), in two processes: bit for bit.
    test::TempDir dir;
    for (const char* scene : {"01-filters plane", "02-faces seam", "03-mirror cube-map", "04-diamond diamond"}) {
        std::string render = std::string(" MESA_SHADER_CACHE_DISABLE=true ") + TEXMAP_BINARY + " render " + scene +
                             " --solution -o " + dir.path;
        ASSERT_EQ(test::run("GALLIVM_PERF=nopt" + render + "/quick.png"), 0) << scene;
        ASSERT_EQ(test::run("GALLIVM_PERF=" + render + "/optimised.png"), 0) << scene;
        Image quick = loadImage(dir.path + "/quick.png"), optimised = loadImage(dir.path + "/optimised.png");
        ASSERT_EQ(quick.pixels.size(), optimised.pixels.size()) << scene;
        EXPECT_TRUE(quick.pixels == optimised.pixels) << scene;
    }
}

TEST(SolutionGrade, ALodShiftReachesTheRenderedImages) {
    // --lod-shift moves lambda for the hardware and the lab's own sampler
    // alike; a whole level's shift must show in the images that minify.
    GradeOptions o;
    o.labs = {"01-filters"};
    o.lodShift = 1.0f;
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/solutions", o);
    bool planeFails = false;
    for (const auto& t : r.tests) {
        if (t.id == "image:plane") planeFails = t.verdict == Verdict::Fail;
        if (t.kind == "function") {
            EXPECT_EQ(t.verdict, Verdict::Pass) << t.id << " is no image: no shift there";
        }
    }
    EXPECT_TRUE(planeFails);
}

TEST(SolutionGrade, LambdaShiftedByFiveHundredthsChangesNoGrade) {
    // Another renderer's LOD rounding, played by shifting every lambda by
    // +-0.05: the goldens' LOD envelope (graded.h) must absorb it.
    for (float shift : {-0.05f, 0.05f}) {
        GradeOptions o;
        o.lodShift = shift;
        GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/solutions", o);
        EXPECT_EQ(r.score(), r.maxScore()) << "lambda shifted by " << shift << "\n" << failures(r);
    }
}

TEST(StubGrade, UntouchedStubsScoreNothingAndSaySo) {
    GradeResult r = gradeSubmission(std::string(TEXMAP_SOURCE_DIR) + "/labs", GradeOptions{});
    ASSERT_FALSE(r.tests.empty());
    for (const auto& t : r.tests) {
        EXPECT_EQ(t.verdict, Verdict::Fail) << t.id << ": " << test::said(t);
        EXPECT_NE(test::said(t).find("not written yet"), std::string::npos) << t.id << ": " << test::said(t);
    }
    EXPECT_EQ(r.score(), 0);
}

TEST(StubGrade, OneWrittenFunctionEarnsOnlyItsOwnTests) {
    test::TempDir dir;
    // wrapIndex written (the solution's), every other function still the stub.
    test::plantLab(dir.path, "01-filters", false, [](std::string& text) {
        std::string solution = test::readFile(std::string(TEXMAP_SOURCE_DIR) + "/solutions/01-filters/filters.glsl");
        auto body = [](const std::string& s) {
            size_t a = s.find("int wrapIndex(");
            return s.substr(a, s.find("\n}\n", a) + 3 - a);
        };
        std::string helper = solution.substr(solution.find("int floorMod("));
        helper = helper.substr(0, helper.find("\n}\n") + 3);
        text.replace(text.find(body(text)), body(text).size(), helper + "\n" + body(solution));
    });
    GradeOptions o;
    o.labs = {"01-filters"};
    GradeResult r = gradeSubmission(dir.path, o);
    for (const auto& t : r.tests) {
        if (t.id == "function:wrapIndex") {
            EXPECT_EQ(t.verdict, Verdict::Pass) << test::said(t);
        } else {
            EXPECT_EQ(t.score, 0) << t.id << ": " << test::said(t);
        }
    }
}

}  // namespace
}  // namespace texmap
