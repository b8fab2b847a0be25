// The layers point one way: framework <- labs <- autograder <- app. A file
// includes only headers of its own layer or one below, so framework/ can be
// read, built and tested without the grader or the program on top.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kLayers = {"framework", "labs", "autograder", "app"};

// Header name -> the layers that have a header of that name.
std::map<std::string, std::set<size_t>> headers() {
    std::map<std::string, std::set<size_t>> out;
    for (size_t l = 0; l < kLayers.size(); ++l)
        for (const auto& e : fs::recursive_directory_iterator(std::string(TEXMAP_SOURCE_DIR) + "/" + kLayers[l]))
            if (e.path().extension() == ".h") out[e.path().filename().string()].insert(l);
    return out;
}

TEST(Layers, NoIncludePointsUp) {
    auto known = headers();
    const std::regex include("^\\s*#\\s*include\\s+\"([^\"]+)\"");
    int files = 0;
    for (size_t l = 0; l < kLayers.size(); ++l)
        for (const auto& e : fs::recursive_directory_iterator(std::string(TEXMAP_SOURCE_DIR) + "/" + kLayers[l])) {
            std::string ext = e.path().extension().string();
            if (ext != ".h" && ext != ".cpp") continue;
            files++;
            std::ifstream in(e.path());
            int n = 0;
            for (std::string line; std::getline(in, line);) {
                ++n;
                std::smatch m;
                if (!std::regex_search(line, m, include)) continue;
                std::string name = fs::path(m[1].str()).filename().string();
                auto it = known.find(name);
                if (it == known.end()) continue;  // generated (glad) or third-party
                // The lowest layer that has the header is the one meant.
                size_t target = *it->second.begin();
                EXPECT_LE(target, l) << e.path().string() << ":" << n << " includes " << name << " from "
                                     << kLayers[target] << "/, a layer above " << kLayers[l] << "/";
            }
        }
    EXPECT_GT(files, 50);
}

TEST(Layers, TheCheckSeesABackEdge) {
    // The same reading on a made-up line: a framework file including the grader.
    const std::regex include("^\\s*#\\s*include\\s+\"([^\"]+)\"");
    std::smatch m;
    std::string line = "#include \"grader.h\"";
    ASSERT_TRUE(std::regex_search(line, m, include));
    auto known = headers();
    ASSERT_TRUE(known.count(m[1].str()));
    EXPECT_GT(*known[m[1].str()].begin(), 0u) << "grader.h should be found above framework/";
}

}  // namespace
