#include "compare.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace texmap
