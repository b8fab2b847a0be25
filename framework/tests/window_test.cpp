// A real GLFW window (under a private Xvfb when there is no display) must
// show exactly what the headless renderer draws for the same scene.
#include "framework/window.h"

#include <gtest/gtest.h>

#include "framework/framebuffer.h"
#include "framework/lab.h"
#include "framework/renderer.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

Image renderInWindow(const Scene& scene, const Lab& lab, int step) {
    WindowOptions options;
    options.width = scene.width, options.height = scene.height, options.vsync = false;
    Window window(options);
    int w = 0, h = 0;
    window.framebufferSize(w, h);
    EXPECT_EQ(w, scene.width);
    EXPECT_EQ(h, scene.height);
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    SceneRenderer renderer(scene, lab);
    // The runner's path: draw off-screen, then copy to the window.
    Framebuffer target(w, h, ColorFormat::RGBA8, scene.depth);
    target.bind();
    renderer.draw(programs, step, scene.camera, w, h);
    target.blitTo(0);
    glFinish();
    // Read the back buffer before swapping: after a swap its contents are undefined.
    glReadBuffer(GL_BACK);
    return readPixels(w, h);
}

TEST(Window, ShowsTheSamePixelsAsTheHeadlessRender) {
    ASSERT_TRUE(test::ensureDisplay()) << "no X server and Xvfb could not start";
    const Lab& lab = findLab("01-filters");
    Scene scene = loadScene(lab.folder() + "/scenes/plane.toml");
    Image windowed = renderInWindow(scene, lab, 5);
    Image headless;
    {
        auto context = createHeadless(Backend::Auto);
        ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
        headless = renderScene(scene, lab, programs, 5);
    }
    // Alpha is left out: a window's default framebuffer may have none.
    for (Image* image : {&windowed, &headless})
        for (size_t i = 3; i < image->pixels.size(); i += 4) image->pixels[i] = 1;
    EXPECT_EQ(largestDifference(windowed, headless), 0.0);
}

TEST(Window, ReportsHiDpiCorrectFramebufferSize) {
    ASSERT_TRUE(test::ensureDisplay());
    Window window(WindowOptions{200, 120, "size", false});
    int w = 0, h = 0;
    window.framebufferSize(w, h);
    EXPECT_GE(w, 200);
    EXPECT_GE(h, 120);
    EXPECT_NE(window.version().find("Core Profile"), std::string::npos) << window.version();
}

}  // namespace
}  // namespace texmap
