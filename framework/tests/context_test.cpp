#include "context.h"

#include <gtest/gtest.h>

#include "gl.h"
#include "test_util.h"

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
    BackendReport report = probeBackend(GetParam());
    if (!report.available) {
        EXPECT_FALSE(report.whyNot.empty());
        GTEST_SKIP() << report.whyNot;
    }
    EXPECT_FALSE(report.info.version.empty());
}

INSTANTIATE_TEST_SUITE_P(Backends, ContextTest, ::testing::Values(Backend::OSMesa, Backend::EGL),
                         test::backendParamName);

TEST(ContextTest, AutoPicksAWorkingBackend) {
    auto context = createHeadless(Backend::Auto);
    ASSERT_TRUE(context);
    EXPECT_TRUE(context->info().backend == "osmesa" || context->info().backend == "egl");
}

TEST(ContextTest, BackendNamesRoundTripAndUnknownIsRejected) {
    for (Backend b : {Backend::Auto, Backend::OSMesa, Backend::EGL}) EXPECT_EQ(parseBackend(backendName(b)), b);
    EXPECT_THROW(parseBackend("vulkan"), Error);
}

}  // namespace
}  // namespace texmap
