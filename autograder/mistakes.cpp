#include "autograder/mistakes.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "autograder/graded.h"
#include "autograder/tasks.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/toml_reader.h"

namespace texmap {

namespace fs = std::filesystem;

static std::vector<std::string> changeFiles(const Lab& lab, const std::string& kind) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(projectRoot() + "/autograder/" + kind + "/" + lab.id, ec))
        if (e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// Known mistakes (kind "mistakes", with a hint) and correct variants (kind
// "variants", with a note saying why they are right) share one format.
static std::string trimmed(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    return s;
}

static std::vector<SolutionChange> loadChangeLists(const Lab& lab, const std::string& kind, const char* textKey) {
    const std::string what = kind == "mistakes" ? "a known mistake" : "a variant";
    std::vector<SolutionChange> out;
    for (const std::string& path : changeFiles(lab, kind)) {
        const toml::table root = parseToml(readTextFile(path), path);
        TomlReader t(root, path, "");
        SolutionChange m{fs::path(path).stem().string(), path, trimmed(t.string(textKey, "")), "",
                         t.string("task", ""),           {}};
        if (kind == "mistakes") m.concept = trimmed(t.string("concept", ""));
        if (!isTaskId(m.task)) throw Error(where(path) + what + " needs task = \"L1.3\" (the task it belongs to)");
        if (m.text.empty()) throw Error(where(path) + what + " needs a " + textKey);
        if (kind == "mistakes" && m.concept.empty())
            throw Error(where(path) + what + " needs a concept: its level-1 hint, what the outputs show and the idea");
        const std::vector<const toml::table*> changes = t.tables("change");
        if (changes.empty()) throw Error(where(path) + what + " needs at least one [[change]]");
        for (const toml::table* c : changes) {
            TomlReader r(*c, path, "change.");
            Edit change{r.string("file", "", true), r.string("find", "", true), r.string("replace", "", true),
                        int(c->source().begin.line)};
            r.finish();
            if (std::find(lab.studentFiles.begin(), lab.studentFiles.end(), change.file) == lab.studentFiles.end() ||
                change.find.empty())
                throw Error(where(path, change.line) + "each [[change]] needs a student file of " + lab.id +
                            " and find text");
            m.edits.push_back(change);
        }
        t.finish();
        out.push_back(m);
    }
    return out;
}

std::vector<SolutionChange> loadMistakes(const Lab& lab) {
    return loadChangeLists(lab, "mistakes", "fix");
}
std::vector<SolutionChange> loadVariants(const Lab& lab) {
    return loadChangeLists(lab, "variants", "note");
}

void writeMistake(const Lab& lab, const SolutionChange& m, const std::string& solutionDir, const std::string& outDir) {
    fs::create_directories(outDir);
    // The earlier lab's files as solved: a mutant changes this lab's files only.
    for (const std::string& f : lab.borrowedFiles)
        fs::copy_file(lab.borrowedPath(solutionDir, f), outDir + "/" + fs::path(f).filename().string(),
                      fs::copy_options::overwrite_existing);
    for (const std::string& file : lab.studentFiles) {
        std::string text = readTextFile(solutionDir + "/" + file);
        for (const Edit& c : m.edits) {
            if (c.file != file) continue;
            size_t at = text.find(c.find);
            if (at == std::string::npos || text.find(c.find, at + 1) != std::string::npos)
                throw Error(where(m.path, c.line) + "the find text must occur exactly once in " + solutionDir + "/" +
                            file + " (did the solution change?)");
            text.replace(at, c.find.size(), c.replace);
        }
        std::ofstream(outDir + "/" + file, std::ios::binary) << text;
    }
}

// Of what makes the signatures: the names, tasks and changes. A hint
// reworded needs no new signatures (the grader reads hints from the files).
std::string mistakesHash(const Lab& lab) {
    std::string all;
    for (const SolutionChange& m : loadMistakes(lab)) {
        all += m.name + '\0' + m.task + '\0';
        for (const Edit& e : m.edits) all += e.file + '\0' + e.find + '\0' + e.replace + '\0';
    }
    return hashBytes(all);
}

std::string signaturesPath(const std::string& lab) {
    return projectRoot() + "/autograder/golden/" + lab + "/mistakes.json";
}

std::string mistakeImagePath(const std::string& lab, const std::string& mistake, const TestSpec& t) {
    return projectRoot() + "/autograder/golden/" + lab + "/mistakes/" + mistake + "/" + goldenFile(t);
}

}  // namespace texmap
