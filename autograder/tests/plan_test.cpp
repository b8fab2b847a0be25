#include "autograder/plan.h"

#include <gtest/gtest.h>

#include "framework/error.h"
#include "framework/lab.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

TEST(Plan, ReadsTestsWithTheirBoundsAndVisibility) {
    test::TempDir dir;
    std::string path = dir.file("p.toml", R"(lab = "01-filters"
time_limit = 4
[[image]]
scene = "plane"
step = 3
points = 2
fail = 0.05
visibility = "hidden"
[[function]]
name = "wrapIndex"
tolerance = 0.5
)");
    TestPlan plan = loadPlan(path);
    ASSERT_EQ(plan.tests.size(), 2u);
    EXPECT_EQ(plan.tests[0].id(), "image:plane@3");
    EXPECT_EQ(plan.tests[0].timeLimit, 4);
    EXPECT_EQ(plan.tests[0].fail, 0.05);
    EXPECT_FALSE(plan.tests[0].isPublic());
    EXPECT_EQ(plan.tests[1].tolerance, 0.5);
    EXPECT_EQ(plan.maxScore(), 3);
}

TEST(Plan, RejectsUnknownKeysAndBadValuesWithTheirLine) {
    test::TempDir dir;
    auto expectError = [&](const std::string& text, const std::string& where) {
        std::string path = dir.file("bad.toml", text);
        try {
            loadPlan(path);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path + ":" + where), std::string::npos) << e.what();
        }
    };
    expectError("lab = \"x\"\n[[image]]\nscene = \"a\"\npoints = 1\nponts = 2\n", "5:1");
    expectError("lab = \"x\"\n[[image]]\nscene = \"a\"\nvisibility = \"secret\"\n", "4:14");
    expectError("lab = \"x\"\n[[function]]\npoints = 1\n", "2:1");
    expectError("[[image]]\nscene = \"a\"\n", "");
}

// One plan per kind of mistake an instructor makes in one: each is named
// by file:line:column, never read as a default.
TEST(Plan, EveryKindOfBadValueIsRefusedWhereItIs) {
    test::TempDir dir;
    struct Bad {
        const char* text;
        const char* where;
        const char* says;
    };
    const Bad bad[] = {
        {"lab = \"x\"\n[[image]]\nscene = \"a\"\npoints = \"2\"\n", "4:10", "points must be a number"},
        {"lab = \"x\"\n[[image]]\nscene = \"a\"\nstep = 1.5\n", "4:8", "step must be an integer"},
        {"lab = \"x\"\n[[image]]\nscene = \"a\"\ntolerance = 0.1\n", "4:1", "unknown key 'image.tolerance'"},
        {"lab = \"x\"\n[[function]]\nname = \"f\"\nfail = 0.1\n", "4:1", "unknown key 'function.fail'"},
        {"lab = \"x\"\nlabs = \"y\"\n", "2:1", "unknown key 'labs'"},
        {"lab = \"x\"\n[[rule]]\nname = \"r\"\nfunctions = [\"f\"]\nforbid = [\"reflect\"]\nwhy = \"w\"\nwho = 1\n",
         "7:1", "unknown key 'rule.who'"},
        {"lab = \"x\"\n[[rule]]\nname = \"r\"\nfunctions = [\"f\"]\nforbid = [\"reflct\"]\n", "5:10", "no built-in"},
        {"lab = \"x\"\n[[function]]\nname = \"f\"\n[[function.group]]\nname = \"g\"\nshare = 1\nstif = true\n", "7:1",
         "unknown key 'group.stif'"},
        {"lab = \"x\"\n[[image]]\nscene = \"a\"\ntime_limit = 0\n", "4:14", "out of range"},
        {"lab = \"x\"\n[[image]]\nscene = \"a\"\nfailpercent = true\n", "4:15", "must be a number"},
        {"lab = \"x\"\n[[image]]\nscene = \"a\"\nuses = \"L1.1\"\n", "4:8", "must be an array of strings"},
        {"lab = \"x\"\nimage = 3\n", "2:9", "must be written [[image]]"},
        {"lab = 3\n", "1:7", "lab must be a string"},
    };
    for (const Bad& b : bad) {
        std::string path = dir.file("bad.toml", b.text);
        try {
            loadPlan(path);
            ADD_FAILURE() << "accepted: " << b.text;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path + ":" + b.where + ": "), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(b.says), std::string::npos) << e.what();
        }
    }
}

TEST(Plan, EveryLabHasAPlanAHandoutScenesAndASolution) {
    std::string root = TEXMAP_SOURCE_DIR;
    for (const Lab& lab : allLabs()) {
        EXPECT_NO_THROW(loadPlan(planPath(root, lab.id))) << lab.id;
        EXPECT_TRUE(std::filesystem::is_regular_file(root + "/docs/labs/" + lab.id + ".md")) << lab.id;
        EXPECT_TRUE(std::filesystem::is_directory(root + "/labs/" + lab.id + "/scenes")) << lab.id;
        for (const auto& f : lab.studentFiles)
            EXPECT_TRUE(std::filesystem::is_regular_file(root + "/solutions/" + lab.id + "/" + f))
                << lab.id << "/" << f;
    }
    EXPECT_GE(allLabs().size(), 2u);
}

}  // namespace
}  // namespace texmap
