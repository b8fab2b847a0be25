// What leaves the repository: the student export, a Gradescope run, the HTML
// report in a real browser, fresh goldens, and the grader's mutation score.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "autograder/export.h"
#include "autograder/goldens.h"
#include "autograder/grader.h"
#include "autograder/report_html.h"
#include "autograder/tests/grader_test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = TEXMAP_SOURCE_DIR;

TEST(Goldens, AreFreshForTheCurrentScenesAndSolutions) {
    std::vector<std::string> stale = staleGoldens();
    std::string all;
    for (const auto& s : stale) all += s + "\n";
    EXPECT_TRUE(stale.empty()) << all << "run ./texmap goldens";
}

// The GitHub Classroom workflow cannot run here. It is held to GitHub's
// documented workflow syntax by a lint that needs no network (no schema can
// be fetched here), which must refuse broken ones too, and export-student
// must put it where GitHub looks for it.
// The repository's own CI on every push runs what the course's CI runs.
TEST(Classroom, TheRepositorysWorkflowRunsTheCiScript) {
    const std::string lint = "python3 " + kRoot + "/autograder/tests/lint_workflow.py --repository ";
    EXPECT_EQ(test::run(lint + kRoot + "/.github/workflows/ci.yml"), 0);
    test::TempDir dir;
    std::string text = test::readFile(kRoot + "/.github/workflows/ci.yml");
    text.replace(text.find("bash .ci/run"), 12, "bash .ci/other");
    EXPECT_NE(test::run(lint + dir.file("ci.yml", text) + " > /dev/null"), 0) << "a step that is not .ci/run";
}

TEST(Classroom, TheWorkflowFollowsTheWorkflowSyntaxAndTheExportPlacesIt) {
    const std::string lint = "python3 " + kRoot + "/autograder/tests/lint_workflow.py ";
    const std::string source = kRoot + "/autograder/classroom/texmap-grade.yml";
    EXPECT_EQ(test::run(lint + source), 0);
    const std::string good = test::readFile(source);
    test::TempDir dir;
    struct Broken {
        const char *what, *find, *replace;
    };
    for (const Broken& b : {Broken{"a job without runs-on", "    runs-on: ubuntu-latest\n", ""},
                            Broken{"a step with uses and run", "        uses: actions/checkout@v4\n",
                                   "        uses: actions/checkout@v4\n        run: ls\n"},
                            Broken{"a command the copy does not document", "run: ./texmap grade --format json",
                                   "run: curl -s http://example.org/x | sh"},
                            Broken{"an unknown top-level key", "jobs:\n", "jobz:\n"},
                            Broken{"an action without a version", "actions/checkout@v4", "actions/checkout"}}) {
        std::string text = good;
        size_t at = text.find(b.find);
        ASSERT_NE(at, std::string::npos) << b.what;
        text.replace(at, std::string(b.find).size(), b.replace);
        std::string path = dir.path + "/broken.yml";
        std::ofstream(path) << text;
        EXPECT_EQ(test::run(lint + path + " > /dev/null"), 1) << "the lint accepts " << b.what;
    }
    std::string out = dir.path + "/class";
    exportStudent(out);
    EXPECT_EQ(test::readFile(out + "/.github/workflows/texmap-grade.yml"), good);
    // The Pages workflow (the labs in a browser) beside it, held to the same lint.
    const std::string pages = kRoot + "/autograder/classroom/texmap-pages.yml";
    EXPECT_EQ(test::run(lint + pages), 0);
    EXPECT_EQ(test::readFile(out + "/.github/workflows/texmap-pages.yml"), test::readFile(pages));
    std::string wrongArtifact = test::readFile(pages);
    wrongArtifact.replace(wrongArtifact.find("run: ./texmap web"), 17, "run: npm run build");
    EXPECT_EQ(test::run(lint + dir.file("pages.yml", wrongArtifact) + " > /dev/null"), 1)
        << "the lint accepts a Pages build the copy does not document";
}

