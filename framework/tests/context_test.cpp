#include "framework/context.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "framework/gl.h"
#include "framework/tests/test_util.h"
#include "framework/window.h"

namespace texmap {
namespace {

class ContextTest : public ::testing::TestWithParam<Backend> {};

TEST_P(ContextTest, CreatesCoreContextAndReportsIt) {
    auto context = test::contextOrSkip(GetParam());
    if (!context) GTEST_SKIP() << backendName(GetParam()) << " is not installed";
    const ContextInfo& info = context->info();
    EXPECT_EQ(info.backend, backendName(GetParam()));
    EXPECT_NE(info.version.find("Core Profile"), std::string::npos) << info.version;
    EXPECT_FALSE(info.renderer.empty());
    GLint major = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    EXPECT_GE(major, 3);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(ContextTest, ProbeAgreesWithCreation) {
    if (GetParam() == Backend::Window) test::ensureDisplay();
    BackendReport report = probeBackend(GetParam());
    if (!report.available) {
        EXPECT_FALSE(report.whyNot.empty());
        GTEST_SKIP() << report.whyNot;
    }
    EXPECT_FALSE(report.info.version.empty());
}

INSTANTIATE_TEST_SUITE_P(Backends, ContextTest, ::testing::ValuesIn(allBackends()), test::backendParamName);

TEST(ContextTest, AutoPicksAWorkingBackend) {
    auto context = createHeadless(Backend::Auto);
    ASSERT_TRUE(context);
    const std::string& b = context->info().backend;
    EXPECT_TRUE(b == "osmesa" || b == "egl" || b == "window") << b;
}

TEST(ContextTest, BackendNamesRoundTripAndUnknownIsRejected) {
    EXPECT_EQ(parseBackend("auto"), Backend::Auto);
    for (Backend b : allBackends()) EXPECT_EQ(parseBackend(backendName(b)), b);
    EXPECT_EQ(backendChoices(), (std::vector<std::string>{"auto", "osmesa", "egl", "window"}));
    EXPECT_THROW(parseBackend("vulkan"), Error);
}

TEST(ContextTest, TheHiddenWindowNeedsADisplayAndSaysSo) {
    const char* x11 = std::getenv("DISPLAY");
    const std::string saved = x11 ? x11 : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    BackendReport report = probeBackend(Backend::Window);
    if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
    EXPECT_FALSE(report.available);
    EXPECT_NE(report.whyNot.find("no display"), std::string::npos) << report.whyNot;
}

TEST(ContextTest, TheHiddenWindowAndAWindowShareGlfw) {
    // Two users of GLFW in one process: closing one must leave the other working.
    ASSERT_TRUE(test::ensureDisplay()) << "no X server and Xvfb could not start";
    auto hidden = createHeadless(Backend::Window);
    { Window shown(WindowOptions{64, 64, "texmap test", false}); }
    hidden->makeCurrent();
    GLint major = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    EXPECT_GE(major, 3);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace texmap
