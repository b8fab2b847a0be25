// texmap new-lab: the skeleton it writes builds, grades (the solution full
// marks, the stub none) and is a complete task index, in a copy of this
// repository that the test deletes again; and a bad request writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "autograder/new_lab.h"
#include "autograder/tests/grader_test_util.h"
#include "framework/error.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = TEXMAP_SOURCE_DIR;

// The repository as a fresh clone has it: no build, no screenshots, no history.
void copyRepository(const fs::path& to) {
    const std::set<std::string> leaveOut = {".git", "build", "screenshots", "out"};
    for (const auto& e : fs::directory_iterator(kRoot))
        if (!leaveOut.count(e.path().filename().string()))
            fs::copy(e.path(), to / e.path().filename(), fs::copy_options::recursive | fs::copy_options::copy_symlinks);
}

std::vector<std::string> filesUnder(const fs::path& root) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file()) out.push_back(fs::relative(e.path(), root).string());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(NewLab, WritesALabThatBuildsGradesAndListsAsComplete) {
    test::TempDir dir;
    const fs::path repo = fs::path(dir.path) / "repo";
    fs::create_directories(repo);
    copyRepository(repo);
    const std::string in = "cd " + repo.string() + " && TEXMAP_SKIP_INSTALL=1 TEXMAP_ROOT=" + repo.string() + " ";
    ASSERT_EQ(test::run(in + TEXMAP_BINARY + " new-lab 05-tiles > new.log 2>&1"), 0)
        << test::readFile((repo / "new.log").string());
    std::string log = test::readFile((repo / "new.log").string());
    for (const char* f :
         {"labs/05-tiles/lab.cpp", "labs/05-tiles/tiles.glsl", "solutions/05-tiles/tiles.glsl",
          "autograder/suites/05-tiles.cpp", "autograder/reference/05-tiles.cpp", "autograder/plans/05-tiles.toml",
          "docs/labs/05-tiles.md", "docs/figures/05-tiles/render.sh"}) {
        EXPECT_TRUE(fs::is_regular_file(repo / f)) << f;
        EXPECT_NE(log.find(std::string("wrote ") + f), std::string::npos) << f;
    }
    // The commands it prints, in its order: the build takes the new C++ in.
    ASSERT_EQ(test::run(in + "./texmap build > build.log 2>&1"), 0) << test::readFile((repo / "build.log").string());
    const std::string texmap = in + "build/release/texmap ";
    ASSERT_EQ(test::run(texmap + "goldens --lab 05-tiles > goldens.log 2>&1"), 0)
        << test::readFile((repo / "goldens.log").string());
    EXPECT_TRUE(fs::is_regular_file(repo / "autograder/golden/05-tiles/tiles.png"));
    ASSERT_EQ(test::run(in + "bash docs/figures/05-tiles/render.sh > figures.log 2>&1"), 0)
        << test::readFile((repo / "figures.log").string());
    EXPECT_TRUE(fs::is_regular_file(repo / "docs/figures/05-tiles/tiles-step1.png"));

    auto grade = [&](const std::string& which) {
        EXPECT_EQ(test::run(texmap + "grade " + which + " --lab 05-tiles --format json > grade.json 2> grade.log"), 0)
            << test::readFile((repo / "grade.log").string());
        return nlohmann::json::parse(test::readFile((repo / "grade.json").string()));
    };
    nlohmann::json solution = grade("--solution"), stub = grade("");
    double max = 0;
    for (const auto& t : solution["tests"]) max += t["max_score"].get<double>();
    EXPECT_GE(solution["tests"].size(), 2u);  // the function test and the image test
    EXPECT_GT(max, 0);
    EXPECT_DOUBLE_EQ(solution["score"].get<double>(), max) << solution.dump(1);
    EXPECT_EQ(stub["score"].get<double>(), 0) << stub.dump(1);
    // The stub is seen as one: not written yet, rather than wrong.
    EXPECT_NE(stub.dump().find("not written yet"), std::string::npos) << stub.dump(1);

    ASSERT_EQ(test::run(texmap + "tasks 05-tiles > tasks.log 2>&1"), 0)
        << test::readFile((repo / "tasks.log").string());
    std::string tasks = test::readFile((repo / "tasks.log").string());
    EXPECT_EQ(tasks.find("MISSING"), std::string::npos) << tasks;
    EXPECT_NE(tasks.find("L5.1  tiledLookup  labs/05-tiles/tiles.glsl"), std::string::npos) << tasks;
    EXPECT_NE(tasks.find("mistakes  tiles-divided"), std::string::npos) << tasks;
    // TempDir removes the copy, the new lab with it.
}

TEST(NewLab, RefusesABadIdATakenNumberOrAFileAlreadyThereAndWritesNothing) {
    test::TempDir dir;
    const fs::path root = dir.path;
    fs::create_directories(root / "docs/templates");
    fs::copy(kRoot + "/docs/templates/new-lab", root / "docs/templates/new-lab", fs::copy_options::recursive);
    fs::create_directories(root / "labs/03-mirror");
    const std::vector<std::string> before = filesUnder(root);
    auto refused = [&](const NewLab& lab, const std::string& says) {
        try {
            writeNewLab(root.string(), lab);
            ADD_FAILURE() << lab.id << " was accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
        EXPECT_EQ(filesUnder(root), before) << lab.id << " wrote something";
    };
    refused({"5-tiles", ""}, "not a lab id");
    refused({"05-Tiles", ""}, "not a lab id");
    refused({"05-tiles/../x", ""}, "not a lab id");
    refused({"00-tiles", ""}, "start at 01");
    refused({"03-shadows", ""}, "lab 03 exists already");
    // One file of the set already there (an instructor's own handout): nothing else is written either.
    fs::create_directories(root / "docs/labs");
    std::ofstream(root / "docs/labs/05-tiles.md") << "mine\n";
    const std::vector<std::string> withHandout = filesUnder(root);
    try {
        writeNewLab(root.string(), {"05-tiles", ""});
        ADD_FAILURE() << "accepted over an existing handout";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("docs/labs/05-tiles.md"), std::string::npos) << e.what();
    }
    EXPECT_EQ(filesUnder(root), withHandout);
    EXPECT_EQ(test::readFile((root / "docs/labs/05-tiles.md").string()), "mine\n");

    // Accepted: every placeholder filled, in names and in text.
    std::vector<std::string> wrote = writeNewLab(root.string(), {"06-light-maps", "Light maps"});
    EXPECT_FALSE(wrote.empty());
    for (const std::string& f : wrote) {
        EXPECT_EQ(f.find('@'), std::string::npos) << f;
        EXPECT_EQ(test::readFile((root / f).string()).find('@'), std::string::npos) << f;
    }
    EXPECT_TRUE(fs::is_regular_file(root / "labs/06-light-maps/light_maps.glsl"));
    EXPECT_NE(test::readFile((root / "labs/06-light-maps/light_maps.glsl").string()).find("TODO(L6.1)"),
              std::string::npos);
    EXPECT_NE(test::readFile((root / "labs/06-light-maps/lab.cpp").string()).find("\"Light maps\""), std::string::npos);
}

}  // namespace
}  // namespace texmap
