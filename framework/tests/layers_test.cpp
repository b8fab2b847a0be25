// The layers point one way: framework <- labs <- autograder <- bench <- app.
// Every include of ours names its header from the repository's top
// ("autograder/plan.h"), so it says its layer, and a file includes only
// headers of its own layer or one below: framework/ can be read, built and
// tested without the grader or the program on top.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kLayers = {"framework", "labs", "autograder", "bench", "app"};

// The layer an include names by its first folder, or -1 for none of ours.
int layerOf(const std::string& include) {
    std::string first = include.substr(0, include.find('/'));
    for (size_t l = 0; l < kLayers.size(); ++l)
        if (first == kLayers[l]) return int(l);
    return -1;
}

// "path:line includes X: ..." for each include that points up or names a
// header of ours by its bare name.
std::vector<std::string> problems(const std::string& file, int layer, std::istream& in) {
    static const std::regex include("^\\s*#\\s*include\\s+\"([^\"]+)\"");
    std::vector<std::string> out;
    int n = 0;
    for (std::string line; std::getline(in, line);) {
        ++n;
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string name = m[1].str();
        const int target = layerOf(name);
        const std::string at = file + ":" + std::to_string(n) + " includes \"" + name + "\": ";
        if (target < 0 && name.rfind("glad/", 0) != 0)
            out.push_back(at + "name our headers from the repository's top (\"framework/...\")");
        else if (target > layer)
            out.push_back(at + "a header of " + kLayers[size_t(target)] + "/, a layer above " + kLayers[size_t(layer)] +
                          "/");
        else if (target >= 0 && !fs::exists(std::string(TEXMAP_SOURCE_DIR) + "/" + name))
            out.push_back(at + "no such header");
    }
    return out;
}

TEST(Layers, NoIncludePointsUpAndEachNamesItsLayer) {
    int files = 0;
    for (size_t l = 0; l < kLayers.size(); ++l) {
        const std::string folder = std::string(TEXMAP_SOURCE_DIR) + "/" + kLayers[l];
        if (!fs::is_directory(folder)) continue;  // bench/ stays in the instructor's repository
        for (const auto& e : fs::recursive_directory_iterator(folder)) {
            std::string ext = e.path().extension().string(), path = e.path().string();
            if ((ext != ".h" && ext != ".cpp") || path.find("/glad/") != std::string::npos) continue;
            files++;
            std::ifstream in(e.path());
            for (const std::string& p : problems(path, int(l), in)) ADD_FAILURE() << p;
        }
    }
    EXPECT_GT(files, 100);
}

TEST(Layers, TheCheckSeesABackEdgeAndABareName) {
    std::istringstream up("#include \"autograder/grader.h\"\n"), bare("#include \"plan.h\"\n"),
        fine("#include \"framework/lab.h\"\n#include \"glad/gl.h\"\n#include <vector>\n");
    EXPECT_EQ(problems("framework/x.cpp", 0, up).size(), 1u);
    EXPECT_EQ(problems("autograder/x.cpp", 2, bare).size(), 1u);
    EXPECT_TRUE(problems("bench/x.cpp", 3, fine).empty());
}

}  // namespace
