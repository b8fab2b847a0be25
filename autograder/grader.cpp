#include "autograder/grader.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "autograder/glsl_calls.h"
#include "autograder/root_cause.h"
#include "autograder/submission.h"
#include "framework/context.h"
#include "framework/error.h"
#include "framework/format.h"
#include "framework/image.h"

namespace texmap {

namespace {

using Clock = std::chrono::steady_clock;

// Reads JSON lines from a worker, each within its deadline.
class WorkerPipe {
  public:
    WorkerPipe(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
    ~WorkerPipe() { stop(); }

    // The next event, or null on timeout or end of stream (then `timedOut` says which).
    nlohmann::json next(double seconds, bool& timedOut) {
        timedOut = false;
        auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
        while (true) {
            size_t newline = buffer_.find('\n');
            if (newline != std::string::npos) {
                std::string line = buffer_.substr(0, newline);
                buffer_.erase(0, newline + 1);
                try {
                    return nlohmann::json::parse(line);
                } catch (const std::exception&) {
                    return nullptr;  // a corrupt line: treat the worker as crashed
                }
            }
            int left = int(std::chrono::duration<double, std::milli>(deadline - Clock::now()).count());
            if (left <= 0) return timedOut = true, nullptr;
            pollfd p{fd_, POLLIN, 0};
            int ready = poll(&p, 1, left);
            if (ready == 0) continue;
            if (ready < 0 && errno == EINTR) continue;
            char chunk[4096];
            ssize_t n = read(fd_, chunk, sizeof chunk);
            if (n <= 0) return nullptr;
            buffer_.append(chunk, size_t(n));
        }
    }

    // Kills the worker if it is still running; returns how it ended: "" for
    // killed here or exited, else the crash. `outOfTime` is set when the
    // kernel stopped it for its processor time (SIGXCPU): a timeout.
    std::string stop(bool* outOfTime = nullptr) {
        if (outOfTime) *outOfTime = false;
        if (pid_ == 0) close(fd_);  // a worker run in this process (startWorker): nothing to wait for
        if (pid_ <= 0) {
            pid_ = -1;
            return "";
        }
        int status = 0;
        // A worker that just wrote its last line may still be exiting: give it a moment.
        pid_t done = 0;
        for (int i = 0; i < 20 && (done = waitpid(pid_, &status, WNOHANG)) == 0; ++i) usleep(5000);
        if (done == 0) {
            kill(pid_, SIGKILL);
            while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
            }
        }
        pid_ = -1;
        close(fd_);
        if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU) {
            if (outOfTime) *outOfTime = true;
            return "";
        }
        if (WIFSIGNALED(status) && WTERMSIG(status) != SIGKILL)
            return std::string("the renderer crashed (") + strsignal(WTERMSIG(status)) + ")";
        return "";
    }

