#include "submission.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "error.h"

namespace texmap {

namespace fs = std::filesystem;

// Reads `path` if it is a regular file (not a link), small and text.
// Returns false and sets `why` otherwise.
static bool readStudentFile(const fs::path& root, const fs::path& path, std::string& bytes, std::string& why) {
    struct stat st;
    // No folder on the way may be a link either: lstat follows all but the last.
    fs::path walk = root;
    for (const auto& part : path.parent_path().lexically_relative(root)) {
        if (part == ".") continue;
        walk /= part;
        if (lstat(walk.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
            return why = "is inside a symbolically linked folder; submit the files themselves", false;
    }
    if (lstat(path.c_str(), &st) != 0) return false;  // simply absent
    why = studentFileProblem(path.string());
    if (!why.empty()) return false;
    std::ifstream in(path, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), {});
    return true;
}

// A file of the lab itself (lab.frag, scenes/...), byte for byte as shipped:
// grading one's own labs/ folder finds them, and they are not extras.
static bool labOwnFile(const std::string& dir, const std::string& rel) {
    fs::path p(rel);
    auto first = p.begin();
    if (first == p.end()) return false;
    fs::path inLab = *first == "labs" ? p.lexically_relative("labs") : p;
    fs::path shipped = fs::path(projectRoot()) / "labs" / inLab;
    fs::path theirs = fs::path(dir) / rel;
    std::error_code ec;
    if (fs::is_symlink(theirs, ec) || !fs::is_regular_file(shipped, ec) || !fs::is_regular_file(theirs, ec))
        return false;
    auto size = fs::file_size(shipped, ec);
    if (ec || size > (16u << 20) || fs::file_size(theirs, ec) != size) return false;
    auto bytes = [](const fs::path& f) {
        std::ifstream in(f, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    return bytes(shipped) == bytes(theirs);
}

Submission collectSubmission(const std::string& dir, const std::vector<const Lab*>& labs,
                             const std::string& stagingRoot) {
    Submission sub;
    sub.source = dir;
    if (!fs::is_directory(dir)) throw Error(where(dir) + "no such submission folder");
    std::string pattern = stagingRoot + "/texmap-submission-XXXXXX";
    fs::create_directories(stagingRoot);
    if (!mkdtemp(pattern.data())) throw Error(where(stagingRoot) + "cannot make a staging folder");
    sub.staging = pattern;
    std::set<std::string> used;
    std::string all;
    for (const Lab* lab : labs) {
        fs::create_directories(sub.staging + "/" + lab->id);
        // A borrowed file ("03-mirror/mirror.glsl") is the student's own, from
        // the other lab's folder, staged beside this lab's files (borrowedPath).
        struct Wanted {
            std::string file, staged, missing;  // as found in a submission, as staged, as reported missing
            bool borrowed;
        };
        std::vector<Wanted> wanted;
        for (const std::string& f : lab->borrowedFiles) wanted.push_back({f, fs::path(f).filename().string(), f, true});
        for (const std::string& f : lab->studentFiles) wanted.push_back({lab->id + "/" + f, f, f, false});
        for (const auto& [file, staged, missingName, borrowed] : wanted) {
            bool found = false;
            std::string refusal;
            std::vector<fs::path> candidates = {fs::path(dir) / file, fs::path(dir) / "labs" / file,
                                                fs::path(dir) / staged};
            if (borrowed) candidates.push_back(fs::path(dir) / lab->id / staged);  // in this lab's folder, as staged
            for (const fs::path& candidate : candidates) {
                std::string bytes, why;
                if (readStudentFile(dir, candidate, bytes, why)) {
                    std::ofstream(sub.staging + "/" + lab->id + "/" + staged, std::ios::binary) << bytes;
                    used.insert(fs::relative(candidate, dir).string());
                    all += file + '\0' + hashBytes(bytes) + '\0';
                    found = true;
                    break;
                }
                if (!why.empty()) {
                    std::string rel = fs::relative(candidate, dir).string();
                    sub.notes.push_back(rel + " " + why);
                    used.insert(rel);
                    if (refusal.empty()) refusal = rel + " " + why;
                }
            }
            if (!found && !refusal.empty())
                sub.refused[lab->id].push_back(refusal);
            else if (!found)
                sub.missing[lab->id].push_back(missingName);
        }
    }
    sub.hash = hashBytes(all);
    // Everything else is listed, never read; links are not followed.
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::none, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (ec) break;
        std::string rel = fs::relative(it->path(), dir, ec).string();
        if (it->is_directory() && !it->is_symlink()) continue;
        if (used.count(rel) || labOwnFile(dir, rel)) continue;
        if (sub.ignored.size() < 1000) sub.ignored.push_back(rel);
    }
    std::sort(sub.ignored.begin(), sub.ignored.end());
    return sub;
}

void removeStaging(const Submission& submission) {
    std::error_code ignored;
    if (!submission.staging.empty()) fs::remove_all(submission.staging, ignored);
}

}  // namespace texmap
