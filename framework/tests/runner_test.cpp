// The lab runner in a real window: simulated key presses step through every
// lecture step, and each screenshot equals the headless render of that step.
#include "framework/runner.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "framework/lab.h"
#include "framework/renderer.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

int sh(const std::string& command) {
    return std::system(command.c_str());
}

bool waitForFile(const std::string& path, int seconds) {
    for (int i = 0; i < seconds * 20; ++i) {
        if (fs::exists(path)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the rename is atomic; be kind anyway
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

// Opens `lab` on `sceneName` at step 1 and, key by key as a lecturer would,
// goes through every step, saving a screenshot of each.
void stepThroughEveryStep(const std::string& labId, const std::string& sceneName) {
    ASSERT_TRUE(test::ensureDisplay());
    ASSERT_EQ(sh("command -v xdotool >/dev/null"), 0) << "xdotool is missing (./texmap packages lists it)";
    test::TempDir dir;
    const Lab& lab = findLab(labId);
    pid_t pid = fork();
    if (pid == 0) {
        std::vector<const char*> args = {TEXMAP_BINARY, "run", labId.c_str(),      "--scene",       sceneName.c_str(),
                                         "--step",      "1",   "--screenshot-dir", dir.path.c_str()};
        if (test::haveSolutions()) args.push_back("--solution");
        args.push_back(nullptr);
        execv(TEXMAP_BINARY, const_cast<char* const*>(args.data()));
        _exit(127);
    }
    // Wait until the window is mapped (focusing it earlier is an X error),
    // then focus it so XTEST key presses reach it.
    ASSERT_EQ(sh("for i in $(seq 100); do xdotool search --onlyvisible --name 'Texmap Labs: " + labId +
                 "' windowfocus --sync 2>/dev/null && exit 0; sleep 0.2; done; exit 1"),
              0);
    Scene scene = loadScene(lab.folder() + "/scenes/" + sceneName + ".toml");
    auto context = createHeadless(Backend::Auto);
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    for (int step = 1; step <= lab.lastStep(); ++step) {
        // Step 1 is where the runner starts; Right moves on, as a lecturer would.
        ASSERT_EQ(sh(step == 1 ? "xdotool key s" : "xdotool key Right s"), 0);
        std::string shot = dir.path + "/texmap-" + labId + "-" + sceneName + "-step" + std::to_string(step) + ".png";
        ASSERT_TRUE(waitForFile(shot, 10)) << shot;
        Image windowed = loadImage(shot);
        Image headless = renderScene(scene, lab, programs, step);
        EXPECT_EQ(largestDifference(windowed, headless), 0.0) << labId << " step " << step;
    }
    sh("xdotool key Escape");
    int status = 0;
    for (int i = 0; i < 100 && waitpid(pid, &status, WNOHANG) == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (waitpid(pid, &status, WNOHANG) == 0) {
        kill(pid, SIGKILL), waitpid(pid, &status, 0);
        ADD_FAILURE() << "the runner did not quit on Escape";
    }
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST(Runner, StepsByKeyPressAndEachScreenshotEqualsTheHeadlessRender) {
    stepThroughEveryStep("01-filters", "plane");
}

// Lab 3 sets uniforms of its own (the eye and light in model space, each
// picture as hung): the window must set them exactly as the headless path.
TEST(Runner, TheMirrorLabsStepsInTheWindowEqualTheHeadlessRenders) {
    stepThroughEveryStep("03-mirror", "mirror");
}

TEST(Runner, TheDiamondLabsStepsInTheWindowEqualTheHeadlessRenders) {
    stepThroughEveryStep("04-diamond", "diamond");
}

// Starts `texmap run` with these arguments; the window is focused when it returns.
// `output`: a file for the runner's standard output, or "" to keep ours.
pid_t startRunner(std::vector<std::string> args, const std::string& output = "") {
    pid_t pid = fork();
    if (pid == 0) {
        if (!output.empty()) {
            int fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            dup2(fd, 1);
        }
        std::vector<const char*> argv = {TEXMAP_BINARY};
        for (const std::string& a : args) argv.push_back(a.c_str());
        argv.push_back(nullptr);
        execv(TEXMAP_BINARY, const_cast<char* const*>(argv.data()));
        _exit(127);
    }
    return pid;
}

void stopRunner(pid_t pid) {
    sh("xdotool key Escape");
    int status = 0;
    for (int i = 0; i < 100 && waitpid(pid, &status, WNOHANG) == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (waitpid(pid, &status, WNOHANG) == 0) kill(pid, SIGKILL), waitpid(pid, &status, 0);
}

// Share of the pixels in the top tenth of the window that are the banner's red.
double bannerShare(const Image& shot) {
    int w = shot.width, h = shot.height / 10, red = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float p[4];
            shot.get(x, y, p, 4);
            red += p[0] > 0.35f && p[0] < 0.75f && p[1] < 0.2f && p[2] < 0.2f;
        }
    return double(red) / double(w * h);
}

TEST(Runner, ASavedCompileErrorShowsAsABannerOverTheLastGoodImage) {
    ASSERT_TRUE(test::ensureDisplay());
    test::TempDir dir;
    const Lab& lab = findLab("02-faces");
    const std::string mine = dir.path + "/mine", shots = dir.path + "/shots";
    fs::create_directories(mine);
    for (const std::string& f : lab.studentFiles) fs::copy_file(lab.folder() + "/" + f, mine + "/" + f);
    pid_t pid = startRunner({"run", "02-faces", "--shaders", mine, "--screenshot-dir", shots});
    ASSERT_EQ(sh("for i in $(seq 100); do xdotool search --onlyvisible --name 'Texmap Labs: 02-faces' "
                 "windowfocus --sync 2>/dev/null && exit 0; sleep 0.2; done; exit 1"),
              0);
    const std::string shot = shots + "/texmap-02-faces-square-step1-window.png";
    ASSERT_EQ(sh("xdotool key s"), 0);
    ASSERT_TRUE(waitForFile(shot, 10)) << "the first scene is the lab's named one, square";
    EXPECT_LT(bannerShare(loadImage(shot)), 0.05) << "no error yet, no banner";
    fs::remove(shot);
    {
        std::ofstream broken(mine + "/faces.glsl", std::ios::app);
        broken << "\nvec4 broken( {\n";  // a syntax error on the file's last line
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the runner looks four times a second
    ASSERT_EQ(sh("xdotool key s"), 0);
    ASSERT_TRUE(waitForFile(shot, 10));
    EXPECT_GT(bannerShare(loadImage(shot)), 0.2) << "the banner is across the top";
    stopRunner(pid);
}

// What the runner wrote to `path` once it holds `text`, or "" after `seconds`.
std::string waitForText(const std::string& path, const std::string& text, int seconds) {
    for (int i = 0; i < seconds * 20; ++i) {
        std::ifstream in(path);
        std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (all.find(text) != std::string::npos) return all;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return "";
}

TEST(Runner, TheGKeyShowsTheSceneSetUpAsGLCalls) {
    ASSERT_TRUE(test::ensureDisplay());
    test::TempDir dir;
    const std::string out = dir.path + "/stdout.txt", shots = dir.path + "/shots";
    pid_t pid = startRunner({"run", "01-filters", "--scene", "plane", "--screenshot-dir", shots}, out);
    ASSERT_EQ(sh("for i in $(seq 100); do xdotool search --onlyvisible --name 'Texmap Labs: 01-filters' "
                 "windowfocus --sync 2>/dev/null && exit 0; sleep 0.2; done; exit 1"),
              0);
    ASSERT_EQ(sh("xdotool key g"), 0);
    // The window prints the panel's list as it shows it.
    std::string said = waitForText(out, "glUniform1i(", 10);
    ASSERT_NE(said.find("GL calls for plane:"), std::string::npos) << said;
    for (const char* call :
         {"glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 128, 128, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixelData)",
          "glGenerateMipmap(GL_TEXTURE_2D)",
          "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)",
          "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)", "glActiveTexture(GL_TEXTURE0)",
          "glUniform1i(glGetUniformLocation(program, \"tex1\"), 0)"})
        EXPECT_NE(said.find(call), std::string::npos) << call << " is not in:\n" << said;
    ASSERT_EQ(sh("xdotool key s"), 0);
    const std::string shot = shots + "/texmap-01-filters-plane-step5-window.png";
    EXPECT_TRUE(waitForFile(shot, 10));
    if (const char* keep = std::getenv("TEXMAP_KEEP_SCREENSHOT"))
        fs::copy_file(shot, keep, fs::copy_options::overwrite_existing);
    stopRunner(pid);
}

// Mean absolute difference of two same-sized images, over RGB.
double meanDifference(const Image& a, const Image& b) {
    double sum = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float p[4], q[4];
            a.get(x, y, p, 4), b.get(x, y, q, 4);
            for (int k = 0; k < 3; ++k) sum += std::fabs(p[k] - q[k]);
        }
    return sum / (3.0 * a.width * a.height);
}

// `demo` shows the room (the hung pictures where they hang) and a right
// click the inspector's rays: in the picture on screen only. The scene
// image the S key saves, the graded one, stays the headless render.
TEST(Runner, TheRoomAndTheInspectorChangeTheWindowButNoGradedImage) {
    ASSERT_TRUE(test::ensureDisplay());
    if (!test::haveSolutions()) GTEST_SKIP() << "demo runs the solution here";
    test::TempDir dir;
    const std::string out = dir.path + "/stdout.txt", shots = dir.path + "/shots";
    pid_t pid =
        startRunner({"demo", "04-diamond", "--scene", "diamond", "--step", "2", "--screenshot-dir", shots}, out);
    ASSERT_EQ(sh("for i in $(seq 100); do xdotool search --onlyvisible --name 'Texmap Labs: 04-diamond' "
                 "windowfocus --sync 2>/dev/null && exit 0; sleep 0.2; done; exit 1"),
              0);
    const std::string scene = shots + "/texmap-04-diamond-diamond-step2.png",
                      window = shots + "/texmap-04-diamond-diamond-step2-window.png";
    auto shoot = [&](const std::string& keys) {
        fs::remove(scene), fs::remove(window);
        EXPECT_EQ(sh("xdotool key " + keys), 0);
        EXPECT_TRUE(waitForFile(window, 10));
        return std::make_pair(loadImage(scene), loadImage(window));
    };
    auto [withRoom, windowWithRoom] = shoot("s");
    auto [withoutRoom, windowWithoutRoom] = shoot("o s");
    // The window's picture changes with the room; the graded image does not.
    EXPECT_GT(meanDifference(windowWithRoom, windowWithoutRoom), 0.002);
    const Lab& lab = findLab("04-diamond");
    Scene loaded = loadScene(lab.folder() + "/scenes/diamond.toml");
    auto context = createHeadless(Backend::Auto);
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    Image headless = renderScene(loaded, lab, programs, 2);
    EXPECT_EQ(largestDifference(withRoom, headless), 0.0);
    EXPECT_EQ(largestDifference(withoutRoom, headless), 0.0);
    // A right click in the middle of the stone: the inspector prints its table.
    // The pointer moves first, so the panel's library sees it off the panel.
    const std::string win = "$(xdotool search --onlyvisible --name 'Texmap Labs: 04-diamond' | head -1)";
    ASSERT_EQ(sh("xdotool mousemove --window " + win + " 650 370 && sleep 0.5 && xdotool click 3"), 0);
    std::string said = waitForText(out, "04-diamond, scene diamond, step 2, pixel", 20);
    said = waitForText(out, "checks that need no answer", 10);
    if (said.empty()) said = waitForText(out, "", 1);  // whatever it did say
    EXPECT_NE(said.find("04-diamond, scene diamond, step 2, pixel (82, 82)"), std::string::npos) << said;
    EXPECT_NE(said.find("v' = refractLecture(v, n, 1/index)"), std::string::npos) << said;
    auto [inspected, windowInspected] = shoot("s");
    EXPECT_EQ(largestDifference(inspected, headless), 0.0);
    EXPECT_GT(meanDifference(windowInspected, windowWithoutRoom), 0.002) << "the inspector's panel and rays";
    stopRunner(pid);
}

}  // namespace
}  // namespace texmap