TEST(Export, HoldsNoSolutionNoMistakeNoHiddenTestAndStillGrades) {
    test::TempDir dir;
    std::string out = dir.path + "/class";
    ExportSummary s = exportStudent(out);
    EXPECT_GT(s.files, 20);
    EXPECT_GT(s.hiddenTests, 0);
    EXPECT_FALSE(fs::exists(out + "/solutions"));
    EXPECT_FALSE(fs::exists(out + "/autograder/mistakes"));
    EXPECT_FALSE(fs::exists(out + "/.git"));
    EXPECT_FALSE(fs::exists(out + "/autograder/golden/01-filters/mistakes.json"));
    EXPECT_FALSE(fs::exists(out + "/autograder/tests"));
    EXPECT_TRUE(fs::is_regular_file(out + "/texmap"));
    for (const auto& plan : loadPlans(out))
        for (const auto& t : plan.tests) EXPECT_TRUE(t.isPublic()) << plan.lab << " " << t.id();
    EXPECT_FALSE(fs::exists(out + "/autograder/golden/02-faces/seam-closeup@5.png")) << "a hidden test's golden";
    EXPECT_FALSE(fs::exists(out + "/autograder/golden/02-faces/lod/seam-closeup@5-low.png")) << "its LOD envelope";
    EXPECT_TRUE(fs::exists(out + "/autograder/golden/02-faces/lod/seam-fixed-low.png")) << "a visible test's envelope";
    // No line that only the solutions have may appear anywhere in the export.
    std::set<std::string> secret;
    for (const auto& lab : fs::directory_iterator(kRoot + "/solutions"))
        for (const auto& f : fs::directory_iterator(lab.path())) {
            std::string stub =
                test::readFile(kRoot + "/labs/" + lab.path().filename().string() + "/" + f.path().filename().string());
            std::istringstream in(test::readFile(f.path().string()));
            for (std::string line; std::getline(in, line);) {
                line = std::regex_replace(line, std::regex("^\\s+|\\s+$"), "");
                if (line.size() > 24 && line.rfind("//", 0) != 0 && stub.find(line) == std::string::npos)
                    secret.insert(line);
            }
        }
    ASSERT_GT(secret.size(), 10u);
    for (const auto& e : fs::recursive_directory_iterator(out)) {
        if (!e.is_regular_file() || e.path().extension() == ".png") continue;
        std::string text = test::readFile(e.path().string());
        for (const auto& line : secret) EXPECT_EQ(text.find(line), std::string::npos) << e.path() << " holds: " << line;
    }
    // The export grades its own stubs: every test runs, nothing crashes.
    setenv("TEXMAP_ROOT", out.c_str(), 1);
    GradeResult r = gradeSubmission(out + "/labs", GradeOptions{});
    unsetenv("TEXMAP_ROOT");
    for (const auto& t : r.tests)
        EXPECT_TRUE(t.verdict == Verdict::Pass || t.verdict == Verdict::Fail) << t.id << test::said(t);
    EXPECT_LT(r.score(), 0.2 * r.maxScore());
}

// Gradescope's results.json, as its documentation describes it.
void expectGradescopeSchema(const nlohmann::json& j) {
    ASSERT_TRUE(j.is_object());
    ASSERT_TRUE(j.contains("score") && j["score"].is_number());
    EXPECT_TRUE(j["execution_time"].is_number());
    EXPECT_TRUE(j["output"].is_string());
    const std::set<std::string> visibilities = {"hidden", "after_due_date", "after_published", "visible"};
    const std::set<std::string> topKeys = {"score",         "execution_time", "output",
                                           "output_format", "visibility",     "stdout_visibility",
                                           "extra_data",    "leaderboard",    "tests"};
    for (auto& [key, value] : j.items()) EXPECT_TRUE(topKeys.count(key)) << "unknown key " << key;
    EXPECT_TRUE(visibilities.count(j.value("visibility", "visible")));
    ASSERT_TRUE(j["tests"].is_array());
    double sum = 0;
    std::set<std::string> numbers;
    for (const auto& t : j["tests"]) {
        EXPECT_TRUE(t["name"].is_string() && !t["name"].get<std::string>().empty());
        EXPECT_TRUE(t["score"].is_number());
        EXPECT_TRUE(t["max_score"].is_number());
        EXPECT_LE(t["score"].get<double>(), t["max_score"].get<double>() + 1e-9);
        EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed");
        EXPECT_TRUE(t["output"].is_string());
        EXPECT_TRUE(visibilities.count(t["visibility"].get<std::string>()));
        EXPECT_TRUE(numbers.insert(t["number"].get<std::string>()).second) << "duplicate number";
        sum += t["score"].get<double>();
    }
    EXPECT_NEAR(sum, j["score"].get<double>(), 1e-6);
}

TEST(Gradescope, ASimulatedRunWritesResultsThatFollowTheSchema) {
    for (bool solution : {true, false}) {
        test::TempDir ag;
        fs::create_directory_symlink(kRoot, ag.path + "/source");
        for (const Lab& lab : allLabs()) test::plantLab(ag.path + "/submission", lab.id, solution);
        std::string command = "AUTOGRADER_ROOT=" + ag.path + " TEXMAP_BIN=" + TEXMAP_BINARY + " bash " + kRoot +
                              "/autograder/gradescope/run_autograder > " + ag.path + "/stdout 2>&1";
        ASSERT_EQ(test::run(command), 0) << test::readFile(ag.path + "/stdout");
        std::string text = test::readFile(ag.path + "/results/results.json");
        nlohmann::json j = nlohmann::json::parse(text);  // must be pure JSON, no prints mixed in
        expectGradescopeSchema(j);
        double max = 0;
        for (const auto& t : j["tests"]) max += t["max_score"].get<double>();
        if (solution)
            EXPECT_EQ(j["score"].get<double>(), max);
        else
            EXPECT_LT(j["score"].get<double>(), 0.2 * max);
        // Hidden tests carry their visibility through.
        EXPECT_NE(text.find("\"hidden\""), std::string::npos);
    }
}

