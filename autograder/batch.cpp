#include "autograder/batch.h"

#include <sys/wait.h>
#ifdef __APPLE__
#include <mach-o/dyld.h>
#endif
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "autograder/functions.h"
#include "autograder/glsl_calls.h"
#include "autograder/report_html.h"
#include "autograder/result_formats.h"
#include "autograder/submission.h"
#include "framework/context.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/format.h"
#include "framework/image.h"
#include "framework/program.h"

namespace texmap {

namespace fs = std::filesystem;

// The running program: the suites, the references and the grader are compiled into it.
static std::string programPath() {
#ifdef __APPLE__
    char path[4096];
    uint32_t size = sizeof path;
    return _NSGetExecutablePath(path, &size) == 0 ? std::string(path) : "";
#else
    std::error_code ec;
    return fs::read_symlink("/proc/self/exe", ec).string();
#endif
}

std::string graderKey() {
    std::vector<std::string> files;
    // Everything grading reads: the plans, goldens and known mistakes, the
    // recorded cases of a student copy, the labs' own files, scenes and
    // pictures, and the program with the suites and references in it.
    for (const char* folder :
         {"/autograder/plans", "/autograder/golden", "/autograder/mistakes", "/autograder/variants",
          "/autograder/cases", "/autograder/suites", "/autograder/reference", "/labs"}) {
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(projectRoot() + folder, ec);
             it != fs::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file(ec)) files.push_back(it->path().string());
    }
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
    if (std::string self = programPath(); !self.empty()) files.push_back(self);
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
    if (auto tasks = o.tasksOf.find(name); tasks != o.tasksOf.end()) g.tasks = tasks->second;
    if (o.report) g.reportDir = dir + "/report";
    GradeResult r = gradeSubmission(o.submissions + "/" + name, g);
    if (o.report) writeHtmlReport(r, dir + "/report");
    writeFileAtomic(dir + "/report.txt", formatText(r, false));
    nlohmann::json j = toJson(r);
    j["key"] = key;
    // Last: a result.json on disk means the student is done.
    writeFileAtomic(dir + "/result.json", j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

static std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

// One row per entry of the class folder: a student's grade, or why the
// entry was not graded (`notGraded`: name -> reason).
static void writeGradebook(const BatchOptions& o, const std::vector<std::string>& students,
                           const std::map<std::string, std::string>& notGraded) {
    std::vector<std::string> labs;
    for (const TestPlan& p : loadPlans(projectRoot())) labs.push_back(p.lab);
    std::string csv = "student,score,max_score";
    for (const auto& lab : labs) csv += "," + lab;
    for (const VerdictName& v : kVerdicts) csv += std::string(",") + v.column;
    csv += ",seconds,note\n";
    const std::string emptyFields(2 + labs.size() + kVerdictCount + 1, ',');
    std::vector<std::string> rows(students);
    for (const auto& [name, why] : notGraded) rows.push_back(name);
    std::sort(rows.begin(), rows.end());
    for (const auto& name : rows) {
        const std::string shown = csvField(printable(name, true));
        if (auto why = notGraded.find(name); why != notGraded.end()) {
            csv += shown + emptyFields + csvField("not graded: " + why->second) + "\n";
            continue;
        }
        std::string path = o.out + "/students/" + name + "/result.json";
        GradeResult r;
        try {
            r = gradeFromJson(nlohmann::json::parse(readTextFile(path, 64 << 20)));
        } catch (const std::exception&) {
            csv += shown + emptyFields + "grading failed: see the batch log\n";
            continue;
        }
        std::map<std::string, double> perLab;
        int counts[kVerdictCount] = {};
        for (const auto& t : r.tests) perLab[t.lab] += t.score, counts[size_t(t.verdict)]++;
        char buf[64];
        std::snprintf(buf, sizeof buf, ",%.2f,%.2f", r.score(), r.maxScore());
        csv += shown + buf;
        for (const auto& lab : labs) std::snprintf(buf, sizeof buf, ",%.2f", perLab[lab]), csv += buf;
        for (int c : counts) csv += "," + std::to_string(c);
        std::snprintf(buf, sizeof buf, ",%.2f,\n", r.seconds);
        csv += buf;
    }
    writeFileAtomic(o.out + "/gradebook.csv", csv);
}

// Why an entry of the class folder is no student's folder, or "" when it is one.
static std::string notAStudent(const fs::directory_entry& e) {
    std::error_code ec;
    const fs::file_status own = e.symlink_status(ec);
    const std::string name = e.path().filename().string();
    if (own.type() == fs::file_type::directory) return "";
    if (own.type() == fs::file_type::symlink)
        return "a symbolic link (to " + printable(fs::read_symlink(e.path(), ec).string(), true) +
               "); put the student's folder itself here";
    std::string lower = name;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* archive : {".zip", ".tar", ".tar.gz", ".tgz", ".7z", ".rar"})
        if (lower.size() > std::strlen(archive) &&
            lower.compare(lower.size() - std::strlen(archive), std::string::npos, archive) == 0)
            return "an archive, not a folder; extract it into a folder of its own";
    return "a file, not a folder of the student's work";
}

// One batch at a time writes a results folder: an flock on OUT/.lock, held
// by this process and the graders it forks (they die with it: dieWithParent).
// A rerun right after a kill -9 waits for the last of those to go.
static int lockResults(const std::string& out) {
    fs::create_directories(out);
    const std::string path = out + "/.lock";
    int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(where(path) + "cannot open the results folder's lock");
    for (int tries = 0; flock(fd, LOCK_EX | LOCK_NB) != 0; ++tries) {
        if (errno != EWOULDBLOCK && errno != EINTR) throw Error(where(path) + "cannot lock the results folder");
        if (tries == 50) {
            char owner[32] = {};
            ssize_t n = pread(fd, owner, sizeof owner - 1, 0);
            close(fd);
            throw Error(where(out) + "another texmap grade-all is writing these results (pid " +
                        (n > 0 ? std::string(owner, size_t(n)) : std::string("unknown")) +
                        "); wait for it or stop it first");
        }
        usleep(100000);
    }
    std::string pid = std::to_string(getpid());
    if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
        throw Error(where(path) + "cannot write the lock's owner");
    return fd;
}

BatchSummary gradeAll(const BatchOptions& o) {
    auto t0 = std::chrono::steady_clock::now();
    if (!fs::is_directory(o.submissions)) throw Error(where(o.submissions) + "no such folder of submissions");
    struct Held {
        int fd;
        ~Held() { close(fd); }
    } lock{lockResults(o.out)};
    std::vector<std::string> students;
    std::map<std::string, std::string> notGraded;
    for (const auto& e : fs::directory_iterator(o.submissions)) {
        std::string name = e.path().filename().string(), why = notAStudent(e);
        if (why.empty()) {
            students.push_back(name);
        } else if (name[0] == '.') {
            std::printf("%-24s skipped: hidden, %s\n", printable(name, true).c_str(), why.c_str());
        } else {
            notGraded[name] = why;
            std::printf("%-24s not graded: %s\n", printable(name, true).c_str(), why.c_str());
        }
    }
    std::sort(students.begin(), students.end());
    std::string grader = graderKey();
    loadDriver(parseBackend(o.grade.backend));  // once here, not in each worker
    startLoadingImageFiles();                   // once here, inherited by every student's grader
    prepareFunctionCases();                     // once here, not once per student
    prepareCallGraphs();                        // glslang's built-in tables, the same
    BatchSummary summary;
    std::map<pid_t, std::string> running;
    auto reap = [&](bool block) {
        int status = 0;
        pid_t pid = waitpid(-1, &status, block ? 0 : WNOHANG);
        if (pid <= 0) return;
        bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (!o.quiet || !ok)
            std::printf("%-24s %s\n", printable(running[pid], true).c_str(), ok ? "graded" : "FAILED (see above)");
        ok ? summary.graded++ : summary.failed++;
        running.erase(pid);
    };
    for (const auto& name : students) {
        // What is graded of this student is part of the key too.
        std::string scope;
        for (const auto* of : {&o.labsOf, &o.tasksOf})
            if (auto it = of->find(name); it != of->end())
                for (const std::string& s : it->second) scope += s + '\0';
        std::string key = submissionKey(o.submissions + "/" + name, grader + scope);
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
        const pid_t parent = getpid();
        pid_t pid = fork();
        if (pid < 0) throw Error("cannot start a grader for " + printable(name, true));
        if (pid == 0) {
            dieWithParent(parent);  // a batch killed with -9 leaves no grader racing its rerun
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
    writeGradebook(o, students, notGraded);
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return summary;
}

}  // namespace texmap
