#include "framework/tests/test_util.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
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
    // A display number of our own, away from :0 where a desktop may live
    // and from :99 up where xvfb-run starts; if it is taken, the next one.
    for (int attempt = 0; attempt < 16; ++attempt) {
        int n = 200 + (getpid() + attempt) % 100;
        if (startXvfb(n)) return true;
    }
    return false;
}

// Holds display number n for this process: two test processes that pick
// the same number would otherwise start two servers on it, and the loser
// can take the winner's socket with it as it exits. The lock is held
// until the process ends (the descriptor is never closed).
static bool reserve(int n) {
    std::string path = (std::filesystem::temp_directory_path() / ("texmap-display-" + std::to_string(n))).string();
    int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return false;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
    close(fd);
    return false;
}

// True once the server at /tmp/.X11-unix/X<n> answers a connection setup
// with success: a socket file alone can belong to a server still starting,
// or to one that is gone.
static bool answers(int n) {
    int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return false;
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "/tmp/.X11-unix/X%d", n);
    timeval wait{2, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
    bool ok = false;
    // The setup request: little-endian, protocol 11.0, no authorisation.
    const unsigned char request[12] = {'l', 0, 11, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    unsigned char reply = 0;
    if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
        write(fd, request, sizeof request) == ssize_t(sizeof request) && read(fd, &reply, 1) == 1)
        ok = reply == 1;
    close(fd);
    return ok;
}

// Starts Xvfb on display :n and waits until it answers. Not -displayfd:
// some Xvfb builds fail to write to an inherited pipe when run under ctest.
static bool startXvfb(int n) {
    if (!reserve(n)) return false;  // another test process has it
    std::string display = ":" + std::to_string(n);
    std::string lockFile = "/tmp/.X" + std::to_string(n) + "-lock";
    // A server we did not start (a desktop, xvfb-run, a left-over) owns it.
    if (std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n)) || std::filesystem::exists(lockFile))
        return false;
    xvfb = fork();
    if (xvfb == 0) {
        int null = open("/dev/null", O_WRONLY);
        dup2(null, 1), dup2(null, 2);
        // -noreset: by default an X server resets when its last client
        // leaves, and a client that connects during the reset is refused
        // ("Failed to open display"); a test's xdotool polls come and go
        // while the window it waits for is still connecting.
        execlp("Xvfb", "Xvfb", display.c_str(), "-screen", "0", "1024x768x24", "-nolisten", "tcp", "-noreset",
               static_cast<char*>(nullptr));
        _exit(127);
    }
    // Ours only when the lock names our Xvfb as well as answering.
    auto ours = [&] {
        std::ifstream lock(lockFile);
        long pid = 0;
        return bool(lock >> pid) && pid == long(xvfb);
    };
    for (int waited = 0; waited < 200; ++waited) {           // up to 20 s on a loaded machine
        if (waitpid(xvfb, nullptr, WNOHANG) == xvfb) break;  // it exited: display taken
        if (ours() && answers(n)) {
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
