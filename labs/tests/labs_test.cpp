// Every lab as shipped: the stubs compile and show their placeholder, the
// solutions render every scene at every step with no NaN or Inf, and every
// task is tagged where a student will search for it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "framework/context.h"
#include "framework/lab.h"
#include "framework/renderer.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> scenesOf(const Lab& lab) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(lab.folder() + "/scenes"))
        if (e.path().extension() == ".toml") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Labs, EachLabOpensOnItsNamedFirstSceneNeverATimingScene) {
    for (const Lab& lab : allLabs()) {
        ASSERT_FALSE(lab.firstScene.empty()) << lab.id << " names no first scene";
        EXPECT_TRUE(fs::is_regular_file(lab.scenePath(lab.firstScene))) << lab.id << ": " << lab.firstScene;
        EXPECT_EQ(lab.firstScene.find("bench"), std::string::npos) << lab.id;
    }
}

TEST(Labs, StubsCompileRunAndShowThePlaceholder) {
    auto context = createHeadless();
    Program::setWarnings(false);
    for (const Lab& lab : allLabs()) {
        ProgramCache stub(lab.programFiles(shaderDir(lab, false, "")));
        double most = 0;
        for (const auto& path : scenesOf(lab)) {
            Scene scene = loadScene(path);
            scene.format = ColorFormat::RGBA32F;
            for (int step = 1; step <= lab.lastStep(); ++step) {
                Image image = renderScene(scene, lab, stub, step);
                most = std::max(most, placeholderShare(image));
            }
        }
        EXPECT_GT(most, 0.2) << lab.id << ": no step of any scene shows the magenta placeholder";
    }
}

TEST(Labs, SolutionsRenderEverySceneAtEveryStepWithoutNaNOrInf) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    int images = 0;
    for (const Lab& lab : allLabs()) {
        ProgramCache solution(lab.programFiles(shaderDir(lab, true, "")));
        for (const auto& path : scenesOf(lab)) {
            Scene scene = loadScene(path);
            scene.format = ColorFormat::RGBA32F;
            for (int step = 1; step <= lab.lastStep(); ++step, ++images) {
                Image image = renderScene(scene, lab, solution, step);
                EXPECT_EQ(countNonFinite(image), 0) << path << " step " << step;
                EXPECT_LT(placeholderShare(image), 0.01) << path << " step " << step << " shows the placeholder";
            }
        }
    }
    EXPECT_GT(images, 50);
}

// Each lecture step is a program of its own, holding its step's code only,
// and the comparison steps still show exactly what the steps they compare
// show: the side by side is step 1 left and step 5 right, the difference is
// |step 1 - step 5| amplified (lab 2: |step 4 - step 5|).
TEST(Labs, EachStepIsItsOwnProgramAndTheComparisonStepsAreMadeOfTheirSteps) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    Program::setWarnings(false);
    auto pixel = [](const Image& image, int x, int y) {
        float p[4] = {0, 0, 0, 0};
        image.get(x, y, p, 4);
        return glm::vec4(p[0], p[1], p[2], p[3]);
    };
    struct Case {
        const char* lab;
        const char* scene;
        int left, right, sideBySide, difference;  // 0: the lab has no such step
    };
    for (const Case& c : {Case{"01-filters", "plane", 1, 5, 6, 7}, Case{"02-faces", "seam", 4, 5, 0, 6}}) {
        const Lab& lab = findLab(c.lab);
        ProgramCache programs(lab.programFiles(shaderDir(lab, true, "")));
        Scene scene = loadScene(lab.scenePath(c.scene));
        scene.format = ColorFormat::RGBA32F;
        SceneRenderer renderer(scene, lab);
        std::set<GLuint> ids;
        for (int step = 1; step <= lab.lastStep(); ++step) ids.insert(programs.get(renderer.defines(step)).id());
        EXPECT_EQ(ids.size(), size_t(lab.lastStep())) << lab.id << ": one program per step";
        // Only the difference step reads the gain; only the side by side the split.
        for (int step = 1; step <= lab.lastStep(); ++step) {
            Program& p = programs.get(renderer.defines(step));
            EXPECT_EQ(p.uniform("diffGain", false) >= 0, step == c.difference) << lab.id << " step " << step;
            EXPECT_EQ(p.uniform("split", false) >= 0, step == c.sideBySide) << lab.id << " step " << step;
        }
        auto image = [&](int step) { return renderScene(scene, lab, programs, step); };
        Image left = image(c.left), right = image(c.right), diff = image(c.difference);
        const float gain = renderer.params().at("diffGain");
        float worstDiff = 0, worstSide = 0;
        Image side = c.sideBySide ? image(c.sideBySide) : Image();
        const float split = c.sideBySide ? renderer.params().at("split") : 0;
        for (int y = 0; y < scene.height; ++y)
            for (int x = 0; x < scene.width; ++x) {
                glm::vec4 a = pixel(left, x, y), b = pixel(right, x, y);
                if (a == scene.background && b == scene.background) continue;  // no object here: the clear colour
                glm::vec3 want = glm::min(glm::abs(glm::vec3(a) - glm::vec3(b)) * gain, glm::vec3(1));
                worstDiff = std::max(worstDiff, glm::length(want - glm::vec3(pixel(diff, x, y))));
                if (!c.sideBySide) continue;
                glm::vec4 shown = float(x) + 0.5f < split * float(scene.width) ? a : b;
                worstSide = std::max(worstSide, glm::length(shown - pixel(side, x, y)));
            }
        EXPECT_LE(worstDiff, 1e-4f * gain)
            << lab.id << ": the difference step is not |step " << c.left << " - step " << c.right << "| amplified";
        EXPECT_LE(worstSide, 1e-5f) << lab.id << ": the side by side is not step " << c.left << " | step " << c.right;
    }
}

TEST(Labs, EveryTaskIsTaggedAndEverySolutionIsFinished) {
    for (const Lab& lab : allLabs()) {
        int labNumber = std::stoi(lab.id.substr(0, 2));
        for (const auto& file : lab.studentFiles) {
            std::string stub = read(shaderDir(lab, false, "") + "/" + file);
            std::regex tag("TODO\\(L" + std::to_string(labNumber) + "\\.(\\d+)\\)");
            std::set<std::string> tasks;
            for (std::sregex_iterator it(stub.begin(), stub.end(), tag), end; it != end; ++it) tasks.insert((*it)[1]);
            EXPECT_GE(tasks.size(), 4u) << lab.id << "/" << file
                                        << ": a lab's student file has at least four tasks (texmap new-lab's "
                                           "skeleton has one: add yours)";
            EXPECT_NE(stub.find("docs/labs/" + lab.id + ".md"), std::string::npos)
                << "the stub must point at its handout";
            if (test::haveSolutions()) {
                std::string solution = read(shaderDir(lab, true, "") + "/" + file);
                EXPECT_EQ(solution.find("TODO"), std::string::npos) << "solutions/" << lab.id << "/" << file;
                EXPECT_EQ(solution.find("TODO_COLOR"), std::string::npos);
            }
        }
    }
}

}  // namespace
}  // namespace texmap
