// Lab 4's solution against an independent double-precision reference: every
// scene at every step, pixel by pixel, from the rasterizer's own surface
// points and normals (reference/diamond_reference.h). The table it prints is
// the one docs/labs/04-diamond.md and the instructor guide quote.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "autograder/reference/diamond_reference.h"
#include "framework/context.h"
#include "framework/format.h"
#include "framework/renderer.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

// The numbers section 9 of the handout states about Peter's formula,
// recomputed: its table (the formula's column to 4 decimals, within 0.001
// of the handbooks'), and the lab's three wavelengths with their critical
// angles. A handout edit that changes one, or a formula that drifts, fails.
TEST(HandoutNumbers, PetersFormulaAndTheLabsWavelengthsAsTheHandoutStatesThem) {
    std::ifstream in(std::string(TEXMAP_SOURCE_DIR) + "/docs/labs/04-diamond.md");
    std::string line, text;
    const std::regex row(R"(^\| ([BCDFG]) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \|$)");
    int rows = 0;
    while (std::getline(in, line)) {
        text += line + " ";
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        double lambda = std::stod(m[2]), formula = std::stod(m[3]), handbook = std::stod(m[4]);
        EXPECT_NEAR(peterIndex(lambda), formula, 5e-5) << "line " << m[1];
        EXPECT_NEAR(formula, handbook, 1e-3 + 1e-9) << "line " << m[1] << ": the handout says they agree within 0.001";
        ++rows;
    }
    EXPECT_EQ(rows, 5) << "the table of Fraunhofer's lines";
    const char* sentence = "2.4105, 2.4230 and 2.4454 (critical angles 24.5°, 24.4° and 24.1°)";
    ASSERT_NE(text.find(sentence), std::string::npos) << "the lab's wavelengths, as the handout states them";
    const double lambdas[3] = {0.650, 0.550, 0.450}, indices[3] = {2.4105, 2.4230, 2.4454},
                 angles[3] = {24.5, 24.4, 24.1};
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(peterIndex(lambdas[k]), indices[k], 5e-5);
        EXPECT_NEAR(std::asin(1 / peterIndex(lambdas[k])) * 180 / M_PI, angles[k], 0.05);
    }
}

std::string handout(const char* lab) {
    std::ifstream in(std::string(TEXMAP_SOURCE_DIR) + "/docs/labs/" + lab + ".md");
    std::string line, text;
    while (std::getline(in, line)) text += line + " ";
    return text;
}

// What section 8 of the handout says of schlick-exact-bubble (step 6 on
// the bubble: index 0.75, gain 8), recomputed from the two shares at every
// thousandth of a degree up to the critical angle: each number is formatted
// as the handout prints it and must appear there.
TEST(HandoutNumbers, TheBubblesGreyRingAsTheHandoutStatesIt) {
    const double ratio = 1 / 0.75, gain = 8, critical = std::asin(0.75) * 180 / M_PI;
    auto grey = [&](double degrees, bool incident) {
        double c = std::cos(degrees * M_PI / 180), r0 = std::pow((1 - ratio) / (1 + ratio), 2);
        double approx = incident ? r0 + (1 - r0) * std::pow(1 - c, 5) : schlickShare(c, ratio);
        return std::min(std::fabs(approx - exactShare(c, ratio)) * gain, 1.0);
    };
    double passes = -1, brightest = 0, brightestAt = 0, crossing = -1, band = 0;
    double incidentLow = 1, incidentHigh = 0, incidentPasses = -1, white = -1;
    double r0 = std::pow((1 - ratio) / (1 + ratio), 2);
    for (double t = 0; t < critical; t += 0.001) {
        double c = std::cos(t * M_PI / 180), g = grey(t, false), gi = grey(t, true);
        double below = schlickShare(c, ratio) - exactShare(c, ratio);
        double next = schlickShare(std::cos((t + 0.001) * M_PI / 180), ratio) -
                      exactShare(std::cos((t + 0.001) * M_PI / 180), ratio);
        if (passes < 0 && g > 0.1) passes = t;
        if (g > brightest) brightest = g, brightestAt = t;
        if (crossing < 0 && t > 30 && below < 0 && next >= 0) crossing = t;
        if (crossing < 0) band = std::max(band, g);
        double incident = r0 + (1 - r0) * std::pow(1 - c, 5);
        incidentLow = std::min(incidentLow, incident), incidentHigh = std::max(incidentHigh, incident);
        if (incidentPasses < 0 && gi > 0.1) incidentPasses = t;
        if (white < 0 && gi >= 1) white = t;
    }
    double at48 = std::cos(48 * M_PI / 180);
    std::string text = handout("04-diamond");
    for (const std::string& claim :
         {format("asin(0.75) = %.1f°", critical),
          format("(%.2f against %.2f at 48°)", schlickShare(at48, ratio), exactShare(at48, ratio)),
          format("passes 0.1 at %.1f° and is brightest, %.2f, at %.1f°", passes, brightest, brightestAt),
          format("grey %.2f at most, and a dark line at %.1f°", band, crossing),
          format("between %.3f and %.3f all the way to the critical angle", incidentLow, incidentHigh),
          format("pass 0.1 at %.0f° and be white from %.0f° on", incidentPasses, white)})
        EXPECT_NE(text.find(claim), std::string::npos) << "docs/labs/04-diamond.md should say: " << claim;
}

