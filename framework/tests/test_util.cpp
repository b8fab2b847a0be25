#include "framework/tests/test_util.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "framework/mesh.h"

namespace texmap::test {

std::unique_ptr<HeadlessContext> contextOrSkip(Backend backend) {
    // The hidden window is held to the same tests, on a private X server.
    if (backend == Backend::Window && !ensureDisplay()) return nullptr;
    try {
        return createHeadless(backend);
    } catch (const Error& e) {
        std::string why = e.what();
        if (why.find("not found") != std::string::npos) return nullptr;
        throw;
    }
}

Program makeBlitProgram() {
    const char* vs =
        "in vec3 position; in vec2 texCoords; out vec2 uv;\n"
        "void main() { gl_Position = vec4(position, 1.0); uv = texCoords; }\n";
    const char* fs =
        "in vec2 uv; out vec4 color; uniform sampler2D tex1;\n"
        "void main() { color = texture(tex1, uv); }\n";
    return compileProgram({{"blit.vert", vs}}, {{"blit.frag", fs}});
}

void drawFullScreenSquare() {
    static Mesh* square = nullptr;  // one per process; each test is its own process
    if (!square) square = new Mesh(makeSquare());
    square->draw();
}

bool haveSolutions() {
    return std::filesystem::is_directory(projectRoot() + "/solutions");
}

std::string referenceShaders(const Lab& lab) {
    return shaderDir(lab, haveSolutions(), "");
}

std::string backendParamName(const ::testing::TestParamInfo<Backend>& info) {
    return backendName(info.param);
}

TempDir::TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "texmap-test-XXXXXX").string();
    path = mkdtemp(pattern.data());
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
}

std::string TempDir::file(const std::string& name, const std::string& text) const {
    std::string p = path + "/" + name;
    std::filesystem::create_directories(std::filesystem::path(p).parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

static pid_t xvfb = 0;

static void stopXvfb() {
    if (xvfb > 0) kill(xvfb, SIGTERM), waitpid(xvfb, nullptr, 0);
}

static bool startXvfb(int n);

bool ensureDisplay() {
    const char* display = std::getenv("DISPLAY");
    if (display && *display) return true;
    // A display number of our own, away from :0 where a desktop may live;
    // if it is taken, the next one.
    for (int attempt = 0; attempt < 8; ++attempt)
        if (startXvfb(90 + (getpid() + attempt) % 100)) return true;
    return false;
}

// Starts Xvfb on display :n and waits for its socket. Not -displayfd: some
// Xvfb builds fail to write to an inherited pipe when run under ctest.
static bool startXvfb(int n) {
    std::string display = ":" + std::to_string(n);
    std::string socket = "/tmp/.X11-unix/X" + std::to_string(n);
    if (std::filesystem::exists(socket) || std::filesystem::exists("/tmp/.X" + std::to_string(n) + "-lock"))
        return false;
    xvfb = fork();
    if (xvfb == 0) {
        int null = open("/dev/null", O_WRONLY);
        dup2(null, 1), dup2(null, 2);
        execlp("Xvfb", "Xvfb", display.c_str(), "-screen", "0", "1024x768x24", "-nolisten", "tcp",
               static_cast<char*>(nullptr));
        _exit(127);
    }
    // Ours only when the lock names our Xvfb: two tests whose numbers
    // collide would otherwise both see one socket, and the first to finish
    // would take the other's display away with its own Xvfb.
    auto ours = [&] {
        std::ifstream lock("/tmp/.X" + std::to_string(n) + "-lock");
        long pid = 0;
        return bool(lock >> pid) && pid == long(xvfb);
    };
    for (int waited = 0; waited < 100; ++waited) {           // up to 10 s
        if (waitpid(xvfb, nullptr, WNOHANG) == xvfb) break;  // it exited: display taken
        if (std::filesystem::exists(socket) && ours()) {
            static bool registered = false;
            if (!registered) std::atexit(stopXvfb), registered = true;
            setenv("DISPLAY", display.c_str(), 1);
            return true;
        }
        usleep(100000);
    }
    kill(xvfb, SIGKILL), waitpid(xvfb, nullptr, 0);
    xvfb = 0;
    return false;
}

}  // namespace texmap::test