  private:
    pid_t pid_;
    int fd_;
    std::string buffer_;
};

// Seconds on the monotonic clock, which a worker and its parent share.
double secondsNow() {
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g s", s);
    return buf;
}

TestResult blank(const Lab& lab, const TestSpec& s, Verdict v, const std::string& output) {
    return resultOf(lab.id, s, v, output);
}

// A worker for the lab's tests [next, to), forked from this process once
// its one other thread, opening OpenImageIO, is done.
std::unique_ptr<WorkerPipe> startWorker(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, size_t next,
                                        size_t to, const GradeOptions& options) {
#ifdef __EMSCRIPTEN__
    // A page forks nothing: the worker runs here, to its end, into a file the
    // pipe then reads. No time limit holds (a loop that never ends hangs the
    // page's tab, not a grader), and the student runs only their own files.
    const std::string events = std::filesystem::temp_directory_path().string() + "/texmap-worker.jsonl";
    int out = open(events.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (out < 0) throw Error("cannot write " + events + " for the tests");
    runWorkerHere(lab, plan, shaderDir, next, to, out, options);
    close(out);
    int in = open(events.c_str(), O_RDONLY);
    if (in < 0) throw Error("cannot read " + events + " back");
    return std::make_unique<WorkerPipe>(0, in);
#else
    int fds[2];
    if (pipe(fds) != 0) throw Error("cannot create a pipe for the grading worker");
    std::fflush(stdout), std::fflush(stderr);
    finishLoadingImageFiles();  // no child inherits a half-opened loader
    const pid_t parent = getpid();
    pid_t pid = fork();
    if (pid < 0) throw Error("cannot start a grading worker");
    if (pid == 0) {
        dieWithParent(parent);
        close(fds[0]);
        runWorker(lab, plan, shaderDir, next, to, fds[1], options);
    }
    close(fds[1]);
    return std::make_unique<WorkerPipe>(pid, fds[0]);
#endif
}

// A run of a lab's tests in one worker at a time: the whole lab, or, when
// labs run side by side, its image tests and its function tests apart.
struct Shard {
    size_t lab, from, to;
};

// The lab's tests [from, to). `started`: its first worker, if it was started
// early to run beside another; `compileErrorAt`: the test that holds the
// lab's compiler message, once a shard has reported one.
// What a test not run because the submission's time ran out is told.
std::string budgetMessage(const GradeOptions& options) {
    return "not run: this submission's grading time (" + seconds(options.budgetSeconds) +
           ") was used up, most likely by tests that timed out before it; fix those and every test runs";
}

double budgetLeft(const GradeOptions& options) {
    return options.deadline > 0 ? options.deadline - secondsNow() : 1e9;
}

// A wall-clock bound several times a test's processor-time bound: only a
// worker that is stuck outside the processor (a driver waiting) meets it.
constexpr double kWallBackstop = 4;

void gradeShard(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, const GradeOptions& given,
                size_t from, size_t to, GradeResult& out, std::unique_ptr<WorkerPipe> started,
                std::string& compileErrorAt) {
    GradeOptions options = given;
    size_t next = from;
    auto outOfBudget = [&] {
        if (started) started->stop();
        for (; next < to; ++next)
            out.tests.push_back(blank(lab, plan.tests[next], Verdict::Timeout, budgetMessage(options)));
    };
    while (next < to) {
        if (budgetLeft(options) <= 0) return outOfBudget();
        std::unique_ptr<WorkerPipe> pipe =
            started ? std::move(started) : startWorker(lab, plan, shaderDir, next, to, options);
        WorkerPipe& worker = *pipe;
        bool timedOut = false;
        // Setting up is bounded by processor time in the worker (its
        // RLIMIT_CPU); the clock here is only the backstop for a hang.
        nlohmann::json e = worker.next(std::min(kWallBackstop * options.setupSeconds, budgetLeft(options)), timedOut);
        if (e.is_object() && e.contains("compile_error")) {
            // The compiler's message once, on the lab's first test; the others point there.
            if (compileErrorAt.empty()) {
                compileErrorAt = plan.tests[next].id();
                out.tests.push_back(
                    blank(lab, plan.tests[next], Verdict::CompileError, e["compile_error"].get<std::string>()));
                ++next;
            }
            for (; next < to; ++next)
                out.tests.push_back(
                    blank(lab, plan.tests[next], Verdict::CompileError,
                          "the lab's files do not compile: the compiler's message is under " + compileErrorAt));
            return;
        }
        if (!e.is_object() || !e.contains("ready")) {
            if (timedOut && budgetLeft(options) <= 0) return worker.stop(), outOfBudget();
            bool outOfTime = false;
            std::string why = timedOut ? "compiling and setting up took longer than " +
                                             seconds(kWallBackstop * options.setupSeconds) +
                                             " by the clock without finishing (the renderer hung?)"
                                       : worker.stop(&outOfTime);
            if (outOfTime)
                why = "compiling and setting up used more than " + seconds(options.setupSeconds) +
                      " of processor time, before any test ran: a shader far too large once its macros are "
                      "expanded, or a loop or array too large to compile, does this",
                timedOut = true;
            if (e.is_object() && e.contains("crash")) why = e["crash"].get<std::string>();
            // One cause for the whole lab, said once in words a student can use.
            if (why.rfind("the renderer crashed", 0) == 0)
                why +=
                    " while compiling the lab's programs, before any test ran: a shader far too large once its "
                    "macros are expanded, or a loop or array too large to compile, does this";
            for (; next < to; ++next)
                out.tests.push_back(blank(lab, plan.tests[next], timedOut ? Verdict::Timeout : Verdict::Crash,
                                          why.empty() ? "the renderer stopped before any test ran" : why));
            return;
        }
        if (out.renderer.empty()) out.renderer = e["ready"].get<std::string>();
        while (next < to) {
            const TestSpec& spec = plan.tests[next];
            const double limit = timeLimitOf(spec, options);
            e = worker.next(std::min(30.0, budgetLeft(options)), timedOut);  // "start" comes at once
            if (e.is_object() && e.contains("start")) {
                // Timed from when the worker began the test: it may have been
                // running beside another lab's while that one was read.
                double began = e.value("at", secondsNow()), spent = std::max(0.0, secondsNow() - began);
                e = worker.next(std::min(kWallBackstop * limit - spent, budgetLeft(options)), timedOut);
            }
            // Over its processor time, even if the result came: decided by
            // what the test used, never by when its line was read.
            const bool overCpu = e.is_object() && e.contains("result") && e.value("cpu", 0.0) > limit;
            const std::string limitText =
                seconds(limit) + " of processor time" +
                (options.limitScale < 1 ? " (a shorter limit: an earlier test of this lab timed out)" : "");
            if (overCpu) {
                out.tests.push_back(
                    blank(lab, spec, Verdict::Timeout,
                          "used more than " + limitText + " (an endless or very long loop in a shader?)"));
                next++;
                continue;
            }
            if (e.is_object() && e.contains("result")) {
                out.tests.push_back(testFromJson(e["result"]));
                next++;
                continue;
            }
            // Timed out or died: this test gets the verdict, a new worker takes the rest.
            bool outOfTime = false;
            std::string why = worker.stop(&outOfTime);
            if (timedOut && !outOfTime && budgetLeft(options) <= 0) return outOfBudget();
            if (outOfTime || timedOut) {
                out.tests.push_back(
                    blank(lab, spec, Verdict::Timeout,
                          outOfTime ? "used more than " + limitText + " (an endless or very long loop in a shader?)"
                                    : "took longer than " + seconds(kWallBackstop * limit) +
                                          " by the clock without finishing (the renderer hung?)"));
                // The loop that did it is likely in the tests after it too:
                // they get a quarter of their time, so the budget lasts.
                options.limitScale = std::min(options.limitScale, 0.25);
            } else {
                out.tests.push_back(
                    blank(lab, spec, Verdict::Crash, why.empty() ? "the renderer died during this test" : why));
            }
            next++;
            break;
        }
    }
}

// Every piece of text a result holds, for the clean-ups all of them need.
template <class F>
void forEachText(TestResult& t, F f) {
    f(t.summary);
    for (std::string& d : t.details) f(d);
    for (Hint& h : t.hints) f(h.text);
    for (FailingGroup& g : t.groups) f(g.simplest), f(g.worst);
}

}  // namespace

double timeLimitOf(const TestSpec& test, const GradeOptions& options) {
    return std::max(1.0, test.timeLimit * options.limitScale);
}

double processorSeconds() {
    rusage use{};
    getrusage(RUSAGE_SELF, &use);
    auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return s(use.ru_utime) + s(use.ru_stime);
}

void dieWithParent(pid_t parent) {
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
    // The parent may have died before the line above: then this one goes now.
    if (getppid() != parent) _exit(1);
}

const char* verdictName(Verdict v) {
    return kVerdicts[size_t(v)].name;
}

Verdict parseVerdict(const std::string& name) {
    for (const VerdictName& v : kVerdicts)
        if (name == v.name) return v.verdict;
    throw Error("unknown verdict '" + name + "'");
}

double GradeResult::score() const {
    double s = 0;
    for (const auto& t : tests) s += t.score;
    return s;
}

double GradeResult::maxScore() const {
    double s = 0;
    for (const auto& t : tests) s += t.maxScore;
    return s;
}

TestResult resultOf(const std::string& lab, const TestSpec& s, Verdict v, const std::string& summary) {
    TestResult r;
    r.lab = lab, r.id = s.id(), r.kind = s.kind, r.name = s.name, r.visibility = s.visibility, r.task = s.task;
    r.maxScore = s.points, r.verdict = v, r.summary = summary;
    r.score = v == Verdict::Pass ? s.points : 0;
    return r;
}

bool TestResult::named(const std::string& mistake) const {
    return std::find(mistakes.begin(), mistakes.end(), mistake) != mistakes.end();
}

bool TestResult::failsOrdinaryInputs() const {
    return groups.empty() || std::any_of(groups.begin(), groups.end(), [](const FailingGroup& g) { return !g.stiff; });
}

nlohmann::json toJson(const TestResult& t) {
    nlohmann::json hints = nlohmann::json::array(), groups = nlohmann::json::array();
    for (const Hint& h : t.hints) {
        nlohmann::json j = {{"kind", h.kind}, {"level", h.level}, {"text", h.text}};
        if (!h.mistake.empty()) j["mistake"] = h.mistake, j["task"] = h.task;
        if (!h.group.empty()) j["group"] = h.group;
        if (h.changesOutputs) j["changes_outputs"] = true;
        hints.push_back(j);
    }
    for (const FailingGroup& g : t.groups)
        groups.push_back({{"name", g.name},
                          {"wrong", g.wrong},
                          {"cases", g.total},
                          {"stiff", g.stiff},
                          {"earned", g.earned},
                          {"worth", g.worth},
                          {"simplest", g.simplest},
                          {"worst", g.worst}});
    nlohmann::json j = {{"lab", t.lab},
                        {"id", t.id},
                        {"kind", t.kind},
                        {"name", t.name},
                        {"visibility", t.visibility},
                        {"task", t.task},
                        {"score", t.score},
                        {"max_score", t.maxScore},
                        {"seconds", t.seconds},
                        {"verdict", verdictName(t.verdict)},
                        {"summary", t.summary},
                        {"details", t.details},
                        {"failing_groups", groups},
                        {"hints", hints},
                        {"mistakes", t.mistakes},
                        {"metrics", t.metrics}};
    if (!t.rootTask.empty()) j["root"] = {{"lab", t.rootLab}, {"task", t.rootTask}, {"function", t.rootFunction}};
    if (!t.isolatedFrom.empty()) j["isolated_from"] = t.isolatedFrom;
    return j;
}

TestResult testFromJson(const nlohmann::json& j) {
    TestResult t;
    t.lab = j.at("lab"), t.id = j.at("id"), t.kind = j.at("kind"), t.name = j.at("name");
    t.visibility = j.at("visibility"), t.score = j.at("score"), t.maxScore = j.at("max_score");
    t.task = j.value("task", "");
    t.seconds = j.at("seconds"), t.verdict = parseVerdict(j.at("verdict")), t.summary = j.at("summary");
    t.details = j.value("details", std::vector<std::string>{});
    for (const auto& h : j.value("hints", nlohmann::json::array()))
        t.hints.push_back({h.at("kind"), h.at("level"), h.at("text"), h.value("mistake", ""), h.value("task", ""),
                           h.value("group", ""), h.value("changes_outputs", false)});
    for (const auto& g : j.value("failing_groups", nlohmann::json::array()))
        t.groups.push_back({g.at("name"), g.at("wrong"), g.at("cases"), g.at("stiff"), g.at("earned"), g.at("worth"),
                            g.at("simplest"), g.at("worst")});
    t.mistakes = j.value("mistakes", std::vector<std::string>{});
    if (j.contains("root"))
        t.rootLab = j["root"].value("lab", t.lab), t.rootTask = j["root"].at("task"),
        t.rootFunction = j["root"].at("function");
    t.isolatedFrom = j.value("isolated_from", std::vector<std::string>{});
    t.metrics = j.value("metrics", nlohmann::json::object());
    return t;
}

nlohmann::json toJson(const GradeResult& r) {
    nlohmann::json tests = nlohmann::json::array();
    for (const auto& t : r.tests) tests.push_back(toJson(t));
    return {{"submission", r.submission}, {"hash", r.hash},
            {"hint_level", r.hintLevel},  {"renderer", r.renderer},
            {"score", r.score()},         {"max_score", r.maxScore()},
            {"seconds", r.seconds},       {"ignored", r.ignored},
            {"notes", r.notes},           {"tests", tests}};
}

GradeResult gradeFromJson(const nlohmann::json& j) {
    GradeResult r;
    r.submission = j.at("submission"), r.hash = j.at("hash"), r.renderer = j.value("renderer", "");
    r.hintLevel = j.value("hint_level", 1);
    r.seconds = j.at("seconds"), r.ignored = j.at("ignored").get<std::vector<std::string>>();
    r.notes = j.at("notes").get<std::vector<std::string>>();
    for (const auto& t : j.at("tests")) r.tests.push_back(testFromJson(t));
    return r;
}

GradeResult gradeSubmission(const std::string& dir, const GradeOptions& options) {
    auto t0 = Clock::now();
    // Before OpenImageIO's loader thread (the dynamic loader takes one library
    // at a time): each worker forked below then finds the driver loaded.
    loadDriver(parseBackend(options.backend));
    // Opened once here, while the plans and files are read, and inherited by
    // every worker: each image worker opening it again would pay each time.
    startLoadingImageFiles();
    prepareCallGraphs();  // the rule check's built-in tables, inherited by every worker
    std::vector<TestPlan> plans = loadPlans(projectRoot());
    if (!options.tasks.empty())
        for (TestPlan& plan : plans) {
            auto touched = [&](const TestSpec& t) {
                for (const std::string& task : options.tasks)
                    if (t.task == task || std::find(t.uses.begin(), t.uses.end(), task) != t.uses.end()) return true;
                return false;
            };
            plan.tests.erase(
                std::remove_if(plan.tests.begin(), plan.tests.end(), [&](const TestSpec& t) { return !touched(t); }),
                plan.tests.end());
        }
    if (!options.kind.empty())
        for (TestPlan& plan : plans)
            plan.tests.erase(std::remove_if(plan.tests.begin(), plan.tests.end(),
                                            [&](const TestSpec& t) { return t.kind != options.kind; }),
                             plan.tests.end());
    std::vector<const Lab*> labs;
    std::vector<const TestPlan*> chosen;
    for (const TestPlan& plan : plans) {
        if (!options.labs.empty() &&
            std::find(options.labs.begin(), options.labs.end(), plan.lab) == options.labs.end())
            continue;
        labs.push_back(&findLab(plan.lab));
        chosen.push_back(&plan);
    }
    if (labs.empty()) throw Error("nothing to grade: no test plan in " + projectRoot() + "/autograder/plans matches");
    GradeOptions timed = options;
    if (timed.budgetSeconds > 0) timed.deadline = secondsNow() + timed.budgetSeconds;
    Submission sub = collectSubmission(dir, labs, std::filesystem::temp_directory_path().string());
    GradeResult result;
    result.submission = dir, result.hash = sub.hash, result.notes = sub.notes;
    // A file of a lab left out (grade --lab) is that lab's to grade, not ignored.
    for (const std::string& f : sub.ignored) {
        bool otherLab = false;
        for (const TestPlan& plan : plans)
            for (const std::string& file : findLab(plan.lab).studentFiles)
                otherLab |= f == plan.lab + "/" + file || f == "labs/" + plan.lab + "/" + file;
        if (!otherLab) result.ignored.push_back(f);
    }
    try {
        // Labs whose files are all there get workers. Side by side, each lab
        // is split into runs of one kind of test (the image tests compile
        // the lab's programs, the function tests their probes), and up to
        // labsAtOnce shards run at once; results are still read in order.
        const size_t atOnce = size_t(std::max(1, options.labsAtOnce));
        std::vector<Shard> shards;
        for (size_t i = 0; i < labs.size(); ++i) {
            if (sub.refused.count(labs[i]->id) || sub.missing.count(labs[i]->id)) continue;
            const auto& tests = chosen[i]->tests;
            if (atOnce == 1) {
                shards.push_back({i, 0, tests.size()});
                continue;
            }
            for (size_t from = 0, to = 0; from < tests.size(); from = to) {
                while (to < tests.size() && tests[to].kind == tests[from].kind) ++to;
                shards.push_back({i, from, to});
            }
        }
        std::vector<std::unique_ptr<WorkerPipe>> early(shards.size());
        size_t started = 0;
        auto startAhead = [&](size_t upTo) {
            for (; atOnce > 1 && started < shards.size() && started < upTo; ++started) {
                const Shard& sh = shards[started];
                early[started] = startWorker(*labs[sh.lab], *chosen[sh.lab], sub.staging + "/" + labs[sh.lab]->id,
                                             sh.from, sh.to, timed);
            }
        };
        startAhead(atOnce);
        size_t shard = 0;
        for (size_t i = 0; i < labs.size(); ++i) {
            auto refused = sub.refused.find(labs[i]->id);
            if (refused != sub.refused.end()) {
                std::string why;
                for (const auto& f : refused->second) why += (why.empty() ? "" : "; ") + f;
                for (const TestSpec& s : chosen[i]->tests)
                    result.tests.push_back(blank(*labs[i], s, Verdict::Refused, "refused: " + why));
                continue;
            }
            auto missing = sub.missing.find(labs[i]->id);
            if (missing != sub.missing.end()) {
                std::string files, looked = labs[i]->id + "/, labs/" + labs[i]->id + "/ and the top folder";
                for (const auto& f : missing->second) {
                    files += (files.empty() ? "" : ", ") + f;
                    // A borrowed file ("03-mirror/mirror.glsl") is the student's own earlier lab.
                    if (size_t slash = f.find('/'); slash != std::string::npos)
                        looked = f.substr(0, slash) + "/, labs/" + f.substr(0, slash) + "/, " + labs[i]->id +
                                 "/ and the top folder; " + labs[i]->id + " calls your " + f.substr(0, slash) +
                                 " functions";
                }
                for (const TestSpec& s : chosen[i]->tests)
                    result.tests.push_back(
                        blank(*labs[i], s, Verdict::Missing,
                              "not found in the submission: " + files + " (looked in " + looked + ")"));
                continue;
            }
            size_t first = result.tests.size();
            std::string compileErrorAt;
            for (; shard < shards.size() && shards[shard].lab == i; ++shard) {
                const Shard& sh = shards[shard];
                gradeShard(*labs[i], *chosen[i], sub.staging + "/" + labs[i]->id, timed, sh.from, sh.to, result,
                           std::move(early[shard]), compileErrorAt);
                startAhead(shard + 1 + atOnce);
            }
            std::vector<TestResult> lab(result.tests.begin() + long(first), result.tests.end());
            explainFailures(*chosen[i], lab, studentCalls(labs[i]->functionFiles(sub.staging + "/" + labs[i]->id)));
            std::copy(lab.begin(), lab.end(), result.tests.begin() + long(first));
            // Messages name the student's file as it is in the submission, not
            // the private copy, and the lab's own files from the repository's top.
            for (size_t t = first; t < result.tests.size(); ++t)
                forEachText(result.tests[t], [&](std::string& text) {
                    for (const std::string& prefix : {sub.staging + "/", projectRoot() + "/"})
                        for (size_t at; (at = text.find(prefix)) != std::string::npos;) text.erase(at, prefix.size());
                });
        }
        pointAtBorrowedLabs(labs, result);
    } catch (...) {
        removeStaging(sub);
        throw;
    }
    removeStaging(sub);
    // Whatever a submission's names and bytes hold, what is shown is
    // printable UTF-8: a terminal's escape or a Latin-1 name is shown escaped.
    result.submission = printable(result.submission, true);
    for (std::string& name : result.ignored) name = printable(name, true);
    for (std::string& note : result.notes) note = printable(note, true);
    for (TestResult& t : result.tests) forEachText(t, [](std::string& text) { text = printable(text); });
    result.hintLevel = options.hintLevel;
    result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
}

}  // namespace texmap