// Step 1's blue at the rim of `refract`, as the lab 4 handout states it: at
// the outline itself (in double: v grazes the sphere there, so
// v' = -ratio v - sqrt(1 - ratio^2) n, blue its z mapped to [0, 1]), for an
// eye at infinity, and in the outermost pixels of the solution's image.
TEST(HandoutNumbers, TheRimsBlueAtStepOneAsTheHandoutStatesIt) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    const Lab& lab = findLab("04-diamond");
    Scene scene = loadScene(lab.scenePath("refract"));
    ASSERT_EQ(scene.objects.size(), 1u);
    ASSERT_EQ(scene.objects[0].model2world, glm::mat4(1)) << "the sphere at the origin, as below";
    const double ratio = 1 / 2.4;
    glm::dvec3 eye(scene.camera.eye);
    auto rimBlue = [&](glm::dvec3 across) {  // the outline point on eye's side of `across`
        double a = 1 / glm::length(eye);
        glm::dvec3 e = eye * a, side = glm::normalize(across - glm::dot(across, e) * e);
        glm::dvec3 n = a * e + std::sqrt(1 - a * a) * side, v = glm::normalize(eye - n);
        return 0.5 + 0.5 * (-ratio * v - std::sqrt(1 - ratio * ratio) * n).z;
    };
    double bottom = rimBlue({0, -1, 0}), top = rimBlue({0, 1, 0}), side = rimBlue({1, 0, 0});
    EXPECT_NEAR(rimBlue({-1, 0, 0}), side, 1e-12);
    double far = 0.5 - 0.5 * ratio;  // v = (0, 0, 1) all round the rim
    // The outermost covered pixels of the image, down the middle and across it.
    auto context = createHeadless();
    ProgramCache solution(lab.programFiles(shaderDir(lab, true, "")));
    Image image = renderScene(scene, lab, solution, 1);
    auto covered = [&](int x, int y) {
        float p[4];
        image.get(x, y, p, 4);
        return std::fabs(p[0] - scene.background.r) + std::fabs(p[1] - scene.background.g) +
                   std::fabs(p[2] - scene.background.b) >
               0.02;  // the background after 8-bit rounding stays within that
    };
    auto blueAt = [&](int x, int y) {
        float p[4];
        image.get(x, y, p, 4);
        return double(p[2]);
    };
    const int w = image.width, h = image.height, cx = w / 2, cy = h / 2;
    int yTop = 0, yBottom = h - 1, xLeft = 0, xRight = w - 1;
    while (yTop < h && !covered(cx, yTop)) ++yTop;
    while (yBottom >= 0 && !covered(cx, yBottom)) --yBottom;
    while (xLeft < w && !covered(xLeft, cy)) ++xLeft;
    while (xRight >= 0 && !covered(xRight, cy)) --xRight;
    ASSERT_LT(yTop, yBottom);  // row 0 is the top
    std::string text = handout("04-diamond");
    for (const std::string& claim :
         {format("At the outline it is %.2f at the bottom, %.2f at the sides and %.2f at the top", bottom, side, top),
          format("would give %.2f everywhere", far),
          format("(%.2f at the bottom and %.2f at the top of the middle column, %.2f at both ends of the middle row)",
                 blueAt(cx, yBottom), blueAt(cx, yTop), blueAt(xLeft, cy))})
        EXPECT_NE(text.find(claim), std::string::npos) << "docs/labs/04-diamond.md should say: " << claim;
    EXPECT_NEAR(blueAt(xRight, cy), blueAt(xLeft, cy), 0.005) << "both ends of the middle row, to 2 decimals";
}

