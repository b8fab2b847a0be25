#include "compare.h"

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cmath>

namespace texmap {
namespace {

// A white triangle on black, with its edge at column `edge` in row y.
OIIO::ImageBuf triangle(int shift) {
    OIIO::ImageBuf image(OIIO::ImageSpec(32, 32, 4, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            float v = x < y + shift ? 1.0f : 0.0f, p[4] = {v, v, v, 1};
            image.setpixel(x, y, p);
        }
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
    OIIO::ImageBuf bright = triangle(0);
    const float gain[4] = {1.8f, 1.8f, 1.8f, 1.0f};
    OIIO::ImageBufAlgo::mul(bright, bright, OIIO::cspan<float>(gain));
    ImageComparison c = compareImages(bright, triangle(0), 0.02);
    EXPECT_EQ(c.failed, 0);
    EXPECT_EQ(c.maxError, 0);
    const float inf[4] = {INFINITY, 0, 0, 1};
    bright.setpixel(3, 20, inf);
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
    OIIO::ImageBuf tinted = triangle(0);
    const float tint[4] = {1.0f, 0.9f, 1.0f, 1.0f};  // a span: OIIO 2.2 takes no braced list here
    OIIO::ImageBufAlgo::mul(tinted, tinted, OIIO::cspan<float>(tint));
    ImageComparison c = compareImages(tinted, triangle(0), 0.02);
    EXPECT_NEAR(c.maxNeighbourhoodError, 0.1, 1e-6);
    EXPECT_FALSE(passes(c, 0.5, 1.01));
}

TEST(Compare, NaNPixelsAlwaysFail) {
    OIIO::ImageBuf bad = triangle(0);
    float nan[4] = {NAN, 0, 0, 1};
    bad.setpixel(30, 2, nan);
    ImageComparison c = compareImages(bad, triangle(0), 0.02);
    EXPECT_EQ(c.nonFinite, 1);
    EXPECT_FALSE(passes(c, 100, 1e9));
}

TEST(Compare, AnEnvelopeAcceptsEveryValueBetweenItsBoundsAndNoMore) {
    // The golden as an interval: grey 0.4 to 0.6 everywhere.
    auto flat = [](float v) {
        OIIO::ImageBuf image(OIIO::ImageSpec(8, 8, 4, OIIO::TypeDesc::FLOAT));
        const float p[4] = {v, v, v, 1};
        OIIO::ImageBufAlgo::fill(image, OIIO::cspan<float>(p));  // the pointer form is gone in OIIO 3.1
        return image;
    };
    OIIO::ImageBuf low = flat(0.4f), high = flat(0.6f);
    for (float inside : {0.4f, 0.5f, 0.6f}) {
        EXPECT_EQ(compareImages(flat(inside), low, high, 0.02).maxNeighbourhoodError, 0) << inside;
    }
    ImageComparison above = compareImages(flat(0.65f), low, high, 0.02);
    EXPECT_NEAR(above.maxNeighbourhoodError, 0.05, 1e-6) << "the distance to the nearer bound";
    EXPECT_EQ(above.failed, 64);
    EXPECT_NEAR(compareImages(flat(0.3f), low, high, 0.02).maxNeighbourhoodError, 0.1, 1e-6);
    EXPECT_NEAR(compareImages(flat(0.3f), high, low, 0.02).maxNeighbourhoodError, 0.1, 1e-6) << "bounds in any order";
}

TEST(Compare, SizeMismatchFails) {
    OIIO::ImageBuf small(OIIO::ImageSpec(16, 32, 4, OIIO::TypeDesc::FLOAT));
    ImageComparison c = compareImages(small, triangle(0), 0.02);
    EXPECT_TRUE(c.sizeMismatch);
    EXPECT_FALSE(passes(c, 100, 1e9));
}

}  // namespace
}  // namespace texmap
