#include "framework/lab.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "framework/error.h"
#include "framework/files.h"

namespace texmap {

static std::vector<Lab>& registry() {
    static std::vector<Lab> labs;
    return labs;
}

bool registerLab(Lab lab) {
    auto& labs = registry();
    labs.push_back(std::move(lab));
    std::sort(labs.begin(), labs.end(), [](const Lab& a, const Lab& b) { return a.id < b.id; });
    return true;
}

const std::vector<Lab>& allLabs() {
    return registry();
}

const Lab& findLab(const std::string& id) {
    std::string known;
    for (const Lab& lab : registry()) {
        std::string number = lab.id.substr(0, 2), name = lab.id.substr(3);
        if (id == lab.id || id == number || id == name || id == std::to_string(std::atoi(number.c_str()))) return lab;
        known += " " + lab.id;
    }
    throw Error("no lab '" + id + "' (labs:" + known + ")");
}

double placeholderShare(const Image& image) {
    long magenta = 0, all = 0;
    float p[4] = {0, 0, 0, 1};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x, ++all) {
            image.get(x, y, p, 4);
            if (p[0] > 0.9f && p[1] < 0.1f && p[2] > 0.9f) magenta++;
        }
    return all ? double(magenta) / double(all) : 0;
}

std::string projectRoot() {
    const char* root = std::getenv("TEXMAP_ROOT");
    return root && *root ? root : TEXMAP_SOURCE_DIR;
}

std::string Lab::folder() const {
    return projectRoot() + "/labs/" + id;
}

std::string Lab::scenePath(const std::string& name) const {
    std::error_code ec;
    if (std::filesystem::is_regular_file(name, ec)) return name;
    return folder() + "/scenes/" + name + (name.size() > 5 && name.substr(name.size() - 5) == ".toml" ? "" : ".toml");
}

int Lab::stepFor(const Scene& scene, int wanted) const {
    int step = wanted > 0 ? wanted : scene.step ? scene.step : lastStep();
    if (step < 1 || step > lastStep())
        throw Error(where(scene.path) + "step " + std::to_string(step) + " out of range: lab " + id +
                    " has steps 1 to " + std::to_string(lastStep()));
    return step;
}

float Specialization::param(const std::string& name) const {
    auto it = params ? params->find(name) : std::map<std::string, float>::const_iterator();
    return params && it != params->end() ? it->second : 0.0f;
}

std::string Lab::definesFor(const Specialization& s) const {
    return "#define STEP " + std::to_string(s.step) + "\n" + (defines ? defines(s) : "");
}

bool Lab::samplesWithHardware(int step, const std::string& texture) const {
    if (step < 1 || step > lastStep()) return true;
    const auto& list = steps[size_t(step - 1)].hardware;
    return std::find(list.begin(), list.end(), texture) != list.end();
}

ProgramFiles Lab::programFiles(const std::string& dir) const {
    ProgramFiles files;
    files.vertex = {folder() + "/lab.vert"};
    for (const auto& f : libraryFiles) files.fragment.push_back(folder() + "/" + f);
    for (const auto& f : borrowedFiles) files.fragment.push_back(borrowedPath(dir, f));
    for (const auto& f : studentFiles) files.fragment.push_back(dir + "/" + f);
    files.fragment.push_back(folder() + "/lab.frag");
    return files;
}

std::string Lab::borrowedPath(const std::string& dir, const std::string& borrowed) const {
    namespace fs = std::filesystem;
    // "labs/04-diamond/" and "." name the folder too: its parent is the lab root.
    fs::path folder = fs::absolute(dir).lexically_normal();
    if (!folder.has_filename()) folder = folder.parent_path();
    // Beside it first, as a submission is searched; then a staged copy in the folder itself.
    fs::path beside = folder.parent_path() / borrowed;
    fs::path own = folder / fs::path(borrowed).filename();
    return (fs::exists(beside) || !fs::exists(own) ? beside : own).string();
}

std::vector<ShaderFile> Lab::functionFiles(const std::string& dir) const {
    ProgramFiles files = programFiles(dir);
    files.fragment.pop_back();  // lab.frag: the caller brings its own main
    std::vector<ShaderFile> read;
    for (const auto& path : files.fragment) read.push_back({path, readTextFile(path)});
    return read;
}

std::string sceneShowingStep(const Lab& lab, int step) {
    namespace fs = std::filesystem;
    std::vector<std::string> named;
    for (const auto& e : fs::directory_iterator(lab.folder() + "/scenes"))
        if (e.path().extension() == ".toml" && loadScene(e.path().string()).step == step)
            named.push_back(e.path().stem().string());
    std::sort(named.begin(), named.end());
    return named.empty() || std::count(named.begin(), named.end(), lab.firstScene) ? lab.firstScene : named.front();
}

std::string shaderDir(const Lab& lab, bool solution, const std::string& shaders) {
    namespace fs = std::filesystem;
    if (!shaders.empty()) {
        if (!fs::is_directory(shaders)) throw Error(where(shaders) + "no such folder");
        // A submission holds lab folders; a single lab's folder holds files.
        fs::path nested = fs::path(shaders) / lab.id;
        return fs::is_directory(nested) ? nested.string() : shaders;
    }
    std::string dir = projectRoot() + (solution ? "/solutions/" : "/labs/") + lab.id;
    if (solution && !fs::is_directory(dir))
        throw Error(where(dir) +
                    "no such folder: this copy has no solutions (a student copy has none); "
                    "use your own files in labs/, or --shaders DIR");
    return dir;
}

void checkStudentFiles(const Lab& lab, const std::string& dir) {
    std::vector<std::string> paths;
    for (const std::string& f : lab.borrowedFiles) paths.push_back(lab.borrowedPath(dir, f));
    for (const std::string& f : lab.studentFiles) paths.push_back(dir + "/" + f);
    for (const std::string& path : paths) {
        std::string why = studentFileProblem(path);
        if (!why.empty() && why != "does not exist")
            throw Error(where(path) + why + " (the grader refuses such a file, so it is not run here either)");
    }
}

}  // namespace texmap
