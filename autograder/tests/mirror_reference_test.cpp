// Lab 3's solution against an independent double-precision reference: every
// scene at every step, pixel by pixel, from the rasterizer's own surface
// points and normals (reference/mirror_reference.h). The table it prints is
// the one docs/labs/03-mirror.md and the instructor guide quote.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "autograder/reference/mirror_reference.h"
#include "framework/context.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

TEST(MirrorReference, TheSolutionMatchesTheDoubleReferenceOnEveryPixel) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    const Lab& lab = findLab("03-mirror");
    ProgramCache solution(lab.programFiles(shaderDir(lab, true, "")));
    std::vector<std::string> scenes;
    for (const auto& e : fs::directory_iterator(lab.folder() + "/scenes")) scenes.push_back(e.path().string());
    std::sort(scenes.begin(), scenes.end());
    long pixels = 0, masked = 0;
    int worst = 0, worstDifference = 0;
    std::printf("%-18s %4s %8s %7s %6s\n", "scene", "step", "pixels", "masked", "worst");
    for (const std::string& path : scenes) {
        Scene scene = loadScene(path);
        for (int step = 1; step <= lab.lastStep(); ++step) {
            ShadingCheck c = checkMirrorShading(scene, lab, solution, step);
            std::printf("%-18s %4d %8ld %7ld %6d\n", fs::path(path).stem().c_str(), step, c.pixels, c.masked,
                        c.worstSteps);
            EXPECT_EQ(c.nonFinite, 0) << path << " step " << step;
            // Step 9 is rendered at gain 1 here: each side within
            // one step once rounded is within 1.5 before, so their difference
            // is within 3 (measured: 2).
            EXPECT_LE(c.worstSteps, step == 9 ? 3 : 1)
                << path << " step " << step << ": " << c.overOne << " pixels over one step";
            EXPECT_LE(c.masked, c.pixels / 100 + 8) << path << " step " << step << ": too many pixels masked";
            pixels += c.pixels, masked += c.masked;
            (step == 9 ? worstDifference : worst) = std::max(step == 9 ? worstDifference : worst, c.worstSteps);
        }
    }
    std::printf(
        "all: %ld pixels compared, %ld masked (%.3f%%); largest error %d step(s) at steps 1 to 8, %d in "
        "step 9's difference (rendered at gain 1)\n",
        pixels, masked, 100.0 * double(masked) / double(std::max(pixels + masked, 1L)), worst, worstDifference);
    EXPECT_GT(pixels, 100000);
}

}  // namespace
}  // namespace texmap
