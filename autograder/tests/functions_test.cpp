// The solution's functions against the double-precision references, and the
// solution's samplers against llvmpipe's own, on the same input grids.
#include "autograder/functions.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "autograder/plan.h"
#include "autograder/probe.h"
#include "framework/context.h"
#include "framework/procedural.h"
#include "framework/texture.h"

namespace texmap {
namespace {

TEST(Functions, EverySolutionFunctionAgreesWithTheReference) {
    auto context = createHeadless();
    int suites = 0;
    for (const TestPlan& plan : loadPlans(TEXMAP_SOURCE_DIR)) {
        const Lab& lab = findLab(plan.lab);
        for (const TestSpec& t : plan.tests) {
            if (t.kind != "function") continue;
            const FunctionSuite* suite = findFunctionSuite(lab.id, t.name);
            ASSERT_NE(suite, nullptr) << t.name;
            auto cases = suite->cases();
            EXPECT_EQ(checkCaseShapes(*suite, cases), "");
            Program probe = compileProbe(lab, *suite, shaderDir(lab, true, ""));
            FunctionCheck check = checkOutputs(*suite, cases, runProbe(*suite, probe, cases), t.tolerance);
            std::printf("%-11s %-24s %6ld cases, largest error %.3g (allowed %.3g + rounding per case)\n",
                        lab.id.c_str(), t.name.c_str(), check.total, check.maxError, t.tolerance);
            EXPECT_EQ(check.wrong, 0) << lab.id << " " << t.name << ": first wrong "
                                      << cases[size_t(std::max(0L, check.firstWrong()))].call;
            suites++;
        }
    }
    EXPECT_GE(suites, 9);
}

// llvmpipe's NEAREST and LINEAR at level 0 against the solution's samplers,
// for each wrap mode, on float texel-code textures. The bounds are what
// llvmpipe (Mesa 22.3) measures here: it filters float textures with float
// weights, so even LINEAR agrees to rounding.
// The hardware's own sampler under the student function's signature.
const char* kHardware = R"(vec4 hardwareSample(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border) {
    return textureLod(t, uv, float(level));
}
)";

void compareWithHardware(const char* function, GLenum filter, double bound) {
    auto context = createHeadless();
    const Lab& lab = findLab("01-filters");
    const FunctionSuite& student = *findFunctionSuite("01-filters", function);
    FunctionSuite hardware = student;
    hardware.parsed = parseSignature("vec4 hardwareSample(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border)");
    hardware.function.clear();
    double worst = 0;
    int skipped = 0;
    for (int mode : {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER}) {
        std::vector<FunctionCase> cases;
        const int sizes[3][2] = {{8, 8}, {7, 5}, {1, 1}};
        for (const FunctionCase& c : student.cases()) {
            // inputs: texture, uv, level, wrap, border
            double u = c.in[1].v[0], v = c.in[1].v[1];
            if (c.in[2].v[0] != 0 || int(c.in[3].v[0]) != mode || int(c.in[3].v[1]) != mode || std::fabs(u) >= 100 ||
                std::fabs(v) >= 100)
                continue;
            // On an exact texel edge under MIRRORED_REPEAT the GL 3.3 rule
            // (mirror the float coordinate, then floor: llvmpipe) and the GL
            // 4.6 rule (floor, then mirror the index: the lab) pick
            // neighbouring texels. Both are GL; compare everything else.
            const int* size = sizes[int(c.in[0].v[0])];
            double a = u * size[0], b = v * size[1];
            if (mode == GL_MIRRORED_REPEAT && (a == std::floor(a) || b == std::floor(b))) {
                skipped++;
                continue;
            }
            cases.push_back(c);
        }
        ASSERT_FALSE(cases.empty());
        hardware.bind = [&](Program& probe) {
            std::shared_ptr<void> keep = student.bind(probe);
            for (int unit = 0; unit < 3; ++unit) {
                glBindSampler(GLuint(unit), 0);  // the texture's own state below, not the probe's sampler object
                glActiveTexture(GLenum(GL_TEXTURE0 + unit));
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, mode);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, mode);
                const float border[4] = {0.25f, 0.5f, 0.75f, 0.5f};
                glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
            }
            glActiveTexture(GL_TEXTURE0);
            return keep;
        };
        Program mine = compileProbe(lab, student, shaderDir(lab, true, ""));
        Program theirs =
            compileProbe(lab, hardware, shaderDir(lab, true, ""), {{"the test's hardware sampler", kHardware}});
        auto a = runProbe(student, mine, cases);
        auto b = runProbe(hardware, theirs, cases);
        for (size_t i = 0; i < cases.size(); ++i)
            for (size_t c = 0; c < 4; ++c) {
                double d = std::fabs(a[i][c] - b[i][c]);
                if (d > bound && d > worst)
                    std::printf("  %s: solution %s, hardware %s\n", cases[i].call.c_str(),
                                student.showOutputs(a[i]).c_str(), student.showOutputs(b[i]).c_str());
                worst = std::max(worst, d);
            }
    }
    std::printf("%s vs hardware %s: largest difference %.3g (bound %.3g); %d mirrored edge cases left out\n", function,
                filter == GL_NEAREST ? "GL_NEAREST" : "GL_LINEAR", worst, bound, skipped);
    EXPECT_LE(worst, bound);
}

TEST(Functions, SolutionNearestMatchesTheHardwareExactly) {
    compareWithHardware("sampleNearest", GL_NEAREST, 1e-6);
}
TEST(Functions, SolutionBilinearMatchesTheHardwareWithinItsWeightPrecision) {
    compareWithHardware("sampleBilinear", GL_LINEAR, 1e-5);
}

}  // namespace
}  // namespace texmap
