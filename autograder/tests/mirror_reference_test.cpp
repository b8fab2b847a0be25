// Lab 3's solution against an independent double-precision reference: every
// scene at every step, pixel by pixel, from the rasterizer's own surface
// points and normals (reference/mirror_reference.h). The table it prints is
// the one docs/labs/03-mirror.md and the instructor guide quote.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "autograder/reference/mirror_reference.h"
#include "framework/context.h"
#include "framework/format.h"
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
    // Section 10 of the lab 3 handout quotes this run.
    std::ifstream in(std::string(TEXMAP_SOURCE_DIR) + "/docs/labs/03-mirror.md");
    std::string line, text;
    while (std::getline(in, line)) text += line + " ";
    auto grouped = [](long n) {  // 3144915 as 3,144,915
        std::string digits = std::to_string(n), out;
        for (size_t i = 0; i < digits.size(); ++i)
            out += (i && (digits.size() - i) % 3 == 0 ? "," : "") + digits.substr(i, 1);
        return out;
    };
    long all = pixels + masked, oneIn = masked ? std::lround(double(all) / double(masked) / 1000) * 1000 : 0;
    std::string claim = format(
        "%s pixels compared over %zu scenes x 9 steps, %ld masked (%.4f%%, about one pixel in %s",
        grouped(pixels).c_str(), scenes.size(), masked, 100.0 * double(masked) / double(all), grouped(oneIn).c_str());
    EXPECT_NE(text.find(claim), std::string::npos) << "docs/labs/03-mirror.md should say: " << claim;
    EXPECT_NE(text.find(format("largest error %d step of 8 bits at steps 1 to 8", worst)), std::string::npos);
}

}  // namespace
}  // namespace texmap
