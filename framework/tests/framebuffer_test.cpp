#include "framework/framebuffer.h"

#include <gtest/gtest.h>

#include "framework/tests/test_util.h"

namespace texmap {
namespace {

TEST(Framebuffer, CountsPlantedNaNAndInfPixelsOnFloatReadback) {
    auto context = createHeadless();
    Framebuffer target(16, 8, ColorFormat::RGBA32F, false);
    target.bind();
    // `zero` is a uniform so the compiler cannot fold the NaN away.
    Program p = compileProgram({{"v", "in vec3 position; void main() { gl_Position = vec4(position, 1.0); }\n"}},
                               {{"f",
                                 "out vec4 c; uniform float zero;\n"
                                 "void main() {\n"
                                 "  ivec2 xy = ivec2(gl_FragCoord.xy);\n"
                                 "  c = vec4(0.25);\n"
                                 "  if (xy.x < 3 && xy.y < 2) c.g = zero / zero;\n"  // 6 NaN pixels
                                 "  if (xy == ivec2(10, 5)) c.a = 1.0 / zero;\n"     // 1 infinite pixel
                                 "}\n"}});
    p.use();
    p.set("zero", 0.0f);
    test::drawFullScreenSquare();
    Image image = target.read();
    EXPECT_TRUE(image.isFloat);
    EXPECT_EQ(countNonFinite(image), 7);
}

TEST(Framebuffer, ReadReturnsTheTopRowFirst) {
    auto context = createHeadless();
    Framebuffer target(4, 4, ColorFormat::RGBA8, true);
    EXPECT_TRUE(target.hasDepth());
    target.bind();
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    // GL's y = 3 is the top row of the window.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 3, 4, 1);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    Image image = target.read();
    float p[4];
    image.get(2, 0, p, 4);
    EXPECT_EQ(p[0], 1.0f);
    image.get(2, 3, p, 4);
    EXPECT_EQ(p[2], 1.0f);
}

TEST(Framebuffer, RejectsAbsurdSizesWithAMessage) {
    auto context = createHeadless();
    EXPECT_THROW(Framebuffer(0, 10, ColorFormat::RGBA8, false), Error);
    EXPECT_THROW(Framebuffer(100000, 10, ColorFormat::RGBA8, false), Error);
}

}  // namespace
}  // namespace texmap
