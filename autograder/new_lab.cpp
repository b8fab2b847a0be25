#include "autograder/new_lab.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include "framework/error.h"
#include "framework/files.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

const char* kSkeleton = "docs/templates/new-lab";

std::string replaceAll(std::string text, const std::vector<std::pair<std::string, std::string>>& fills) {
    for (const auto& [key, value] : fills)
        for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
            text.replace(at, key.size(), value);
    return text;
}

}  // namespace

std::vector<std::string> writeNewLab(const std::string& root, const NewLab& lab) {
    std::smatch m;
    if (!std::regex_match(lab.id, m, std::regex("([0-9]{2})-([a-z][a-z0-9]*(?:-[a-z0-9]+)*)")))
        throw Error("new-lab: \"" + lab.id + "\" is not a lab id: two digits, a dash and a lower-case name (05-tiles)");
    const std::string number = m[1], name = m[2];
    const int n = std::stoi(number);
    if (n == 0) throw Error("new-lab: lab numbers start at 01 (the task ids are L1.1, L2.1, ...)");
    const fs::path skeleton = fs::path(root) / kSkeleton;
    if (!fs::is_directory(skeleton))
        throw Error(where(skeleton.string()) + "no skeleton here: new-lab runs in the instructor's repository");
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(root) / "labs", ec))
        if (e.is_directory() && e.path().filename().string().rfind(number + "-", 0) == 0)
            throw Error(where(e.path().string()) + "lab " + number + " exists already: its task ids would be L" +
                        std::to_string(n) + ".x too");
    std::string title = lab.title;
    if (title.empty()) {
        title = std::regex_replace(name, std::regex("-"), " ");
        title[0] = char(std::toupper(static_cast<unsigned char>(title[0])));
    }
    const std::vector<std::pair<std::string, std::string>> fills = {
        {"@ID@", lab.id},
        {"@N@", std::to_string(n)},
        {"@NAME@", name},
        {"@STEM@", std::regex_replace(name, std::regex("-"), "_")},
        {"@TITLE@", title}};

    // Everything is read and checked before anything is written.
    std::vector<std::pair<fs::path, std::string>> files;
    for (const auto& e : fs::recursive_directory_iterator(skeleton)) {
        if (!e.is_regular_file() || e.path().extension() != ".in") continue;
        std::string relative = fs::relative(e.path(), skeleton).string();
        relative = replaceAll(relative.substr(0, relative.size() - 3), fills);
        fs::path target = fs::path(root) / relative;
        if (fs::exists(target)) throw Error(where(target.string()) + "is already there: new-lab writes only new files");
        files.emplace_back(target, replaceAll(readTextFile(e.path().string()), fills));
    }
    std::sort(files.begin(), files.end());
    std::vector<std::string> written;
    try {
        for (const auto& [target, text] : files) {
            fs::create_directories(target.parent_path());
            writeFileAtomic(target.string(), text);
            if (target.extension() == ".sh")
                fs::permissions(target, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                                fs::perm_options::add);
            written.push_back(fs::relative(target, root).string());
        }
    } catch (...) {
        for (const std::string& w : written) fs::remove(fs::path(root) / w, ec);
        throw;
    }
    return written;
}

}  // namespace texmap
