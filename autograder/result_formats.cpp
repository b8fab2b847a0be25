#include "autograder/result_formats.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "framework/error.h"

namespace texmap {

namespace {

std::string fixed(double v, int digits = 2) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '&':
                out += "&amp;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                // XML 1.0 forbids most control characters, even escaped.
                if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
        }
    }
    return out;
}

}  // namespace

std::string formatText(const GradeResult& r, bool color) {
    auto paint = [&](const std::string& s, const char* code) {
        return color ? std::string("\033[") + code + "m" + s + "\033[0m" : s;
    };
    std::string out;
    std::map<std::string, std::pair<double, double>> perLab;
    char line[512];
    std::snprintf(line, sizeof line, "%-11s %-34s %-14s %s\n", "lab", "test", "verdict", "points");
    out += line;
    for (const auto& t : r.tests) {
        std::string verdict = verdictName(t.verdict);
        std::snprintf(line, sizeof line, "%-11s %-34s %-14s %s / %s\n", t.lab.c_str(), t.id.c_str(), verdict.c_str(),
                      fixed(t.score).c_str(), fixed(t.maxScore).c_str());
        out += t.verdict == Verdict::Pass ? std::string(line) : paint(line, "31");
        perLab[t.lab].first += t.score, perLab[t.lab].second += t.maxScore;
    }
    out += "\n";
    for (const auto& [lab, s] : perLab) out += lab + ": " + fixed(s.first) + " / " + fixed(s.second) + "\n";
    out +=
        paint("total: " + fixed(r.score()) + " / " + fixed(r.maxScore()), "1") + "  (" + fixed(r.seconds, 1) + " s)\n";
    // The most specific first: tests that name a known mistake, then the rest.
    std::vector<const TestResult*> order;
    for (const auto& t : r.tests)
        if (t.verdict != Verdict::Pass && t.metrics.contains("mistake")) order.push_back(&t);
    for (const auto& t : r.tests)
        if (t.verdict != Verdict::Pass && !t.metrics.contains("mistake")) order.push_back(&t);
    bool first = true;
    for (const TestResult* p : order) {
        const TestResult& t = *p;
        if (first) out += "\nWhat to fix:\n", first = false;
        out += "\n" + paint(t.lab + " " + t.id + " [" + verdictName(t.verdict) + "]", "1") + "\n  " + t.output + "\n";
    }
    for (const auto& n : r.notes) out += "\nnote: " + n + "\n";
    if (!r.ignored.empty()) {
        out += "\nignored " + std::to_string(r.ignored.size()) + " other file(s) in the submission:";
        for (size_t i = 0; i < r.ignored.size() && i < 10; ++i) out += " " + r.ignored[i];
        out += r.ignored.size() > 10 ? " ...\n" : "\n";
    }
    return out;
}

std::string formatJUnit(const GradeResult& r) {
    long failures = 0, errors = 0;
    for (const auto& t : r.tests) {
        if (t.verdict == Verdict::Fail)
            failures++;
        else if (t.verdict != Verdict::Pass)
            errors++;
    }
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"texmap\" tests=\"" +
                      std::to_string(r.tests.size()) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
                      std::to_string(errors) + "\" time=\"" + fixed(r.seconds, 3) + "\">\n";
    for (const auto& t : r.tests) {
        out += "  <testcase classname=\"" + xmlEscape(t.lab) + "\" name=\"" + xmlEscape(t.id) + "\" time=\"" +
               fixed(t.seconds, 3) + "\">";
        if (t.verdict == Verdict::Fail)
            out += "<failure message=\"" + xmlEscape(t.id) + "\">" + xmlEscape(t.output) + "</failure>";
        else if (t.verdict != Verdict::Pass)
            out += "<error type=\"" + std::string(verdictName(t.verdict)) + "\">" + xmlEscape(t.output) + "</error>";
        out += "</testcase>\n";
    }
    return out + "</testsuite>\n";
}

nlohmann::json formatGradescope(const GradeResult& r) {
    nlohmann::json tests = nlohmann::json::array();
    std::map<std::string, int> numbers;
    int labNumber = 0;
    for (const auto& t : r.tests) {
        if (!numbers.count(t.lab)) numbers[t.lab] = 0, ++labNumber;
        int n = ++numbers[t.lab];
        tests.push_back({{"name", t.lab + " " + t.id},
                         {"number", std::to_string(labNumber) + "." + std::to_string(n)},
                         {"score", t.score},
                         {"max_score", t.maxScore},
                         {"status", t.verdict == Verdict::Pass ? "passed" : "failed"},
                         {"output", std::string(verdictName(t.verdict)) + ": " + t.output},
                         {"output_format", "text"},
                         {"tags", {t.lab, t.kind}},
                         {"visibility", t.visibility}});
    }
    std::string summary = "Texmap Labs autograder. Renderer: " + r.renderer + ".";
    for (const auto& n : r.notes) summary += "\nNote: " + n;
    if (!r.ignored.empty())
        summary += "\nIgnored " + std::to_string(r.ignored.size()) + " other file(s) in the submission.";
    return {{"score", r.score()},      {"execution_time", r.seconds},   {"output", summary}, {"output_format", "text"},
            {"visibility", "visible"}, {"stdout_visibility", "hidden"}, {"tests", tests}};
}

std::string formatResult(const GradeResult& r, const std::string& format) {
    if (format == "text") return formatText(r, false);
    // Every message is printable UTF-8 already (grader.cpp); replace is the backstop.
    const auto replace = nlohmann::json::error_handler_t::replace;
    if (format == "json") return toJson(r).dump(2, ' ', false, replace) + "\n";
    if (format == "junit") return formatJUnit(r);
    if (format == "gradescope") return formatGradescope(r).dump(2, ' ', false, replace) + "\n";
    throw Error("unknown format '" + format + "' (text, json, junit, gradescope)");
}

}  // namespace texmap
