#include "autograder/course.h"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "framework/files.h"
#include "framework/toml_reader.h"

namespace texmap {

Course loadCourse(const std::string& root) {
    Course c;
    const std::string path = root + "/autograder/course.toml";
    if (!std::filesystem::is_regular_file(path)) return c;
    const toml::table table = parseToml(readTextFile(path), path);
    TomlReader t(table, path, "");
    const std::string hints = t.string("hints", "concept");
    if (hints != "concept" && hints != "fix")
        t.fail(*t.node("hints"), "hints must be \"concept\" (the idea only) or \"fix\" (a known mistake's fix too)");
    c.hintLevel = hints == "fix" ? 2 : 1;
    c.fixAfterDue = t.boolean("fix_after_due", false);
    t.finish();
    return c;
}

std::time_t parseIsoTime(const std::string& text) {
    int y, mo, d, h, mi, n = 0;
    double s;
    if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%n", &y, &mo, &d, &h, &mi, &s, &n) != 6) return -1;
    std::tm tm{};
    tm.tm_year = y - 1900, tm.tm_mon = mo - 1, tm.tm_mday = d, tm.tm_hour = h, tm.tm_min = mi, tm.tm_sec = int(s);
    std::time_t t = timegm(&tm);
    const std::string zone = text.substr(size_t(n));
    int zh = 0, zm = 0;
    char sign = 0;
    if (zone.empty() || zone == "Z") return t;
    if (std::sscanf(zone.c_str(), "%c%2d:%2d", &sign, &zh, &zm) != 3 || (sign != '+' && sign != '-')) return -1;
    const long offset = (zh * 60L + zm) * 60L;
    return sign == '+' ? t - offset : t + offset;
}

int hintLevelFor(const Course& course, const std::string& metadataPath, std::time_t now) {
    if (!course.fixAfterDue || metadataPath.empty()) return course.hintLevel;
    try {
        nlohmann::json m = nlohmann::json::parse(readTextFile(metadataPath, 16 << 20));
        std::time_t due = parseIsoTime(m.at("assignment").at("due_date").get<std::string>());
        if (due >= 0 && now > due) return 2;
    } catch (const std::exception&) {
        // No due date to read: the course's level stands.
    }
    return course.hintLevel;
}

}  // namespace texmap
