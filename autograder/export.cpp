#include "export.h"

#include <toml++/toml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "error.h"
#include "files.h"
#include "formats.h"
#include "goldens.h"
#include "graded.h"
#include "lab.h"
#include "plan.h"
#include "program.h"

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

ExportSummary exportStudent(const std::string& outDir) {
    const fs::path root = fs::canonical(projectRoot());
    fs::path out = fs::absolute(outDir);
    if (fs::exists(out) && !fs::is_empty(out)) throw Error(where(outDir) + "exists and is not empty");
    if (out.string().rfind(root.string() + "/", 0) == 0 && out.string().find("/build/") == std::string::npos)
        throw Error(where(outDir) + "must not be inside the repository");
    ExportSummary summary;
    std::set<std::string> hiddenGoldens;
    std::map<std::string, std::string> plans;
    for (const auto& e : fs::directory_iterator(root / "autograder/plans"))
        plans[e.path().filename().string()] = publicPlan(e.path().string(), summary.hiddenTests, hiddenGoldens);
    // The grader's own tests need solutions/ and would only fail there.
    const std::set<std::string> leaveOut = {
        ".git", "build", "solutions", "autograder/mistakes", "autograder/variants", "autograder/tests", "out"};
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
        fs::path target = out / rel;
        fs::create_directories(target.parent_path());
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
    return summary;
}

}  // namespace texmap
