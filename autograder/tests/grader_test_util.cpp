#include "autograder/tests/grader_test_util.h"

#include "autograder/result_formats.h"
#include "framework/error.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace texmap::test {

namespace fs = std::filesystem;

void plantLab(const std::string& dir, const std::string& lab, bool solution,
              const std::function<void(std::string&)>& edit) {
    const Lab& l = findLab(lab);
    fs::create_directories(dir + "/" + lab);
    for (const auto& f : l.studentFiles) {
        // From this source tree, whatever TEXMAP_ROOT a private root has set.
        std::string text =
            readFile(std::string(TEXMAP_SOURCE_DIR) + (solution ? "/solutions/" : "/labs/") + lab + "/" + f);
        if (text.empty()) throw Error("no " + lab + "/" + f + " to plant");
        if (edit) edit(text);
        std::ofstream(dir + "/" + lab + "/" + f) << text;
    }
}

PrivateRoot::PrivateRoot(const std::string& lab, const std::string& planText) {
    std::string real = TEXMAP_SOURCE_DIR;
    fs::create_directories(dir.path + "/autograder/plans");
    fs::create_directory_symlink(real + "/labs", dir.path + "/labs");
    for (const char* sub : {"golden", "mistakes"})
        fs::create_directory_symlink(real + "/autograder/" + sub, dir.path + "/autograder/" + sub);
    dir.file("autograder/plans/" + lab + ".toml", planText);
    setenv("TEXMAP_ROOT", dir.path.c_str(), 1);
}

PrivateRoot::~PrivateRoot() {
    unsetenv("TEXMAP_ROOT");
}

bool backendWorksInChild(Backend backend) {
    pid_t pid = fork();
    if (pid == 0) _exit(probeBackend(backend).available ? 0 : 1);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

int run(const std::string& command) {
    int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines(const std::string& path) {
    std::vector<std::string> out;
    std::ifstream in(path);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::string said(const TestResult& t) {
    return testText(t, 2);
}

const TestResult& byId(const GradeResult& r, const std::string& id) {
    for (const auto& t : r.tests)
        if (t.id == id) return t;
    throw Error("no test " + id);
}

}  // namespace texmap::test
