// The lecture's GL calls, as recorded while a scene is set up and drawn:
// the values are the scene's own, a change in the scene changes exactly the
// call it should, and nothing is recorded unless asked.
#include "framework/lecture_calls.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "framework/calls_panel.h"
#include "framework/context.h"
#include "framework/lab.h"
#include "framework/renderer.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

// In a context of its own, so the GL names (texture 1, buffer 1...) are the same each time.
std::vector<std::string> traced(const Lab& lab, const std::string& scenePath) {
    auto context = createHeadless();
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    GlCallLog log;
    {
        RecordGlCalls recording(log);
        renderScene(loadScene(scenePath), lab, programs, 5);
    }
    return log.calls;
}

bool has(const std::vector<std::string>& calls, const std::string& call) {
    return std::find(calls.begin(), calls.end(), call) != calls.end();
}

TEST(LectureCalls, ThePlaneSceneShowsItsUploadMipmapsFiltersWrapsAndUnit) {
    const Lab& lab = findLab("01-filters");
    std::vector<std::string> calls = traced(lab, lab.scenePath("plane"));
    std::string all;
    for (const auto& c : calls) all += c + "\n";
    // plane.toml: a 128x128 procedural checker, trilinear, repeated both ways, as tex1.
    EXPECT_TRUE(
        has(calls, "glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 128, 128, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixelData)"))
        << all;
    EXPECT_TRUE(has(calls, "glGenerateMipmap(GL_TEXTURE_2D)")) << all;
    EXPECT_TRUE(has(calls, "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)")) << all;
    EXPECT_TRUE(has(calls, "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)")) << all;
    EXPECT_TRUE(has(calls, "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)")) << all;
    EXPECT_TRUE(has(calls, "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)")) << all;
    EXPECT_TRUE(has(calls, "glActiveTexture(GL_TEXTURE0)")) << all;
    EXPECT_TRUE(has(calls, "glUniform1i(glGetUniformLocation(program, \"tex1\"), 0)")) << all;
    EXPECT_TRUE(has(calls, "glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, 0)  // texCoords")) << all;
}

TEST(LectureCalls, ChangingTheMinFilterInTheSceneChangesExactlyThatCall) {
    const Lab& lab = findLab("01-filters");
    std::ifstream in(lab.scenePath("plane"));
    std::stringstream text;
    text << in.rdbuf();
    std::string scene = text.str();
    const std::string from = "min_filter = \"linear_mipmap_linear\"";
    ASSERT_NE(scene.find(from), std::string::npos);
    scene.replace(scene.find(from), from.size(), "min_filter = \"nearest_mipmap_linear\"");
    test::TempDir dir;
    std::vector<std::string> before = traced(lab, lab.scenePath("plane"));
    std::vector<std::string> after = traced(lab, dir.file("plane.toml", scene));
    ASSERT_EQ(before.size(), after.size());
    std::vector<std::pair<std::string, std::string>> changed;
    for (size_t i = 0; i < before.size(); ++i)
        if (before[i] != after[i]) changed.push_back({before[i], after[i]});
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_EQ(changed[0].second, "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR)");
}

TEST(LectureCalls, TheWindowsPanelShowsAMenuChangeInPlaceAndLightsOnlyWhatChanged) {
    auto context = createHeadless();
    const Lab& lab = findLab("01-filters");
    Scene scene = loadScene(lab.scenePath("plane"));
    GlCallLog setup, change;
    std::unique_ptr<SceneRenderer> renderer;
    {
        RecordGlCalls recording(setup);
        renderer = std::make_unique<SceneRenderer>(scene, lab);
    }
    CallsPanel panel;
    panel.setup(setup);
    Sampler s = renderer->sampler("tex1");
    s.minFilter = GL_NEAREST;
    {
        RecordGlCalls recording(change);
        renderer->setSampler("tex1", s);
    }
    EXPECT_GT(change.calls.size(), 2u) << "applying a sampler makes every sampler call again";
    panel.changed(change);
    ASSERT_EQ(panel.calls().size(), setup.calls.size()) << panel.text();
    std::vector<std::string> lit;
    for (size_t i = 0; i < panel.calls().size(); ++i)
        if (panel.highlighted(i)) lit.push_back(panel.calls()[i]);
    ASSERT_EQ(lit.size(), 1u) << panel.text();
    EXPECT_EQ(lit[0], "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)");
    EXPECT_NE(panel.text().find("> glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)\n"),
              std::string::npos);
}

// Each `lecture_calls.cpp:N` (or a following `:N`) in a handout names a line
// that makes a GL call, one the handout's line names.
TEST(LectureCalls, TheHandoutsLineNumbersPointAtTheCallsTheyName) {
    std::vector<std::string> source;
    {
        std::ifstream in(projectRoot() + "/framework/lecture_calls.cpp");
        for (std::string line; std::getline(in, line);) source.push_back(line);
    }
    const std::regex call("^\\s+(gl[A-Z][A-Za-z0-9]*)\\("), reference("(lecture_calls\\.cpp|`):([0-9]+)");
    int checked = 0;
    std::vector<std::string> handouts;
    for (const auto& e : std::filesystem::directory_iterator(projectRoot() + "/docs/labs"))
        if (e.path().extension() == ".md") handouts.push_back(e.path().stem().string());
    std::sort(handouts.begin(), handouts.end());
    EXPECT_GE(handouts.size(), 2u);
    for (const std::string& handout : handouts) {
        std::ifstream in(projectRoot() + "/docs/labs/" + handout + ".md");
        int row = 0;
        for (std::string line; std::getline(in, line);) {
            ++row;
            if (line.find("lecture_calls.cpp:") == std::string::npos) continue;
            for (std::sregex_iterator it(line.begin(), line.end(), reference), end; it != end; ++it) {
                const size_t n = std::stoul((*it)[2]);
                ASSERT_TRUE(n >= 1 && n <= source.size()) << handout << ".md:" << row << ": no line " << n;
                std::smatch m;
                ASSERT_TRUE(std::regex_search(source[n - 1], m, call))
                    << handout << ".md:" << row << ": lecture_calls.cpp:" << n
                    << " makes no GL call: " << source[n - 1];
                EXPECT_NE(line.find(m[1].str()), std::string::npos)
                    << handout << ".md:" << row << " points at " << m[1] << " without naming it";
                ++checked;
            }
        }
    }
    EXPECT_GE(checked, 10);
}

TEST(LectureCalls, NothingIsRecordedUnlessAsked) {
    auto context = createHeadless();
    const Lab& lab = findLab("01-filters");
    GlCallLog log;
    {
        RecordGlCalls outer(log);
        {
            GlCallLog inner;
            RecordGlCalls nested(inner);
        }  // restores the outer log when it ends
        setLodBias(0.5f);
    }
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    renderScene(loadScene(lab.scenePath("plane")), lab, programs, 5);  // not recorded: no log now
    ASSERT_EQ(log.calls.size(), 1u);
    EXPECT_EQ(log.calls[0], "glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.5)");
    EXPECT_STREQ(glEnumName(GL_CLAMP_TO_BORDER), "GL_CLAMP_TO_BORDER");
    EXPECT_STREQ(glEnumName(0x1234), "0x1234");
}

}  // namespace
}  // namespace texmap
