// The autograder's verbs: grade, grade-all, goldens, export-student,
// compare, tasks, new-lab and mutants.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>

#include "app/verbs.h"
#include "autograder/batch.h"
#include "autograder/compare.h"
#include "autograder/course.h"
#include "autograder/export.h"
#include "autograder/goldens.h"
#include "autograder/grader.h"
#include "autograder/mistakes.h"
#include "autograder/new_lab.h"
#include "autograder/report_html.h"
#include "autograder/result_formats.h"
#include "autograder/tasks.h"
#include "framework/context.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/format.h"
#include "framework/image.h"

namespace texmap {

namespace fs = std::filesystem;

struct GradeArgs {
    std::string shaders, format = "text", out, report, hints, metadata;
    bool solution = false;
    GradeOptions options;
};

static int grade(GradeArgs& a) {
    std::string dir = a.solution          ? projectRoot() + "/solutions"
                      : a.shaders.empty() ? projectRoot() + "/labs"
                                          : a.shaders;
    if (!a.report.empty()) a.options.reportDir = a.report;
    // How much the hints give away: the course's word, or this run's.
    a.options.hintLevel = a.hints.empty()    ? hintLevelFor(loadCourse(projectRoot()), a.metadata, std::time(nullptr))
                          : a.hints == "fix" ? 2
                                             : 1;
    GradeResult r = gradeSubmission(dir, a.options);
    if (!a.report.empty()) {
        writeHtmlReport(r, a.report);
        std::fprintf(stderr, "report: %s/index.html\n", a.report.c_str());
    }
    std::string text = a.format == "text" ? formatText(r, !a.out.size() && isatty(1)) : formatResult(r, a.format);
    if (a.out.empty())
        std::fputs(text.c_str(), stdout);
    else
        writeFileAtomic(a.out, text);
    return 0;  // a low score is not an error: the verdicts say it
}

// Every known mistake must fail at least one test and its report's first
// hint must name it; every correct variant must keep full marks; the
// solution must pass all. All of it is graded as one class (grade-all, two
// at a time, so no lab's last mistake leaves a core idle), each mistake and
// variant only on its own lab's tests that check or use the task it changes
// (the only tests its change can reach).
static int mutants(const GradeOptions& options) {
    fs::path tmp = fs::temp_directory_path() / ("texmap-mutant-" + std::to_string(getpid()));
    fs::remove_all(tmp);
    BatchOptions b;
    b.submissions = (tmp / "class").string(), b.out = (tmp / "out").string();
    b.jobs = 2, b.quiet = true;
    b.grade = options;
    b.grade.matchMistakes = GradeOptions::Matching::UntilNamed;  // only the first hint is checked here
    // First in grade-all's order (by name): the largest, so it never runs alone at the end.
    fs::create_directories(tmp / "class");
    fs::copy(projectRoot() + "/solutions", tmp / "class" / "00-solution", fs::copy_options::recursive);
    std::vector<TestPlan> plans = loadPlans(projectRoot());
    // One "student" per change: LAB.m-NAME for a mistake, LAB.v-NAME for a variant.
    std::map<std::string, std::pair<std::vector<SolutionChange>, std::vector<SolutionChange>>> changes;
    for (const TestPlan& plan : plans) {
        const Lab& lab = findLab(plan.lab);
        auto& [mistakes, correct] = changes[lab.id];
        mistakes = loadMistakes(lab), correct = loadVariants(lab);
        for (const auto& [prefix, list] : {std::make_pair("m-", &mistakes), std::make_pair("v-", &correct)})
            for (const SolutionChange& m : *list) {
                std::string student = lab.id + "." + prefix + m.name;
                writeMistake(lab, m, shaderDir(lab, true, ""), (tmp / "class" / student / lab.id).string());
                b.labsOf[student] = {lab.id};
                b.tasksOf[student] = {m.task};  // graded on the tests that check or use its task
            }
    }
    if (gradeAll(b).failed) throw Error("grading the mutants failed (see above)");
    auto result = [&](const std::string& student) {
        std::string dir = b.out + "/students/" + student;
        return gradeFromJson(nlohmann::json::parse(readTextFile(dir + "/result.json", 64 << 20)));
    };
    GradeResult solution = result("00-solution");
    bool solutionPasses = std::all_of(solution.tests.begin(), solution.tests.end(),
                                      [](const TestResult& t) { return t.verdict == Verdict::Pass; });
    std::printf("solution: %s (%.2f / %.2f)\n", solutionPasses ? "passes every test" : "FAILS", solution.score(),
                solution.maxScore());
    int caught = 0, total = 0, namedFirst = 0, rightFirst = 0, accepted = 0, variants = 0;
    std::vector<std::string> unnamed;
    for (const TestPlan& plan : plans) {
        const Lab& lab = findLab(plan.lab);
        const auto& [mistakes, correct] = changes[lab.id];
        for (const SolutionChange& m : mistakes) {
            GradeResult r = result(lab.id + ".m-" + m.name);
            std::vector<std::string> failed;
            for (const auto& t : r.tests)
                if (t.verdict != Verdict::Pass) failed.push_back(t.id);
            total++;
            if (!failed.empty()) caught++;
            // The report's first entry must name this mistake, or at least be
            // the test of the function it is in (whose level-1 hints are
            // about that function's idea).
            std::vector<const TestResult*> order = reportOrder(r);
            const TestResult* head = order.empty() ? nullptr : order.front();
            std::string own;
            for (const TestSpec& t : plan.tests)
                if (t.task == m.task && (own.empty() || t.kind == "function")) own = t.id();
            bool names = head && head->named(m.name), right = head && (names || head->id == own);
            namedFirst += names, rightFirst += right;
            if (!right) unnamed.push_back(lab.id + "/" + m.name + (head ? " starts at " + head->id : ""));
            std::printf("  %-12s %-32s %s", lab.id.c_str(), m.name.c_str(),
                        failed.empty() ? "NOT CAUGHT\n" : "caught by");
            for (size_t i = 0; i < failed.size() && i < 4; ++i) std::printf(" %s", failed[i].c_str());
            if (!failed.empty()) std::printf("%s\n", failed.size() > 4 ? " ..." : "");
        }
        // The mirror image: every correct variant must keep every point.
        for (const SolutionChange& v : correct) {
            GradeResult r = result(lab.id + ".v-" + v.name);
            variants++;
            bool full = r.score() == r.maxScore();
            accepted += full;
            std::printf("  %-12s %-32s %s", lab.id.c_str(), v.name.c_str(), full ? "full marks\n" : "LOSES POINTS in");
            if (!full)
                for (const auto& t : r.tests)
                    if (t.score < t.maxScore) std::printf(" %s", t.id.c_str());
            if (!full) std::printf("\n");
        }
    }
    fs::remove_all(tmp);
    std::printf("mutation score: %d/%d known mistakes caught\n", caught, total);
    std::printf("correct variants: %d/%d keep full marks\n", accepted, variants);
    std::printf("the report starts at the mistake's own function: %d/%d", rightFirst, total);
    for (const std::string& u : unnamed) std::printf(" (not: %s)", u.c_str());
    std::printf("\nand names the mistake there: %d/%d\n", namedFirst, total);
    return caught == total && accepted == variants && rightFirst == total && solutionPasses ? 0 : 1;
}

struct CompareArgs {
    std::string yours, expected;
    double fail = 0.02, failPercent = 0.5, hardFail = 1.01;  // the plans' defaults (plan.h)
};

// Two images judged as an image test judges them (compare.h).
static int compareVerb(const CompareArgs& a) {
    Image yours = loadImage(a.yours), expected = loadImage(a.expected);
    ImageComparison c = compareImages(yours, expected, a.fail);
    if (c.sizeMismatch) {
        std::printf("%s is %dx%d, %s is %dx%d: the sizes differ\n", a.yours.c_str(), yours.width, yours.height,
                    a.expected.c_str(), expected.width, expected.height);
        return 1;
    }
    bool ok = passes(c, a.failPercent, a.hardFail);
    float p[4] = {0, 0, 0, 1}, q[4] = {0, 0, 0, 1};
    yours.get(c.worstX, c.worstY, p, std::min(4, yours.channels));
    expected.get(c.worstX, c.worstY, q, std::min(4, expected.channels));
    std::printf("%s of pixels differ by more than %g; largest difference %.4f (hard limit %g)%s\n",
                percentAgainstLimit(c.failedPercent(), a.failPercent).c_str(), a.fail, c.maxNeighbourhoodError,
                a.hardFail, c.nonFinite ? format(", %ld NaN or infinite pixels", c.nonFinite).c_str() : "");
    std::printf("at (%d, %d) from the top left: %s (%.4f, %.4f, %.4f, %.4f), %s (%.4f, %.4f, %.4f, %.4f)\n", c.worstX,
                c.worstY, a.yours.c_str(), double(p[0]), double(p[1]), double(p[2]), double(p[3]), a.expected.c_str(),
                double(q[0]), double(q[1]), double(q[2]), double(q[3]));
    std::printf("%s\n", ok ? "the same, within the grader's thresholds" : "different: an image test would fail");
    return ok ? 0 : 1;
}

// The task index: per task, where its parts are; non-zero when one is missing.
static int tasks(const std::vector<std::string>& labs) {
    int problems = 0;
    for (const Lab& lab : allLabs()) {
        if (!labs.empty() && std::find_if(labs.begin(), labs.end(),
                                          [&](const std::string& l) { return &findLab(l) == &lab; }) == labs.end())
            continue;
        std::printf("%s: %s\n", lab.id.c_str(), lab.title.c_str());
        auto join = [](const std::vector<std::string>& v) {
            std::string s;
            for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
            return s.empty() ? std::string("none") : s;
        };
        for (const Task& t : taskIndex(lab)) {
            std::printf("  %s  %s  %s:%d\n", t.id.c_str(), t.function.c_str(), t.file.c_str(), t.line);
            std::printf("        handout   %s:%d  %s\n", t.handout.c_str(), t.handoutLine, t.section.c_str());
            std::printf("        suite     %s\n", t.suite.empty() ? "none (graded by images)" : t.suite.c_str());
            std::printf("        tests     %s\n", join(t.tests).c_str());
            std::printf("        goldens   %s\n", join(t.goldens).c_str());
            std::printf("        mistakes  %s\n", join(t.mistakes).c_str());
        }
        for (const std::string& p : taskIndexProblems(lab)) std::printf("  MISSING: %s\n", p.c_str()), problems++;
    }
    return problems ? 1 : 0;
}

void addGraderVerbs(CLI::App& app, Verbs& verbs) {
    auto g = std::make_shared<GradeArgs>();
    CLI::App* grade = app.add_subcommand("grade", "Grade a submission (default: your own labs/ folder)");
    grade->add_option("--shaders", g->shaders,
                      "The submission's folder (holds 01-filters/..., or labs/..., or the files)");
    grade->add_flag("--solution", g->solution, "Grade solutions/ (must score full marks)");
    grade->add_option("--format", g->format, "Output format")
        ->check(CLI::IsMember({"text", "json", "junit", "gradescope"}));
    grade->add_option("-o,--out", g->out, "Write the result to this file (atomically) instead of stdout");
    grade->add_option("--report", g->report, "Write an HTML report with images into this folder");
    grade->add_option("--lab", g->options.labs, "Grade only this lab (repeatable)");
    grade->add_option("--memory-limit", g->options.memoryLimitMiB, "Address space per grading worker, MiB")
        ->check(CLI::Range(64.0, 65536.0));
    grade
        ->add_option("--lod-shift", g->options.lodShift,
                     "Add this to every texture's LOD bias in image tests (a robustness check for instructors)")
        ->check(CLI::Range(-1.0, 1.0));
    grade->add_option("--backend", g->options.backend, "Headless backend")->check(CLI::IsMember(backendChoices()));
    // One student's grade on a laptop: its labs side by side, one core each.
    g->options.labsAtOnce = int(std::max(1L, std::min(2L, sysconf(_SC_NPROCESSORS_ONLN))));
    grade->add_option("--labs-at-once", g->options.labsAtOnce, "Labs graded side by side, one worker each")
        ->check(CLI::Range(1, 16));
    grade
        ->add_option("--budget", g->options.budgetSeconds,
                     "Seconds the whole submission may take, by the clock; past them the tests not yet run are "
                     "timeouts and the results are still written (0: none)")
        ->check(CLI::Range(0.0, 86400.0));
    grade
        ->add_option("--hints", g->hints,
                     "How much hints give away: concept (the idea) or fix (a known mistake's fix too); "
                     "default: autograder/course.toml")
        ->check(CLI::IsMember({"concept", "fix"}));
    grade->add_option("--submission-metadata", g->metadata,
                      "Gradescope's submission_metadata.json: its due date decides course.toml's fix_after_due");
    grade->get_option("--solution")->excludes("--shaders");
    verbs.add(grade, [g] { return texmap::grade(*g); });

    auto b = std::make_shared<BatchOptions>();
    CLI::App* all = app.add_subcommand("grade-all", "Grade a class: one folder per student; resumable");
    all->add_option("submissions", b->submissions, "Folder with one sub-folder per student")->required();
    all->add_option("-o,--out", b->out, "Results folder (gradebook.csv, students/NAME/...)")->required();
    all->add_option("-j,--jobs", b->jobs, "Students graded at once")->check(CLI::Range(1, 64));
    all->add_flag("--report", b->report, "An HTML report per student");
    all->add_option("--backend", b->grade.backend, "Headless backend")->check(CLI::IsMember(backendChoices()));
    all->add_option("--budget", b->grade.budgetSeconds, "Seconds each student's submission may take (0: none)")
        ->check(CLI::Range(0.0, 86400.0));
    verbs.add(all, [b] {
        b->grade.hintLevel = loadCourse(projectRoot()).hintLevel;
        BatchSummary s = gradeAll(*b);
        std::printf("%d graded, %d unchanged and reused, %d failed, %.1f s; gradebook: %s/gradebook.csv\n", s.graded,
                    s.reused, s.failed, s.seconds, b->out.c_str());
        return s.failed ? 1 : 0;
    });

    struct GoldensArgs {
        bool check = false;
        std::string backend = "auto";
        std::vector<std::string> labs;
    };
    auto gold = std::make_shared<GoldensArgs>();
    CLI::App* goldens = app.add_subcommand("goldens", "Render the golden images from solutions/ (or --check them)");
    goldens->add_flag("--check", gold->check, "Only report goldens that are missing or stale");
    goldens->add_option("--backend", gold->backend, "Headless backend")->check(CLI::IsMember(backendChoices()));
    goldens->add_option("--lab", gold->labs, "Only this lab (repeatable)");
    verbs.add(goldens, [gold] {
        if (gold->check) {
            auto stale = staleGoldens();
            for (const auto& s : stale) std::printf("stale: %s\n", s.c_str());
            std::printf("%s\n", stale.empty() ? "goldens are up to date" : "run `texmap goldens` to remake them");
            return stale.empty() ? 0 : 1;
        }
        std::printf("%d golden images written\n", makeGoldens(gold->backend, gold->labs));
        return 0;
    });

    auto out = std::make_shared<std::string>();
    CLI::App* ex =
        app.add_subcommand("export-student", "Write the repository students receive (no solutions, no hidden tests)");
    ex->add_option("outdir", *out, "An empty or new folder outside this repository")->required();
    verbs.add(ex, [out] {
        ExportSummary s = exportStudent(*out);
        std::printf("%s: %d files, %d hidden tests left out, %ld visible function-test cases recorded\n", out->c_str(),
                    s.files, s.hiddenTests, s.recordedCases);
        return 0;
    });

    auto cmp = std::make_shared<CompareArgs>();
    CLI::App* co = app.add_subcommand("compare", "Compare two images as an image test does (exit 1 when they differ)");
    co->add_option("yours", cmp->yours, "Your image")->required();
    co->add_option("expected", cmp->expected, "The image to compare with")->required();
    co->add_option("--fail", cmp->fail, "A pixel fails above this difference (0..1)");
    co->add_option("--failpercent", cmp->failPercent, "The images differ when more than this % of pixels fail");
    co->add_option("--hardfail", cmp->hardFail, "...or when any pixel is off by more than this");
    verbs.add(co, [cmp] { return compareVerb(*cmp); });

    auto taskLabs = std::make_shared<std::vector<std::string>>();
    CLI::App* ta =
        app.add_subcommand("tasks", "List each task: its function, handout section, tests, goldens, mistakes");
    ta->add_option("lab", *taskLabs, "Only these labs");
    verbs.add(ta, [taskLabs] { return tasks(*taskLabs); });

    auto fresh = std::make_shared<NewLab>();
    CLI::App* nl = app.add_subcommand("new-lab", "Write a new lab from the skeleton: one task, wired and graded");
    nl->add_option("id", fresh->id, "NN-name, e.g. 05-tiles")->required();
    nl->add_option("--title", fresh->title, "The lab's title (default: from the name)");
    verbs.add(nl, [fresh] {
        for (const std::string& f : writeNewLab(projectRoot(), *fresh)) std::printf("wrote %s\n", f.c_str());
        const std::string& id = fresh->id;
        std::printf(
            "\nNext, from the repository's root (docs/adding-a-lab.md says what to change):\n"
            "  ./texmap build                                  # the lab's C++ joins the program\n"
            "  build/release/texmap goldens --lab %s\n"
            "  bash docs/figures/%s/render.sh\n"
            "  build/release/texmap grade --solution --lab %s   # full marks\n"
            "  build/release/texmap grade --lab %s              # the stub: 0\n"
            "  build/release/texmap tasks %s\n",
            id.c_str(), id.c_str(), id.c_str(), id.c_str(), id.c_str());
        return 0;
    });

    auto mo = std::make_shared<GradeOptions>();
    CLI::App* mu = app.add_subcommand(
        "mutants",
        "Grade every known mistake (each must fail a test) and every correct variant (each must keep full marks)");
    verbs.add(mu, [mo] { return mutants(*mo); });
}

}  // namespace texmap
