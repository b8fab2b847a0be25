#include "plan.h"

#include <gtest/gtest.h>

#include "error.h"
#include "lab.h"
#include "test_util.h"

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
    expectError("lab = \"x\"\n[[image]]\nscene = \"a\"\nvisibility = \"secret\"\n", "2:1");
    expectError("lab = \"x\"\n[[function]]\npoints = 1\n", "2:1");
    expectError("[[image]]\nscene = \"a\"\n", "");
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
