// Where students are: the real program with OSMesa hidden from the loader
// (as on Mesa 25.1 and later, where it is gone), and on the hidden-window
// backend (macOS's headless path) under a private X server.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>

#include "autograder/tests/grader_test_util.h"

namespace texmap {
namespace {

const std::string kProgram = TEXMAP_BINARY;
const std::string kWithoutOSMesa = std::string("LD_AUDIT=") + TEXMAP_HIDE_OSMESA + " ";

// The command's standard output (its standard error too); `status` its exit code.
std::string output(const std::string& command, int& status) {
    std::string text;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return text;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    int raw = pclose(pipe);
    status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return text;
}

// `texmap grade --solution` (`env` before it, `options` after): every test
// passes, and the workers rendered on `backend`.
void expectFullMarks(const std::string& env, const std::string& options, const std::string& backend) {
    test::TempDir dir;
    int status = -1;
    std::string said =
        output(env + kProgram + " grade --solution --format json -o " + dir.path + "/r.json " + options, status);
    ASSERT_EQ(status, 0) << said;
    nlohmann::json r = nlohmann::json::parse(test::readFile(dir.path + "/r.json"));
    int passed = 0, tests = 0;
    for (const auto& t : r.at("tests")) {
        ++tests;
        if (t.at("verdict") == "pass")
            ++passed;
        else
            ADD_FAILURE() << t.dump();
    }
    EXPECT_GT(tests, 0);
    EXPECT_EQ(passed, tests);
    const std::string renderer = r.at("renderer");
    EXPECT_NE(renderer.find("(" + backend + ")"), std::string::npos) << "graded on another backend: " << renderer;
}

TEST(Platform, WithoutOSMesaEGLIsTheDefaultAndNothingElseChanges) {
    int status = -1;
    std::string info = output(kWithoutOSMesa + kProgram + " info", status);
    EXPECT_EQ(status, 0) << info;
    EXPECT_NE(info.find("osmesa  unavailable: osmesa: libOSMesa not found"), std::string::npos) << info;
    EXPECT_NE(info.find("egl     available"), std::string::npos) << info;
    test::TempDir dir;
    std::string render =
        output(kWithoutOSMesa + kProgram + " render 01-filters plane --solution -o " + dir.path + "/p.png", status);
    EXPECT_EQ(status, 0) << render;
    EXPECT_NE(render.find(", egl ("), std::string::npos) << render;
    expectFullMarks(kWithoutOSMesa, "", "egl");
}

TEST(Platform, TheGoldensHoldOnTheHiddenWindowBackend) {
    ASSERT_TRUE(test::ensureDisplay()) << "no X server and Xvfb could not start";
    int status = -1;
    std::string info = output(kProgram + " info", status);
    EXPECT_NE(info.find("window  available"), std::string::npos) << info;
    expectFullMarks("", "--backend window", "window");
}

}  // namespace
}  // namespace texmap