TEST(DiamondReference, TheSolutionMatchesTheDoubleReferenceOnEveryPixel) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    const Lab& lab = findLab("04-diamond");
    ProgramCache solution(lab.programFiles(shaderDir(lab, true, "")));
    std::vector<std::string> scenes;
    for (const auto& e : fs::directory_iterator(lab.folder() + "/scenes")) scenes.push_back(e.path().string());
    std::sort(scenes.begin(), scenes.end());
    long pixels = 0, masked = 0;
    int worst = 0, worstDifference = 0, schlickVsExact = 0;
    std::map<std::string, int> stepFive;  // Schlick against exact, per scene at step 5
    std::printf("%-22s %4s %8s %7s %6s %8s\n", "scene", "step", "pixels", "masked", "worst", "exact");
    for (const std::string& path : scenes) {
        Scene scene = loadScene(path);
        for (int step = 1; step <= lab.lastStep(); ++step) {
            StoneCheck c = checkDiamondShading(scene, lab, solution, step);
            std::printf("%-22s %4d %8ld %7ld %6d %8d\n", fs::path(path).stem().c_str(), step, c.pixels, c.masked,
                        c.worstSteps, c.schlickVsExactSteps);
            EXPECT_EQ(c.nonFinite, 0) << path << " step " << step;
            // Step 6 is rendered at gain 1: two values each within rounding,
            // their difference within 2.
            EXPECT_LE(c.worstSteps, step == 6 ? 2 : 1)
                << path << " step " << step << ": " << c.overOne << " pixels over one step";
            EXPECT_LE(c.masked, c.pixels / 50 + 8) << path << " step " << step << ": too many pixels masked";
            pixels += c.pixels, masked += c.masked;
            (step == 6 ? worstDifference : worst) = std::max(step == 6 ? worstDifference : worst, c.worstSteps);
            schlickVsExact = std::max(schlickVsExact, c.schlickVsExactSteps);
            if (step == 5) stepFive[fs::path(path).stem().string()] = c.schlickVsExactSteps;
        }
    }
    std::printf(
        "all: %ld pixels compared, %ld masked (%.3f%%); largest error %d step(s), %d in step 6's difference "
        "(rendered at gain 1); Schlick against the exact equations on the images: up to %d steps\n",
        pixels, masked, 100.0 * double(masked) / double(std::max(pixels + masked, 1L)), worst, worstDifference,
        schlickVsExact);
    EXPECT_GT(pixels, 100000);
    // The handout's table of Schlick against the exact equations quotes these.
    std::string text = handout("04-diamond");
    for (const std::string& claim : {format("| index 4 (`index-huge`) | %d steps |", stepFive["index-huge"]),
                                     format("| the bubble, index 0.75 | %d steps,", stepFive["bubble"]),
                                     format("| index 1 (`index-one` at step 5) | %d steps:", stepFive["index-one"])})
        EXPECT_NE(text.find(claim), std::string::npos) << "docs/labs/04-diamond.md should say: " << claim;
}

}  // namespace
}  // namespace texmap
