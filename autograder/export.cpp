#include "autograder/export.h"

#include <toml++/toml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "autograder/compare.h"
#include "autograder/functions.h"
#include "autograder/goldens.h"
#include "autograder/graded.h"
#include "autograder/plan.h"
#include "autograder/result_formats.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/image.h"
#include "framework/lab.h"
#include "framework/program.h"

namespace texmap {

namespace fs = std::filesystem;

// A plan without its hidden tests, keeping the rest of the file as written.
static std::string publicPlan(const std::string& path, int& hidden, std::set<std::string>& hiddenGoldens) {
    toml::table plan = toml::parse_file(path);
    TestPlan parsed = loadPlan(path);
    for (const char* kind : {"image", "function"}) {
        toml::array* list = plan[kind].as_array();
        if (!list) continue;
        for (size_t i = list->size(); i-- > 0;) {
            const toml::table* t = (*list)[i].as_table();
            std::string visibility = t ? (*t)["visibility"].value_or(std::string("visible")) : "visible";
            if (visibility == "visible") continue;
            if (std::string(kind) == "image") {
                TestSpec s;
                s.name = (*t)["scene"].value_or(std::string());
                s.step = (*t)["step"].value_or(0);
                hiddenGoldens.insert(goldenFile(s));
            }
            list->erase(list->begin() + long(i));
            hidden++;
        }
    }
    std::ostringstream out;
    out << "# Exported for students: hidden tests are not included.\n" << plan << "\n";
    return out.str();
}

// The golden a file under golden/<lab>/ belongs to: itself, or for an LOD
// envelope (lod/<golden>-low.png, -high.png) the golden it bounds.
static std::string goldenOf(const fs::path& rel) {
    std::string name = rel.filename().string();
    if (rel.parent_path().filename() != "lod") return name;
    for (const char* side : {"-low.png", "-high.png"}) {
        size_t n = std::string(side).size();
        if (name.size() > n && name.compare(name.size() - n, n, side) == 0)
            return name.substr(0, name.size() - n) + ".png";
    }
    return name;
}

static ExportSummary exportInto(const fs::path& root, const fs::path& out);

ExportSummary exportStudent(const std::string& outDir) {
    const fs::path root = fs::canonical(projectRoot());
    fs::path target = fs::absolute(outDir).lexically_normal();
    if (target.filename().empty()) target = target.parent_path();
    if (fs::exists(target) && !fs::is_empty(target)) throw Error(where(outDir) + "exists and is not empty");
    if (target.string().rfind(root.string() + "/", 0) == 0 && target.string().find("/build/") == std::string::npos)
        throw Error(where(outDir) + "must not be inside the repository");
    // Written beside the target and renamed into place: a failed export
    // leaves nothing half written.
    fs::path partial = target.parent_path() / ("." + target.filename().string() + ".partial");
    fs::remove_all(partial);
    try {
        ExportSummary summary = exportInto(root, partial);
        if (fs::exists(target)) fs::remove(target);  // empty, checked above
        fs::rename(partial, target);
        return summary;
    } catch (...) {
        std::error_code ec;
        fs::remove_all(partial, ec);
        throw;
    }
}

// A figure with a hidden test's expected pixels would give that test away.
static void refuseHiddenImage(const fs::path& png, const std::map<std::string, Image>& hidden) {
    if (hidden.empty()) return;
    Image image = loadImage(png.string());
    for (const auto& [name, golden] : hidden) {
        if (image.width != golden.width || image.height != golden.height) continue;
        ImageComparison c = compareImages(image, golden, 0.5 / 255);
        if (c.maxError <= 1.5 / 255)
            throw Error(where(png.string()) + "shows the expected image of a hidden test (" + name +
                        "): leave it out of the handout, or make that test visible");
    }
}

// The student copy's README: docs/templates/student-readme.md with the labs listed.
static std::string studentReadme(const fs::path& root) {
    std::string text = readTextFile((root / "docs/templates/student-readme.md").string());
    std::string labs = "Labs:";
    for (const Lab& lab : allLabs())
        labs += " `" + lab.id + "` (" + lab.title + ", handout `docs/labs/" + lab.id + ".md`);";
    labs.back() = '.';
    size_t at = text.find("@LABS@");
    if (at != std::string::npos) text.replace(at, 6, labs);
    return text;
}

static ExportSummary exportInto(const fs::path& root, const fs::path& out) {
    fs::create_directories(out);
    ExportSummary summary;
    std::set<std::string> hiddenGoldens;
    std::map<std::string, std::string> plans;
    for (const auto& e : fs::directory_iterator(root / "autograder/plans"))
        plans[e.path().filename().string()] = publicPlan(e.path().string(), summary.hiddenTests, hiddenGoldens);
    // The grader's own tests need solutions/ and would only fail there; the
    // references are the answers in C++: their visible cases go instead.
    const std::set<std::string> leaveOut = {".git", "build", "solutions", "autograder/mistakes", "autograder/variants",
                                            "autograder/tests", "autograder/reference", "autograder/cases",
                                            "web/tests",   // hands the page the solutions
                                            "docs/bench",  // benchmarks of the solutions, for the benchmark page
                                            "bench",  // error against run time: the solutions, lab 1's sampling in C++
                                            "out",
                                            "docs/templates/new-lab",  // `texmap new-lab`'s skeleton, a solution in it
                                            // the repository's own CI: the copy gets the Classroom workflow instead
                                            ".github/workflows/ci.yml"};
    // Pages for instructors, and the scripts that render the figures from
    // the solutions: they would only fail in a student copy.
    std::map<std::string, Image> hiddenImages;  // golden file -> image
    for (const auto& e : fs::recursive_directory_iterator(root / "autograder/golden"))
        if (e.is_regular_file() && e.path().string().find("/mistakes/") == std::string::npos &&
            hiddenGoldens.count(goldenOf(fs::relative(e.path(), root))))
            hiddenImages[fs::relative(e.path(), root).string()] = loadImage(e.path().string());
    // The architecture page follows the instructor's repository (solutions,
    // `./texmap test`, the references): commands a student copy cannot run.
    std::set<std::string> instructorOnly = {"docs/instructor-guide.md", "docs/adding-a-lab.md",
                                            "docs/benchmarks.md",       "docs/bench.md",
                                            "docs/architecture.md",     "docs/templates/student-readme.md"};
    for (const auto& e : fs::recursive_directory_iterator(root / "docs/figures"))
        if (e.path().filename() == "render.sh") instructorOnly.insert(fs::relative(e.path(), root).string());
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
        fs::path rel = fs::relative(it->path(), root);
        if (leaveOut.count(rel.string()) || it->is_symlink()) {
            if (it->is_directory()) it.disable_recursion_pending();
            continue;
        }
        if (it->is_directory()) continue;
        std::string relative = rel.string();
        if (relative.rfind("autograder/golden/", 0) == 0 && hiddenGoldens.count(goldenOf(rel))) continue;
        // Known mistakes and their signatures stay with the instructor.
        if (relative.rfind("autograder/golden/", 0) == 0 &&
            (relative.find("/mistakes/") != std::string::npos || rel.filename() == "mistakes.json"))
            continue;
        if (rel.extension() == ".png" && relative.rfind("autograder/golden/", 0) != 0)
            refuseHiddenImage(it->path(), hiddenImages);
        fs::path target = out / rel;
        fs::create_directories(target.parent_path());
        if (instructorOnly.count(relative)) continue;
        if (relative == "README.md") {
            writeFileAtomic(target.string(), studentReadme(root));
            summary.files++;
            continue;
        }
        // Where GitHub (Classroom) looks for it; the instructor's copy keeps it
        // where it runs nothing.
        if (relative == "autograder/classroom/texmap-grade.yml" ||
            relative == "autograder/classroom/texmap-pages.yml") {
            fs::path workflow = out / ".github/workflows" / rel.filename();
            fs::create_directories(workflow.parent_path());
            fs::copy_file(it->path(), workflow);
            summary.files++;
            continue;
        }
        if (relative.rfind("autograder/plans/", 0) == 0 && plans.count(rel.filename().string())) {
            writeFileAtomic(target.string(), plans[rel.filename().string()]);
        } else if (relative.rfind("autograder/golden/", 0) == 0 && rel.filename() == "manifest.json") {
            // Not even the names of hidden scenes go out.
            nlohmann::json manifest = nlohmann::json::parse(readTextFile(it->path().string()));
            for (const auto& name : hiddenGoldens) manifest["images"].erase(name);
            writeFileAtomic(target.string(), manifest.dump(2) + "\n");
        } else {
            fs::copy_file(it->path(), target);
        }
        fs::permissions(target, fs::status(it->path()).permissions());
        summary.files++;
    }
    for (const auto& [file, text] : plans) {
        TestPlan plan = loadPlan((root / "autograder/plans" / file).string());
        nlohmann::json suites = nlohmann::json::object();
        for (const TestSpec& t : plan.tests) {
            if (t.kind != "function" || !t.isPublic()) continue;
            const FunctionSuite* suite = findFunctionSuite(plan.lab, t.name);
            if (!suite || !hasCaseGenerator(plan.lab, suite->task))
                throw Error(where(plan.path, t.line) + "no reference generates the cases of " + t.name +
                            ": export from the instructor's repository");
            suites[suite->task] = recordVisibleCases(*suite, kVisibleCasesPerGroup);
            summary.recordedCases += long(suites[suite->task]["cases"].size());
        }
        writeFileAtomic((out / "autograder/cases" / (plan.lab + ".json")).string(),
                        nlohmann::json{{"lab", plan.lab}, {"suites", suites}}.dump() + "\n");
    }
    return summary;
}

}  // namespace texmap
