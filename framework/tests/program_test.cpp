#include "framework/program.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "framework/tests/test_util.h"

namespace texmap {
namespace {

const char* kVertex = "in vec3 position; void main() { gl_Position = vec4(position, 1.0); }\n";

TEST(ShaderLog, MapsMesaNvidiaAndGenericFormats) {
    std::vector<std::string> paths = {"labs/a.glsl", "labs/03-mirror/mirror.frag"};
    EXPECT_EQ(mapShaderLog("2:17(5): error: `x' undeclared\n", paths),
              "labs/03-mirror/mirror.frag:17:5: error: `x' undeclared\n");
    EXPECT_EQ(mapShaderLog("1(4) : error C1008: undefined variable \"y\"\n", paths),
              "labs/a.glsl:4: error C1008: undefined variable \"y\"\n");
    EXPECT_EQ(mapShaderLog("ERROR: 2:9: 'z' : undeclared identifier\n", paths),
              "labs/03-mirror/mirror.frag:9: error: 'z' : undeclared identifier\n");
    EXPECT_EQ(mapShaderLog("something else\n", paths), "something else\n");
    // Mesa reports every message as source 0; the file rides in the line number.
    EXPECT_EQ(mapShaderLog("0:200003(7): error: y\n", paths), "labs/03-mirror/mirror.frag:3:7: error: y\n");
}

TEST(Program, ReportsPlantedErrorAtFileAndLine) {
    auto context = createHeadless();
    // The error is on line 3 of the second fragment file; the first file has
    // five lines, so a log without #line mapping would say line 8.
    std::vector<ShaderFile> fragment = {
        {"labs/helpers.glsl", "// 1\n// 2\nfloat helper() { return 1.0; }\n// 4\n// 5\n"},
        {"labs/03-mirror/mirror.frag", "out vec4 color;\nvoid main() {\n    color = vec4(undeclaredThing);\n}\n"}};
    try {
        compileProgram({{"lab.vert", kVertex}}, fragment);
        FAIL() << "compiled a broken shader";
    } catch (const ShaderError& e) {
        std::string log = e.what();
        EXPECT_NE(log.find("labs/03-mirror/mirror.frag:3:"), std::string::npos) << log;
        EXPECT_NE(log.find("undeclaredThing"), std::string::npos) << log;
    }
}

TEST(Program, ReportsLinkErrors) {
    auto context = createHeadless();
    // Compiles on its own, but the fragment stage calls a function nobody defines.
    std::vector<ShaderFile> fragment = {{"main.frag", "out vec4 c; vec4 missing(); void main() { c = missing(); }\n"}};
    EXPECT_THROW(compileProgram({{"lab.vert", kVertex}}, fragment), ShaderError);
}

TEST(Program, MissingFileIsNamed) {
    auto context = createHeadless();
    try {
        loadProgram({{"/nonexistent/lab.vert"}, {"/nonexistent/lab.frag"}, ""});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/lab.vert"), std::string::npos);
    }
}

TEST(Program, UniformLookupIsCachedAndMissingIsMinusOne) {
    auto context = createHeadless();
    Program p =
        compileProgram({{"v", kVertex}}, {{"f", "out vec4 c; uniform float gain; void main() { c = vec4(gain); }\n"}});
    p.use();
    EXPECT_GE(p.uniform("gain"), 0);
    EXPECT_EQ(p.uniform("gian"), -1);
    p.set("gain", 0.5f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(ProgramCache, CompilesEachSetOfDefinesOnceAndKeepsIt) {
    auto context = createHeadless();
    test::TempDir dir;
    std::string vert = dir.file("lab.vert", kVertex);
    std::string frag = dir.file("lab.frag", "out vec4 c;\nvoid main() { c = vec4(float(STEP) / 4.0); }\n");
    ProgramCache cache({{vert}, {frag}, ""});
    GLuint two = cache.get("#define STEP 2\n").id();
    EXPECT_NE(cache.get("#define STEP 3\n").id(), two);
    EXPECT_EQ(cache.get("#define STEP 2\n").id(), two);
    EXPECT_EQ(cache.size(), 2u);
    // Read once: a file changed or gone after the first compile changes nothing.
    std::filesystem::remove(frag);
    EXPECT_GT(cache.get("#define STEP 1\n").id(), 0u);
    EXPECT_THROW(cache.get("#define NOT_STEP 1\n"), ShaderError) << "STEP undefined must not compile";
}

TEST(ReloadingPrograms, KeepsLastGoodProgramAndShowsTheError) {
    auto context = createHeadless();
    test::TempDir dir;
    std::string vert = dir.file("lab.vert", kVertex);
    std::string frag = dir.file("student.frag", "out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    ReloadingPrograms reloading({{vert}, {frag}, ""});
    ASSERT_TRUE(reloading.poll());
    ASSERT_NE(reloading.program(""), nullptr);
    GLuint good = reloading.program("")->id();
    EXPECT_EQ(reloading.builds(), 1) << "asking again compiles nothing";
    EXPECT_FALSE(reloading.poll());  // nothing changed
    // File times have a resolution; make sure the new write is newer.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    dir.file("student.frag", "out vec4 c;\nvoid main() {\n  c = vec4(oops);\n}\n");
    std::filesystem::last_write_time(frag, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(1));
    EXPECT_TRUE(reloading.poll());
    ASSERT_NE(reloading.program(""), nullptr);
    EXPECT_EQ(reloading.program("")->id(), good) << "the last good program keeps running";
    EXPECT_NE(reloading.error().find("student.frag:3"), std::string::npos) << reloading.error();
    EXPECT_EQ(reloading.program("#define X 1\n"), nullptr) << "no good build of these defines yet";
    dir.file("student.frag", "out vec4 c;\nvoid main() { c = vec4(0.5); }\n");
    std::filesystem::last_write_time(frag, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(2));
    EXPECT_TRUE(reloading.poll());
    ASSERT_NE(reloading.program(""), nullptr);
    EXPECT_TRUE(reloading.error().empty());
    EXPECT_EQ(reloading.builds(), 2);
}

}  // namespace
}  // namespace texmap
