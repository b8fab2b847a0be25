// Every lab as shipped: the stubs compile and show their placeholder, the
// solutions render every scene at every step with no NaN or Inf, and every
// task is tagged where a student will search for it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "context.h"
#include "lab.h"
#include "renderer.h"
#include "test_util.h"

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
                OIIO::ImageBuf image = renderScene(scene, lab, stub, step);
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
                OIIO::ImageBuf image = renderScene(scene, lab, solution, step);
                EXPECT_EQ(countNonFinite(image), 0) << path << " step " << step;
                EXPECT_LT(placeholderShare(image), 0.01) << path << " step " << step << " shows the placeholder";
            }
        }
    }
    EXPECT_GT(images, 50);
}

TEST(Labs, EveryTaskIsTaggedAndEverySolutionIsFinished) {
    for (const Lab& lab : allLabs()) {
        int labNumber = std::stoi(lab.id.substr(0, 2));
        for (const auto& file : lab.studentFiles) {
            std::string stub = read(shaderDir(lab, false, "") + "/" + file);
            std::regex tag("TODO\\(L" + std::to_string(labNumber) + "\\.(\\d+)\\)");
            std::set<std::string> tasks;
            for (std::sregex_iterator it(stub.begin(), stub.end(), tag), end; it != end; ++it) tasks.insert((*it)[1]);
            EXPECT_GE(tasks.size(), 4u) << lab.id << "/" << file;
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
