// The task index: every task of every lab has its stub function, handout
// heading, plan entries, suite (where it has a function test) and known
// mistakes, all under one id; and a missing part is reported.
#include "autograder/tasks.h"

#include <gtest/gtest.h>

#include "autograder/tests/grader_test_util.h"

namespace texmap {
namespace {

TEST(Tasks, EveryTaskOfEveryLabIsWhole) {
    int tasks = 0;
    for (const Lab& lab : allLabs()) {
        for (const std::string& problem : taskIndexProblems(lab)) ADD_FAILURE() << problem;
        for (const Task& t : taskIndex(lab)) {
            tasks++;
            EXPECT_GT(t.line, 0) << t.id;
            EXPECT_NE(t.section.find("TODO(" + t.id + ")"), std::string::npos) << t.id;
        }
    }
    EXPECT_GE(tasks, 10);
}

TEST(Tasks, IndexFindsEachPartOfATask) {
    std::vector<Task> index = taskIndex(findLab("01-filters"));
    ASSERT_FALSE(index.empty());
    const Task& wrap = index.front();
    EXPECT_EQ(wrap.id, "L1.1");
    EXPECT_EQ(wrap.function, "wrapIndex");
    EXPECT_EQ(wrap.file, "labs/01-filters/filters.glsl");
    EXPECT_EQ(wrap.suite, "int wrapIndex(int i, int size, int mode)");
    EXPECT_NE(std::find(wrap.tests.begin(), wrap.tests.end(), "function:wrapIndex"), wrap.tests.end());
    EXPECT_NE(std::find(wrap.mistakes.begin(), wrap.mistakes.end(), "clamp-for-repeat"), wrap.mistakes.end());
}

TEST(Tasks, AMissingOrStrayIdIsReported) {
    // A plan whose entries name no task, a task no stub tags, and a task
    // whose suite says otherwise.
    test::PrivateRoot root("01-filters", R"(lab = "01-filters"
[[function]]
name = "wrapIndex"
task = "L1.2"
[[image]]
scene = "plane"
task = "L1.9"
[[image]]
scene = "closeup"
)");
    std::vector<std::string> problems = taskIndexProblems(findLab("01-filters"));
    auto has = [&](const std::string& text) {
        for (const auto& p : problems)
            if (p.find(text) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(has("image:closeup names no task"));
    EXPECT_TRUE(has("names L1.9, which no stub tags"));
    EXPECT_TRUE(has("says L1.2 but its suite says L1.1"));
    EXPECT_TRUE(has("L1.4 (levelOfDetail): no plan entry names it"));
}

TEST(Tasks, AContractSplitsIntoSentencesAndFormulas) {
    std::vector<ContractSentence> c = contractSentences({"Longitude of pModel, y up:", "  u = atan(x, z) / (2 pi)",
                                                         "Normalize first; clamp anyway. At a pole", "return u = 0."},
                                                        40);
    ASSERT_EQ(c.size(), 5u);
    EXPECT_EQ(c[0].text, "Longitude of pModel, y up:");
    EXPECT_EQ(c[1].text, "u = atan(x, z) / (2 pi)");
    EXPECT_EQ(c[1].line, 41);
    EXPECT_EQ(c[2].text, "Normalize first;");
    EXPECT_EQ(c[3].text, "clamp anyway.");
    EXPECT_EQ(c[4].text, "At a pole return u = 0.");
    EXPECT_EQ(c[4].line, 42) << "a sentence is placed where it starts";
}

TEST(Tasks, AClauseNoGroupQuotesAndAQuoteOfNoClauseAreReported) {
    Task t;
    t.id = "L1.1", t.file = "labs/01-filters/filters.glsl";
    t.contract =
        contractSentences({"Must be right for negative i and for i >= size. For CLAMP_TO_BORDER return -1."}, 18);
    TestSpec s;
    s.kind = "function", s.name = "wrapIndex", s.task = "L1.1";
    s.groups = {CaseGroup{"negative i", 1, true, "", {"Must be right for negative i", "i < -size"}, 0}};
    std::vector<std::string> problems = contractProblems(t, {s});
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].rfind("labs/01-filters/filters.glsl:18: L1.1's contract says \"For CLAMP_TO_BORDER", 0), 0u)
        << problems[0];
    EXPECT_NE(problems[1].find("group \"negative i\" quotes \"i < -size\""), std::string::npos) << problems[1];
    s.advice = {"For CLAMP_TO_BORDER"};
    s.groups[0].contract.pop_back();
    EXPECT_TRUE(contractProblems(t, {s}).empty()) << "advice accounts for a sentence too";
}

TEST(Tasks, TaskIdsHaveOneForm) {
    EXPECT_TRUE(isTaskId("L1.3"));
    EXPECT_TRUE(isTaskId("L12.10"));
    for (const char* bad : {"", "L1", "1.3", "l1.3", "L1.3 ", "L1.x"}) EXPECT_FALSE(isTaskId(bad)) << bad;
}

}  // namespace
}  // namespace texmap