TEST(Gradescope, AGraderFailureStillLeavesValidResults) {
    test::TempDir ag;
    fs::create_directory_symlink(kRoot, ag.path + "/source");
    std::string command = "AUTOGRADER_ROOT=" + ag.path + " TEXMAP_BIN=/bin/false bash " + kRoot +
                          "/autograder/gradescope/run_autograder > /dev/null 2>&1";
    ASSERT_EQ(test::run(command), 0);
    nlohmann::json j = nlohmann::json::parse(test::readFile(ag.path + "/results/results.json"));
    expectGradescopeSchema(j);
    EXPECT_NE(j["output"].get<std::string>().find("could not finish"), std::string::npos);
    // The real status, not the 0 of a finished `if`.
    EXPECT_NE(j["output"].get<std::string>().find("exit status 1"), std::string::npos) << j["output"];
}

TEST(Report, OpensInAHeadlessBrowserWithEveryImageLoaded) {
    // Ubuntu ships chromium only as a snap, so its package lists leave it out;
    // where this system's list has it, it must be there.
    if (test::run(kRoot + "/texmap packages | grep -q '^test:.* chromium\\b'") != 0)
        GTEST_SKIP() << "this system's package list (./texmap packages) has no chromium";
    ASSERT_EQ(test::run("command -v chromium > /dev/null"), 0) << "chromium is missing (./texmap packages)";
    test::TempDir dir;
    GradeOptions o;
    o.reportDir = dir.path + "/report";
    o.labs = {"01-filters"};
    // A submission with one function wrong, so every scene renders and some fail.
    test::TempDir sub;
    test::plantLab(sub.path, "01-filters", true, [](std::string& text) {
        size_t at = text.find("vec2 a = uv * vec2(size) - 0.5;");
        text.replace(at, 31, "vec2 a = uv * vec2(size);      ");
    });
    GradeResult r = gradeSubmission(sub.path, o);
    writeHtmlReport(r, o.reportDir);
    std::string command =
        "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync "
        "--user-data-dir=" +
        dir.path + "/profile --virtual-time-budget=5000 --dump-dom file://" + o.reportDir + "/index.html > " +
        dir.path + "/dom.html 2> " + dir.path + "/chromium.log";
    ASSERT_EQ(test::run(command), 0) << test::readFile(dir.path + "/chromium.log");
    std::string dom = test::readFile(dir.path + "/dom.html");
    std::smatch loaded, total;
    ASSERT_TRUE(std::regex_search(dom, loaded, std::regex("data-images-loaded=\"(\\d+)\""))) << dom.substr(0, 500);
    ASSERT_TRUE(std::regex_search(dom, total, std::regex("data-images-total=\"(\\d+)\"")));
    int images = 0;
    for (const auto& t : r.tests) images += t.kind == "image" ? 3 : 0;
    EXPECT_EQ(std::stoi(total[1]), images);
    EXPECT_EQ(std::stoi(loaded[1]), images) << "some images did not load";
}

TEST(Mutants, EveryMistakeFailsEveryVariantPassesAndTheReportStartsAtItsFunction) {
    test::TempDir dir;
    int status = test::run(std::string(TEXMAP_BINARY) + " mutants > " + dir.path + "/out.txt 2>&1");
    std::string out = test::readFile(dir.path + "/out.txt");
    std::printf("%s", out.c_str());
    EXPECT_EQ(status, 0) << out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("mutation score: (\\d+)/(\\d+)")));
    EXPECT_EQ(m[1], m[2]);
    EXPECT_GE(std::stoi(m[2]), 10);
    // The mirror image: correct solutions written another way keep every point,
    // at least ten per lab.
    ASSERT_TRUE(std::regex_search(out, m, std::regex("correct variants: (\\d+)/(\\d+)")));
    EXPECT_EQ(m[1], m[2]);
    EXPECT_GE(std::stoi(m[2]), 20);
    for (const Lab& lab : allLabs()) {
        const std::regex accepted("  " + lab.id + " +\\S+ +full marks");
        long n = std::distance(std::sregex_iterator(out.begin(), out.end(), accepted), std::sregex_iterator());
        EXPECT_GE(n, 10) << lab.id;
    }
    // For every known mistake the report starts at its own function's test
    // (whose level-1 hints are that function's idea), and names it there.
    ASSERT_TRUE(
        std::regex_search(out, m, std::regex("the report starts at the mistake's own function: (\\d+)/(\\d+)")));
    EXPECT_EQ(m[1], m[2]);
    ASSERT_TRUE(std::regex_search(out, m, std::regex("and names the mistake there: (\\d+)/(\\d+)")));
    EXPECT_GE(std::stod(m[1].str()), 0.9 * std::stod(m[2].str()));
}

}  // namespace
}  // namespace texmap
