// The lab runner in a real window: simulated key presses step through every
// lecture step, and each screenshot equals the headless render of that step.
#include "runner.h"

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "lab.h"
#include "renderer.h"
#include "test_util.h"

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

TEST(Runner, StepsByKeyPressAndEachScreenshotEqualsTheHeadlessRender) {
    ASSERT_TRUE(test::ensureDisplay());
    ASSERT_EQ(sh("command -v xdotool >/dev/null"), 0) << "xdotool is missing (framework/debian-packages.txt)";
    test::TempDir dir;
    const Lab& lab = findLab("01-filters");
    pid_t pid = fork();
    if (pid == 0) {
        std::vector<const char*> args = {TEXMAP_BINARY, "run", "01-filters",       "--scene",       "plane",
                                         "--step",      "1",   "--screenshot-dir", dir.path.c_str()};
        if (test::haveSolutions()) args.push_back("--solution");
        args.push_back(nullptr);
        execv(TEXMAP_BINARY, const_cast<char* const*>(args.data()));
        _exit(127);
    }
    // Wait until the window is mapped (focusing it earlier is an X error),
    // then focus it so XTEST key presses reach it.
    ASSERT_EQ(sh("for i in $(seq 100); do xdotool search --onlyvisible --name 'Texmap Labs: 01-filters' "
                 "windowfocus --sync 2>/dev/null && exit 0; sleep 0.2; done; exit 1"),
              0);
    Scene scene = loadScene(lab.folder() + "/scenes/plane.toml");
    auto context = createHeadless(Backend::OSMesa);
    Program program = loadProgram(lab.programFiles(test::referenceShaders(lab)));
    for (int step = 1; step <= lab.lastStep(); ++step) {
        // Step 1 is where the runner starts; Right moves on, as a lecturer would.
        ASSERT_EQ(sh(step == 1 ? "xdotool key s" : "xdotool key Right s"), 0);
        std::string shot = dir.path + "/texmap-01-filters-plane-step" + std::to_string(step) + ".png";
        ASSERT_TRUE(waitForFile(shot, 10)) << shot;
        OIIO::ImageBuf windowed = loadImage(shot);
        OIIO::ImageBuf headless = renderScene(scene, lab, program, step);
        auto cmp = OIIO::ImageBufAlgo::compare(windowed, headless, 0.0f, 0.0f);
        EXPECT_EQ(cmp.nfail, 0u) << "step " << step << ": max error " << cmp.maxerror;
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

}  // namespace
}  // namespace texmap
