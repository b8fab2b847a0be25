#include "autograder/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace texmap {
namespace {

// A white triangle on black, with its edge at column `edge` in row y.
Image triangle(int shift) {
    Image image(32, 32, 4, true);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            float v = x < y + shift ? 1.0f : 0.0f, p[4] = {v, v, v, 1};
            image.set(x, y, p);
        }
    return image;
}

// Each pixel's channels times `gain`'s.
Image times(Image image, const float gain[4]) {
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] *= gain[i % 4];
    return image;
}

TEST(Compare, IdenticalImagesPass) {
    ImageComparison c = compareImages(triangle(0), triangle(0), 0.02);
    EXPECT_EQ(c.failed, 0);
    EXPECT_TRUE(passes(c, 0, 0.1));
}

// A float render may go over 1 (a highlight on a picture); shown, and in an
// 8-bit golden, it is 1. Infinity is not clamped: it is counted.
TEST(Compare, ValuesOverOneAreWhiteAndInfinityIsCounted) {
    const float gain[4] = {1.8f, 1.8f, 1.8f, 1.0f};
    Image bright = times(triangle(0), gain);
    ImageComparison c = compareImages(bright, triangle(0), 0.02);
    EXPECT_EQ(c.failed, 0);
    EXPECT_EQ(c.maxError, 0);
    const float inf[4] = {INFINITY, 0, 0, 1};
    bright.set(3, 20, inf);
    c = compareImages(bright, triangle(0), 0.02);
    EXPECT_EQ(c.nonFinite, 1);
    EXPECT_FALSE(passes(c, 0.5, 1.01));
}

TEST(Compare, AOnePixelEdgeShiftIsNotAnError) {
    ImageComparison c = compareImages(triangle(1), triangle(0), 0.02);
    EXPECT_GT(c.maxError, 0.9) << "the plain difference sees the shift";
    EXPECT_EQ(c.failed, 0) << "the neighbourhood forgives it";
    EXPECT_TRUE(passes(c, 0, 0.1));
}

TEST(Compare, ATwoPixelShiftAndAWrongColourFail) {
    EXPECT_FALSE(passes(compareImages(triangle(3), triangle(0), 0.02), 0.5, 1.01));
    const float tint[4] = {1.0f, 0.9f, 1.0f, 1.0f};
    Image tinted = times(triangle(0), tint);
    ImageComparison c = compareImages(tinted, triangle(0), 0.02);
    EXPECT_NEAR(c.maxNeighbourhoodError, 0.1, 1e-6);
    EXPECT_FALSE(passes(c, 0.5, 1.01));
}

TEST(Compare, NaNPixelsAlwaysFail) {
    Image bad = triangle(0);
    float nan[4] = {NAN, 0, 0, 1};
    bad.set(30, 2, nan);
    ImageComparison c = compareImages(bad, triangle(0), 0.02);
    EXPECT_EQ(c.nonFinite, 1);
    EXPECT_FALSE(passes(c, 100, 1e9));
}

TEST(Compare, AnEnvelopeAcceptsEveryValueBetweenItsBoundsAndNoMore) {
    // The golden as an interval: grey 0.4 to 0.6 everywhere.
    auto flat = [](float v) {
        Image image(8, 8, 4, true);
        for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = i % 4 == 3 ? 1 : v;
        return image;
    };
    Image low = flat(0.4f), high = flat(0.6f);
    for (float inside : {0.4f, 0.5f, 0.6f}) {
        EXPECT_EQ(compareImages(flat(inside), low, high, 0.02).maxNeighbourhoodError, 0) << inside;
    }
    ImageComparison above = compareImages(flat(0.65f), low, high, 0.02);
    EXPECT_NEAR(above.maxNeighbourhoodError, 0.05, 1e-6) << "the distance to the nearer bound";
    EXPECT_EQ(above.failed, 64);
    EXPECT_NEAR(compareImages(flat(0.3f), low, high, 0.02).maxNeighbourhoodError, 0.1, 1e-6);
    EXPECT_NEAR(compareImages(flat(0.3f), high, low, 0.02).maxNeighbourhoodError, 0.1, 1e-6) << "bounds in any order";
}

// A grey file (one channel) is grey in R, G and B, as a texture upload reads
// it: equal to the RGBA image of the same grey, and not to a red one.
TEST(Compare, AGreyImageIsComparedAsGreyRGB) {
    Image grey(8, 8, 1, false), rgba(8, 8, 4, false), red(8, 8, 4, false);
    const float g[1] = {0.4f}, same[4] = {0.4f, 0.4f, 0.4f, 1}, onlyRed[4] = {0.4f, 0, 0, 1};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) grey.set(x, y, g), rgba.set(x, y, same), red.set(x, y, onlyRed);
    EXPECT_EQ(compareImages(grey, rgba, 0.0).maxError, 0);
    EXPECT_NEAR(compareImages(grey, red, 0.0).maxError, 0.4, 1e-6);
}

TEST(Compare, SizeMismatchFails) {
    Image small(16, 32, 4, true);
    ImageComparison c = compareImages(small, triangle(0), 0.02);
    EXPECT_TRUE(c.sizeMismatch);
    EXPECT_FALSE(passes(c, 100, 1e9));
}

