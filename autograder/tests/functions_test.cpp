// The solution's functions against the double-precision references, and the
// solution's samplers against llvmpipe's own, on the same input grids.
#include "functions.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "context.h"
#include "plan.h"
#include "procedural.h"
#include "renderer.h"
#include "texture.h"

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
            Program probe = compileProbe(lab, *suite, shaderDir(lab, true, ""));
            FunctionCheck check = checkOutputs(*suite, cases, runProbe(*suite, probe, cases), t.tolerance);
            std::printf("%-11s %-24s %6ld cases, largest error %.3g (allowed %.3g + rounding per case)\n",
                        lab.id.c_str(), t.name.c_str(), check.total, check.maxError, t.tolerance);
            EXPECT_EQ(check.wrong, 0) << lab.id << " " << t.name << ": first wrong " << cases[size_t(std::max(0L, check.firstWrong))].call;
            suites++;
        }
    }
    EXPECT_GE(suites, 9);
}

// llvmpipe's NEAREST and LINEAR at level 0 against the solution's samplers,
// for each wrap mode, on float texel-code textures. The bounds are what
// llvmpipe (Mesa 22.3) measures here: it filters float textures with float
// weights, so even LINEAR agrees to rounding.
void compareWithHardware(const char* function, GLenum filter, double bound) {
    auto context = createHeadless();
    const Lab& lab = findLab("01-filters");
    const FunctionSuite& student = *findFunctionSuite("01-filters", function);
    double worst = 0;
    int skipped = 0;
    for (int mode : {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER}) {
        std::vector<FunctionCase> cases;
        const int sizes[3][2] = {{8, 8}, {7, 5}, {1, 1}};
        for (const FunctionCase& c : student.cases()) {
            if (c.in0.z != 0 || int(c.in1.x) != mode || int(c.in1.y) != mode || std::fabs(c.in0.x) >= 100 ||
                std::fabs(c.in0.y) >= 100)
                continue;
            // On an exact texel edge under MIRRORED_REPEAT the GL 3.3 rule
            // (mirror the float coordinate, then floor: llvmpipe) and the GL
            // 4.6 rule (floor, then mirror the index: the lab) pick
            // neighbouring texels. Both are GL; compare everything else.
            const int* size = sizes[int(c.in1.z)];
            double u = double(c.in0.x) * size[0], v = double(c.in0.y) * size[1];
            if (mode == GL_MIRRORED_REPEAT && (u == std::floor(u) || v == std::floor(v))) {
                skipped++;
                continue;
            }
            cases.push_back(c);
        }
        ASSERT_FALSE(cases.empty());
        FunctionSuite hardware = student;
        hardware.name = "hardwareLinear";
        hardware.bind = [&](Program& probe) {
            std::shared_ptr<void> keep = student.bind(probe);
            for (int unit = 0; unit < 3; ++unit) {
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
        Program theirs = compileProbe(lab, hardware, shaderDir(lab, true, ""));
        auto a = runProbe(student, mine, cases);
        auto b = runProbe(hardware, theirs, cases);
        for (size_t i = 0; i < cases.size(); ++i)
            for (int c = 0; c < 4; ++c) {
                double d = std::fabs(a[i][c] - b[i][c]);
                if (d > bound && d > worst)
                    std::printf("  %s: solution %s, hardware %s\n", cases[i].call.c_str(),
                                showNumbers(glm::dvec4(a[i]), 4).c_str(), showNumbers(glm::dvec4(b[i]), 4).c_str());
                worst = std::max(worst, d);
            }
    }
    std::printf("%s vs hardware %s: largest difference %.3g (bound %.3g); %d mirrored edge cases left out\n",
                function, filter == GL_NEAREST ? "GL_NEAREST" : "GL_LINEAR", worst, bound, skipped);
    EXPECT_LE(worst, bound);
}

TEST(Functions, SolutionNearestMatchesTheHardwareExactly) { compareWithHardware("sampleNearest", GL_NEAREST, 1e-6); }
TEST(Functions, SolutionBilinearMatchesTheHardwareWithinItsWeightPrecision) {
    compareWithHardware("sampleBilinear", GL_LINEAR, 1e-5);
}

TEST(Renderer, CreatesOnlyWhatTheSceneNeeds) {
    auto context = createHeadless();
    const Lab& lab = findLab("01-filters");
    Program program = loadProgram(lab.programFiles(shaderDir(lab, true, "")));
    auto stats = [&](const char* scene) {
        RenderStats s;
        renderScene(loadScene(lab.folder() + "/scenes/" + scene + ".toml"), lab, program, 5, &s);
        return s;
    };
    RenderStats closeup = stats("closeup");
    EXPECT_EQ(closeup.textures, 1);
    EXPECT_EQ(closeup.mipChains, 0) << "a linear min filter needs no mip levels";
    EXPECT_EQ(closeup.meshes, 1);
    EXPECT_FALSE(closeup.depth) << "a flat square needs no depth buffer";
    EXPECT_EQ(stats("plane").mipChains, 1);
    EXPECT_EQ(stats("two-textures").textures, 2);
    const Lab& faces = findLab("02-faces");
    Program sphere = loadProgram(faces.programFiles(shaderDir(faces, true, "")));
    RenderStats s;
    renderScene(loadScene(faces.folder() + "/scenes/seam.toml"), faces, sphere, 4, &s);
    EXPECT_TRUE(s.depth);
}

}  // namespace
}  // namespace texmap
