#include "mistakes.h"

#include <algorithm>
#include <filesystem>

#include "error.h"
#include "program.h"
#include "submission.h"

namespace texmap {

namespace fs = std::filesystem;

std::vector<Mistake> loadMistakes(const Lab& lab) {
    std::vector<Mistake> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(projectRoot() + "/autograder/mistakes/" + lab.id, ec)) {
        if (!e.is_directory()) continue;
        Mistake m{e.path().filename().string(), e.path().string(), ""};
        try {
            m.hint = readTextFile(m.dir + "/hint.txt");
        } catch (const Error&) {
            continue;  // a mistake without a hint helps nobody
        }
        while (!m.hint.empty() && std::isspace(static_cast<unsigned char>(m.hint.back()))) m.hint.pop_back();
        out.push_back(m);
    }
    std::sort(out.begin(), out.end(), [](const Mistake& a, const Mistake& b) { return a.name < b.name; });
    return out;
}

std::string mistakesHash(const Lab& lab) {
    std::vector<std::string> files;
    for (const Mistake& m : loadMistakes(lab)) {
        files.push_back(m.dir + "/hint.txt");
        for (const auto& f : lab.studentFiles) files.push_back(m.dir + "/" + f);
    }
    return hashFiles(files);
}

std::string signaturesPath(const std::string& lab) { return projectRoot() + "/autograder/golden/" + lab + "/mistakes.json"; }

std::string mistakeImagePath(const std::string& lab, const std::string& mistake, const TestSpec& t) {
    return projectRoot() + "/autograder/golden/" + lab + "/mistakes/" + mistake + "/" + t.name +
           (t.step ? "@" + std::to_string(t.step) : "") + ".png";
}

}  // namespace texmap