// A picture of `kind` with noise: the candidates a failed picture is matched with.
Image picture(int kind, std::mt19937& random, float noise, float shift = 0) {
    std::uniform_real_distribution<float> jitter(-noise, noise);
    Image image(40, 30, 4, true);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            float v = kind == 0   ? float(x) / 40
                      : kind == 1 ? float(y) / 30
                      : kind == 2 ? float((x / 5 + y / 5) % 2)
                                  : 0.5f;
            float p[4] = {v + shift + jitter(random), v * 0.5f + shift + jitter(random), 1 - v - shift + jitter(random),
                          1};
            image.set(x, y, p);
        }
    return image;
}

// What comparing each candidate in full picks: the first that passes with
// the smallest mean error below `meanToBeat`; -1 for none.
std::pair<int, double> fullPick(const Image& yours, const std::vector<Image>& candidates, double meanToBeat) {
    int pick = -1;
    double best = meanToBeat;
    for (size_t k = 0; k < candidates.size(); ++k) {
        ImageComparison c = compareImages(yours, candidates[k], 0.02);
        if (passes(c, 5, 0.2) && c.meanError < best) pick = int(k), best = c.meanError;
    }
    return {pick, best};
}

// The matcher picks what comparing each candidate in full picks, and its
// block bound, from means rounded as texmap goldens records them, never rules
// out a candidate that would have won: not even with the mean to beat just
// above the winner's own.
TEST(MistakeMatcher, PicksWhatTheFullComparisonPicksAndItsBoundIsSafe) {
    std::mt19937 random(7);
    int ruledOut = 0, cases = 0, matched = 0;
    for (int trial = 0; trial < 40; ++trial) {
        Image yours = picture(trial % 4, random, 0.004f);
        std::vector<Image> candidates;
        // Every third trial has no candidate of its own kind: none may win.
        for (int k = 0; k < 8; ++k) {
            int kind = trial % 3 ? k % 4 : (trial % 4 + 1 + k % 3) % 4;
            // A uniform shift: a mean error the bound sees almost whole.
            candidates.push_back(picture(kind, random, k < 4 ? 0.004f : 0.03f, k < 4 ? 0.01f : 0));
        }
        candidates.push_back(candidates[size_t(trial % 4)]);  // a tie: the first keeps it
        auto [expected, winnersMean] = fullPick(yours, candidates, 0.012 + 0.01 * (trial % 5));
        std::vector<double> tight = {0.012 + 0.01 * (trial % 5)};
        if (expected >= 0) tight.push_back(winnersMean * (1 + 1e-9)), matched++;
        for (double meanToBeat : tight) {
            MistakeMatcher matcher(yours, 0.02, 5, 0.2, meanToBeat), unbounded(yours, 0.02, 5, 0.2, meanToBeat);
            int picked = -1, pickedUnbounded = -1;
            for (size_t k = 0; k < candidates.size(); ++k, ++cases) {
                std::vector<double> means = blockMeans(candidates[k]);
                for (double& v : means) v = std::round(v * 1e6) / 1e6;  // as goldens.cpp records them
                bool may = matcher.mayBeCloser(means);
                ruledOut += !may;
                if (may && matcher.closer(candidates[k])) picked = int(k);
                if (unbounded.closer(candidates[k])) pickedUnbounded = int(k);
            }
            EXPECT_EQ(picked, expected) << "trial " << trial << ", mean to beat " << meanToBeat;
            EXPECT_EQ(pickedUnbounded, expected) << "trial " << trial << ", mean to beat " << meanToBeat;
            if (expected >= 0) {
                EXPECT_DOUBLE_EQ(matcher.best(), winnersMean);
            }
        }
    }
    EXPECT_GE(matched, 10) << "too few trials where a candidate wins";
    EXPECT_LE(matched, 30) << "too few trials where none does";
    EXPECT_GT(ruledOut, cases / 2) << "the bound rules out too little to be worth reading";
}

// A uniform shift makes the bound nearly the mean error itself: it must stay
// below it, by no more than the recorded means' rounding.
TEST(MistakeMatcher, TheBoundIsTightOnAUniformShiftAndStaysBelowTheMean) {
    std::mt19937 random(3);
    for (int kind = 0; kind < 4; ++kind) {
        Image yours = picture(kind, random, 0), shifted = picture(kind, random, 0, 0.01f);
        double mean = compareImages(yours, shifted, 0.02).meanError;
        std::vector<double> means = blockMeans(shifted);
        for (double& v : means) v = std::round(v * 1e6) / 1e6;
        EXPECT_TRUE(MistakeMatcher(yours, 0.02, 5, 0.2, mean * (1 + 1e-9)).mayBeCloser(means)) << kind;
        EXPECT_FALSE(MistakeMatcher(yours, 0.02, 5, 0.2, mean * 0.99).mayBeCloser(means)) << kind << ": too loose";
    }
}

TEST(MistakeMatcher, APictureWithNaNNeverMatches) {
    Image yours = triangle(0), candidate = triangle(0);
    yours.pixels[5] = NAN;
    MistakeMatcher matcher(yours, 0.02, 100, 1e9, 1.0);
    EXPECT_TRUE(matcher.mayBeCloser(blockMeans(candidate)));
    EXPECT_FALSE(matcher.closer(candidate));
}

}  // namespace
}  // namespace texmap
