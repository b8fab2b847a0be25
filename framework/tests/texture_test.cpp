#include "framework/texture.h"

#include <gtest/gtest.h>

#include <random>

#include "framework/framebuffer.h"
#include "framework/procedural.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

Image randomImage(int w, int h, unsigned seed) {
    Image image(w, h, 4, false);
    std::mt19937 rng(seed);
    for (float& v : image.pixels) v = unorm8ToFloat(uint8_t(rng() % 256));
    return image;
}

// Renders `image` as a texture over a framebuffer of the same size.
Image drawOneToOne(const Image& image, ImageRows rows) {
    Sampler nearest;
    nearest.minFilter = nearest.magFilter = GL_NEAREST;
    Texture texture = createTexture(image, rows, nearest);
    Framebuffer target(image.width, image.height, ColorFormat::RGBA8, false);
    target.bind();
    Program blit = test::makeBlitProgram();
    blit.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    blit.set("tex1", 0);
    test::drawFullScreenSquare();
    return target.read();
}

class TextureBackendTest : public ::testing::TestWithParam<Backend> {};

TEST_P(TextureBackendTest, NearestOneToOneReadsBackExactlyTheSourcePixels) {
    auto context = test::contextOrSkip(GetParam());
    if (!context) GTEST_SKIP() << "backend not installed";
    // Odd, non-power-of-two size: catches row alignment and half-pixel slips.
    Image source = randomImage(37, 23, 7);
    Image result = drawOneToOne(source, ImageRows::AsStored);
    EXPECT_EQ(largestDifference(result, source), 0.0);
}

TEST_P(TextureBackendTest, RowsAsStoredAreUprightWithTheLectureTable) {
    auto context = test::contextOrSkip(GetParam());
    if (!context) GTEST_SKIP() << "backend not installed";
    // Asymmetric in both directions: red top-left texel, blue elsewhere on the top row.
    Image image(4, 2, 4, false);
    const float red[4] = {1, 0, 0, 1}, blue[4] = {0, 0, 1, 1}, green[4] = {0, 1, 0, 1};
    for (int x = 0; x < 4; ++x) image.set(x, 0, blue), image.set(x, 1, green);
    image.set(0, 0, red);
    float p[4];
    Image upright = drawOneToOne(image, ImageRows::AsStored);
    upright.get(0, 0, p, 4);
    EXPECT_EQ(p[0], 1.0f) << "image row 0 must be the top row on the screen";
    upright.get(1, 1, p, 4);
    EXPECT_EQ(p[1], 1.0f);
    Image flipped = drawOneToOne(image, ImageRows::FlipToGL);
    flipped.get(0, 1, p, 4);
    EXPECT_EQ(p[0], 1.0f) << "FlipToGL with the lecture's table shows the image upside down";
}

INSTANTIATE_TEST_SUITE_P(Backends, TextureBackendTest, ::testing::ValuesIn(allBackends()), test::backendParamName);

TEST(Texture, MipChainIsBuiltOnlyForMipmappedMinFilters) {
    auto context = createHeadless();
    Sampler linear;
    linear.minFilter = GL_LINEAR;
    Texture t = createTexture(makeCheckerboard(64, 32, 4), ImageRows::AsStored, linear);
    EXPECT_EQ(t.levels(), 1);
    GLint w = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 0) << "level 1 must not exist";
    Sampler trilinear;
    applySampler(t, trilinear);
    EXPECT_EQ(t.levels(), 7);  // 64x32 down to 1x1
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 6, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(Texture, GreyImagesBecomeGreyRGBAndFloatImagesStayFloat) {
    auto context = createHeadless();
    Image grey(2, 2, 1, false);
    const float g[1] = {0.4f};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) grey.set(x, y, g);
    Sampler s;
    s.minFilter = GL_NEAREST;
    Texture t = createTexture(grey, ImageRows::AsStored, s);
    unsigned char texel[16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    EXPECT_EQ(texel[0], 102);
    EXPECT_EQ(texel[1], 102);
    EXPECT_EQ(texel[2], 102);
    EXPECT_EQ(texel[3], 255);
    Image hdr(1, 1, 3, true);
    const float bright[3] = {4.0f, 0.5f, 0.0f};
    hdr.set(0, 0, bright);
    Texture f = createTexture(hdr, ImageRows::AsStored, s);
    EXPECT_TRUE(f.isFloat());
    float value[4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, value);
    EXPECT_EQ(value[0], 4.0f) << "values above 1 must survive";
}

TEST(Texture, TexelCodeLevelsEncodeTheirOwnCoordinates) {
    auto levels = makeTexelCodeLevels(8, 4);
    ASSERT_EQ(levels.size(), 4u);  // 8x4, 4x2, 2x1, 1x1
    float p[4];
    levels[1].get(3, 1, p, 4);
    EXPECT_FLOAT_EQ(p[0], 3.5f / 4);
    EXPECT_FLOAT_EQ(p[1], 1.5f / 2);
    EXPECT_FLOAT_EQ(p[2], 1.0f / 16);
}

}  // namespace
}  // namespace texmap
