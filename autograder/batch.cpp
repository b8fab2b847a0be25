#include "batch.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "context.h"
#include "error.h"
#include "files.h"
#include "formats.h"
#include "functions.h"
#include "image.h"
#include "program.h"
#include "report_html.h"
#include "submission.h"

namespace texmap {

namespace fs = std::filesystem;

std::string graderKey() {
    std::vector<std::string> files;
    for (const char* folder :
         {"/autograder/plans", "/autograder/golden", "/autograder/mistakes", "/autograder/probes"}) {
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(projectRoot() + folder, ec);
             it != fs::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file()) files.push_back(it->path().string());
    }
    std::sort(files.begin(), files.end());
    return hashFiles(files);
}

// The key of one submission: what it holds plus what grades it.
static std::string submissionKey(const std::string& dir, const std::string& grader) {
    std::vector<const Lab*> labs;
    for (const TestPlan& p : loadPlans(projectRoot())) labs.push_back(&findLab(p.lab));
    Submission sub = collectSubmission(dir, labs, fs::temp_directory_path().string());
    removeStaging(sub);
    return hashBytes(sub.hash, grader);
}

static void gradeOne(const BatchOptions& o, const std::string& name, const std::string& key) {
    std::string dir = o.out + "/students/" + name;
    GradeOptions g = o.grade;
    if (auto labs = o.labsOf.find(name); labs != o.labsOf.end()) g.labs = labs->second;
    if (o.report) g.reportDir = dir + "/report";
    GradeResult r = gradeSubmission(o.submissions + "/" + name, g);
    if (o.report) writeHtmlReport(r, dir + "/report");
    writeFileAtomic(dir + "/report.txt", formatText(r, false));
    nlohmann::json j = toJson(r);
    j["key"] = key;
    // Last: a result.json on disk means the student is done.
    writeFileAtomic(dir + "/result.json", j.dump(1) + "\n");
}

static std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

static void writeGradebook(const BatchOptions& o, const std::vector<std::string>& students) {
    std::vector<std::string> labs;
    for (const TestPlan& p : loadPlans(projectRoot())) labs.push_back(p.lab);
    std::string csv = "student,score,max_score";
    for (const auto& lab : labs) csv += "," + lab;
    csv += ",passed,failed,compile_error,timeout,crash,missing,seconds\n";
    for (const auto& name : students) {
        std::string path = o.out + "/students/" + name + "/result.json";
        GradeResult r;
        try {
            r = gradeFromJson(nlohmann::json::parse(readTextFile(path, 64 << 20)));
        } catch (const std::exception&) {
            csv += csvField(name) + ",,,";
            for (size_t i = 0; i < labs.size(); ++i) csv += ",";
            csv += "grading failed: see the batch log\n";
            continue;
        }
        std::map<std::string, double> perLab;
        int counts[6] = {};
        for (const auto& t : r.tests) perLab[t.lab] += t.score, counts[int(t.verdict)]++;
        char buf[64];
        std::snprintf(buf, sizeof buf, ",%.2f,%.2f", r.score(), r.maxScore());
        csv += csvField(name) + buf;
        for (const auto& lab : labs) std::snprintf(buf, sizeof buf, ",%.2f", perLab[lab]), csv += buf;
        for (int c : counts) csv += "," + std::to_string(c);
        std::snprintf(buf, sizeof buf, ",%.2f\n", r.seconds);
        csv += buf;
    }
    writeFileAtomic(o.out + "/gradebook.csv", csv);
}

BatchSummary gradeAll(const BatchOptions& o) {
    auto t0 = std::chrono::steady_clock::now();
    if (!fs::is_directory(o.submissions)) throw Error(where(o.submissions) + "no such folder of submissions");
    std::vector<std::string> students;
    for (const auto& e : fs::directory_iterator(o.submissions))
        if (e.is_directory() && !e.is_symlink()) students.push_back(e.path().filename().string());
    std::sort(students.begin(), students.end());
    std::string grader = graderKey();
    loadDriver(parseBackend(o.grade.backend));  // once here, not in each worker
    startLoadingImageFiles();                   // once here, inherited by every student's grader
    prepareFunctionCases();                     // once here, not once per student
    BatchSummary summary;
    std::map<pid_t, std::string> running;
    auto reap = [&](bool block) {
        int status = 0;
        pid_t pid = waitpid(-1, &status, block ? 0 : WNOHANG);
        if (pid <= 0) return;
        bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (!o.quiet || !ok) std::printf("%-24s %s\n", running[pid].c_str(), ok ? "graded" : "FAILED (see above)");
        ok ? summary.graded++ : summary.failed++;
        running.erase(pid);
    };
    for (const auto& name : students) {
        std::string key = submissionKey(o.submissions + "/" + name, grader);
        std::string previous = o.out + "/students/" + name + "/result.json";
        try {
            if (nlohmann::json::parse(readTextFile(previous, 64 << 20)).value("key", "") == key) {
                summary.reused++;
                continue;
            }
        } catch (const std::exception&) {
        }
        while (int(running.size()) >= std::max(1, o.jobs)) reap(true);
        std::fflush(stdout), std::fflush(stderr);
        finishLoadingImageFiles();  // no child inherits a half-opened loader
        pid_t pid = fork();
        if (pid == 0) {
            try {
                gradeOne(o, name, key);
                _exit(0);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
                _exit(1);
            }
        }
        running[pid] = name;
    }
    while (!running.empty()) reap(true);
    writeGradebook(o, students);
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return summary;
}

}  // namespace texmap
