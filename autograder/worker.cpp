// The grading worker: a child process that renders and probes one lab's
// submission. It reports over a pipe, one JSON line per event:
//   {"ready": renderer}          context made and programs compiled
//   {"compile_error": message}   the student's files do not compile
//   {"start": i}                 test i begins (the parent starts its clock)
//   {"result": {...}}            test i is done
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "autograder/compare.h"
#include "autograder/functions.h"
#include "autograder/glsl_calls.h"
#include "autograder/glsl_source.h"
#include "autograder/goldens.h"
#include "autograder/graded.h"
#include "autograder/grader.h"
#include "autograder/isolate.h"
#include "autograder/mistakes.h"
#include "autograder/output_patterns.h"
#include "autograder/probe.h"
#include "autograder/source_checks.h"
#include "framework/context.h"
#include "framework/files.h"
#include "framework/format.h"
#include "framework/framebuffer.h"
#include "framework/renderer.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

// The largest share of its tolerance a case of `group` used ("": every
// case): how much room the solution leaves, read from grade --solution.
double toleranceUsed(const FunctionCheck& check, const std::vector<FunctionCase>& cases, const std::string& group) {
    double used = 0;
    for (size_t i = 0; i < cases.size(); ++i)
        if (group.empty() || cases[i].group == group) used = std::max(used, check.caseUsed[i]);
    return std::isfinite(used) ? used : -1.0;
}

Sampler nearestSampler() {
    Sampler s;
    s.minFilter = s.magFilter = GL_NEAREST;
    return s;
}

void send(int fd, const nlohmann::json& j) {
    // Messages are made printable before they get here; replace is the
    // backstop that keeps one stray byte from losing the whole line.
    std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    for (size_t done = 0; done < line.size();) {
        ssize_t n = write(fd, line.data() + done, line.size() - done);
        if (n <= 0) _exit(3);  // the parent is gone
        done += size_t(n);
    }
}

class Worker {
  public:
    Worker(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, int fd, const GradeOptions& options)
        : lab_(lab), plan_(plan), shaderDir_(shaderDir), fd_(fd), options_(options) {}

    // Returns the worker's exit status (what runWorker exits with).
    int run(size_t from, size_t to) {
        // Setting up (the context, the first compile) gets the processor
        // time setupSeconds allows, whatever else the machine runs; each
        // test then gets its own (below).
        rlimit cpu{};
        getrlimit(RLIMIT_CPU, &cpu);
        cpu.rlim_cur = std::min(cpu.rlim_max, rlim_t(std::ceil(processorSeconds() + options_.setupSeconds)) + 1);
        setrlimit(RLIMIT_CPU, &cpu);
        try {
            preferQuickCompiles();  // one small picture a scene: compiling is the cost
            context_ = createHeadless(parseBackend(options_.backend));
        } catch (const Error& e) {
            send(fd_, {{"crash", std::string("no OpenGL context: ") + e.what()}});
            return 2;
        }
        nlohmann::json stubs = nlohmann::json::object();
        try {
            nlohmann::json manifest = nlohmann::json::parse(readTextFile(manifestPath(lab_.id), 16 << 20));
            stubs = manifest.value("stubs", stubs);
        } catch (const std::exception&) {
            // No manifest (no goldens yet): every test reports that on its own.
        }
        // Never throws: a rule it cannot check refuses its tasks instead.
        findings_ = checkSource(lab_, plan_, shaderDir_, stubs);
        // Each step is its own program, compiled when a test first needs it.
        programs_ = std::make_unique<ProgramCache>(lab_.programFiles(shaderDir_));
        try {
            compileFirstProgram(from, to);
        } catch (const Error& e) {
            send(fd_, {{"compile_error", printable(explainCompileError(e.what()))}});
            return 0;
        }
        if (options_.matchMistakes != GradeOptions::Matching::None) loadSignatures();
        send(fd_, {{"ready", context_->info().renderer + " (" + context_->info().backend + ")"}});
        for (size_t i = from; i < to; ++i) {
            // When it began, on the clock the parent shares, so a test's time
            // limit holds even while the parent reads another lab's worker.
            double at = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
            send(fd_, {{"start", i}, {"at", at}});
            auto t0 = std::chrono::steady_clock::now();
            // The kernel stops this process (SIGXCPU) once the test has used
            // its processor time, the driver's threads' included: a bound that
            // does not move with what else the machine runs. Whole seconds,
            // rounded up; the parent checks the exact use from "cpu".
            const double cpu0 = processorSeconds();
            rlimit cpu{};
            getrlimit(RLIMIT_CPU, &cpu);
            cpu.rlim_cur = std::min(cpu.rlim_max, rlim_t(std::ceil(cpu0 + timeLimitOf(plan_.tests[i], options_))) + 1);
            setrlimit(RLIMIT_CPU, &cpu);
            TestResult r;
            try {
                r = plan_.tests[i].kind == "image" ? imageTest(plan_.tests[i]) : functionTest(plan_.tests[i]);
            } catch (const ShaderError& e) {
                r = result(plan_.tests[i], Verdict::CompileError, explainCompileError(e.what()));
            } catch (const Error& e) {
                r = result(plan_.tests[i], Verdict::Crash, std::string("grader error: ") + e.what());
            } catch (const std::bad_alloc&) {
                r = result(plan_.tests[i], Verdict::Crash, "the renderer ran out of memory");
            } catch (const std::exception& e) {
                r = result(plan_.tests[i], Verdict::Crash, std::string("the renderer failed: ") + e.what());
            }
            r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            r.summary = printable(r.summary);  // a driver's log may quote a student's bytes (#error caf\xe9)
            send(fd_, {{"result", toJson(r)}, {"cpu", processorSeconds() - cpu0}});
        }
        return 0;
    }

  private:
    const Lab& lab_;
    const TestPlan& plan_;
    std::string shaderDir_;
    int fd_;
    GradeOptions options_;
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<ProgramCache> programs_;
    std::map<std::string, Program> probes_;                     // compiled before "ready", by suite
    std::map<std::string, std::vector<std::string>> isolated_;  // and what each was isolated from
    nlohmann::json signatures_ = nlohmann::json::object();      // golden/<lab>/mistakes.json's "mistakes"
    std::map<std::string, SolutionChange> mistakes_;            // their hints, from autograder/mistakes/<lab>/
    SourceFindings findings_;
    bool named_ = false;  // an image test of this worker has named a known mistake

    // Image signatures cost an image load and a comparison each; function
    // signatures cost nothing, so those are always compared.
    bool matching() const { return !(named_ && options_.matchMistakes == GradeOptions::Matching::UntilNamed); }

    // Whether the lab's and the student's files compile at all, with an
    // empty main: a file that does not is every test's failure (the
    // "compile_error"). A program that does not compile because of how it
    // calls the student's functions (a changed signature) fails only the
    // tests that use it. Then the first program these tests need, work they
    // need anyway: the first image test's variant, or the first probe.
    void compileFirstProgram(size_t from, size_t to) {
        std::vector<ShaderFile> fragment = lab_.functionFiles(shaderDir_);
        fragment.push_back({"the grader's compile check", "out vec4 c;\nvoid main() { c = vec4(0.0); }\n"});
        compileProgram({{"the grader's compile check", "void main() { gl_Position = vec4(0.0); }\n"}}, fragment);
        try {
            for (size_t i = from; i < to; ++i) {
                const TestSpec& t = plan_.tests[i];
                if (t.kind == "image") {
                    GradedRender g = gradedRender(lab_, t);
                    programs_->get(sceneDefines(g.scene, lab_, g.step));
                    return;
                }
                const FunctionSuite* suite = findFunctionSuite(lab_.id, t.name);
                if (!suite || !findings_.blocking({suite->task}, suite->task).empty()) continue;
                probes_[suite->name()] = probeFor(*suite, isolated_[suite->name()]);
                return;
            }
        } catch (const Error&) {
            // That test compiles it again (or loads its scene) and reports what went wrong.
        }
    }

    // The compiler's message, with what it leaves a student to work out:
    // an empty file, an error in the lab's own file that the student's
    // caused, recursion (which the driver reports at no line).
    std::string explainCompileError(const std::string& message) const {
        std::string before, after;
        for (const std::string& f : lab_.studentFiles) {
            std::string text = stripComments(readTextFile(shaderDir_ + "/" + f, kMaxStudentFileBytes + 16));
            if (text.find_first_not_of(" \t\r\n") == std::string::npos)
                before += lab_.id + "/" + f +
                          " is empty: every error below follows from that; start again from the "
                          "stub the lab shipped.\n";
        }
        size_t colon = message.find(':');
        std::string first = message.substr(0, colon);
        if (before.empty() && colon != std::string::npos && first.find(shaderDir_) == std::string::npos &&
            first.rfind(lab_.folder(), 0) == 0)
            after += "\n(This error is in the lab's own " + first.substr(lab_.folder().size() + 1) +
                     ", which calls your functions: check that your files define each one with the stub's name and "
                     "parameters.)";
        if (message.find("recursion") != std::string::npos) after += recursionAt();
        return before + message + after;
    }

    // Where a function calls itself, by way of others or not, from the call
    // graph as glslang reads it: "deep -> deep (01-filters/filters.glsl:12)".
    std::string recursionAt() const {
        try {
            GlslCallGraph graph = readCallGraph("#version 330 core\n", lab_.functionFiles(shaderDir_));
            std::string out;
            std::set<std::string> reported;
            for (const auto& [start, f] : graph.functions) {
                // Breadth first from start's callees back to start: the shortest cycle through it.
                std::map<std::string, std::string> from;
                std::vector<std::string> todo(f.calls.begin(), f.calls.end());
                for (const std::string& c : todo) from[c] = start;
                for (size_t i = 0; i < todo.size() && !from.count("\n"); ++i) {
                    if (todo[i] == start) {
                        from["\n"] = todo[i];
                        break;
                    }
                    auto g = graph.functions.find(todo[i]);
                    if (g == graph.functions.end()) continue;
                    for (const std::string& c : g->second.calls)
                        if (!from.count(c)) from[c] = todo[i], todo.push_back(c);
                }
                if (!from.count("\n") || reported.count(start)) continue;
                std::vector<std::string> cycle = {start};
                for (std::string at = from[start]; at != start; at = from[at]) cycle.push_back(at);
                std::string path = f.name;
                for (auto it = cycle.rbegin(); it != cycle.rend(); ++it)
                    path += " -> " + graph.functions[*it].name, reported.insert(*it);
                out += "\n" + f.where + ": " + path +
                       ": GLSL has no recursion (no function may call itself, directly or "
                       "through others); write it as a loop";
            }
            return out;
        } catch (const std::exception&) {
            return "";
        }
    }

    void loadSignatures() {
        try {
            signatures_ = nlohmann::json::parse(readTextFile(signaturesPath(lab_.id), 16 << 20)).at("mistakes");
            for (SolutionChange& m : loadMistakes(lab_)) mistakes_[m.name] = std::move(m);
        } catch (const std::exception&) {
            signatures_ = nlohmann::json::object();  // no signatures: failures just get no mistake named
        }
    }

    // A known mistake named in `r`: its two hints, the idea and the fix.
    void nameMistake(TestResult& r, const std::string& name) const {
        auto m = mistakes_.find(name);
        if (m == mistakes_.end() || r.named(name)) return;
        const nlohmann::json& sig = signatures_[name];
        bool outputs = false;  // recorded outputs of its own task's function
        for (const TestSpec& t : plan_.tests)
            if (t.kind == "function" && t.task == m->second.task)
                outputs |= sig.contains("functions") && sig["functions"].contains(t.name);
        r.mistakes.push_back(name);
        r.hints.push_back({"mistake", 1, m->second.concept, name, m->second.task, "", outputs});
        r.hints.push_back({"mistake", 2, m->second.text, name, m->second.task, "", outputs});
    }

    TestResult result(const TestSpec& s, Verdict v, const std::string& output) const {
        return resultOf(lab_.id, s, v, output);
    }

    TestResult imageTest(const TestSpec& s) {
        std::string blocked = findings_.blocking(s.uses, s.task);
        if (!blocked.empty() && !findings_.refuses(s.uses, s.task))
            return result(s, Verdict::Fail, "scene " + s.name + ": " + blocked);
        GradedRender g = gradedRender(lab_, s);
        if (!blocked.empty() && findings_.refuses(s.uses, s.task)) {
            // Refused only where the driver takes the program: one it cannot
            // compile either is a compile error, with the driver's message.
            programs_->get(sceneDefines(g.scene, lab_, g.step));
            return result(s, Verdict::Refused, "scene " + s.name + ": " + blocked);
        }
        const int step = g.step;
        if (!fs::is_regular_file(g.goldenPath))
            return result(s, Verdict::Crash, g.goldenPath + " is missing: the instructor must run `texmap goldens`");
        GoldenImages goldens = loadGolden(g);
        const Image& golden = goldens.image;
        Image yours = renderGraded(g, lab_, *programs_, options_.lodShift);
        ImageComparison c = compareImages(yours, goldens.low, goldens.high, s.fail);
        bool ok = passes(c, s.failPercent, s.hardFail);
        TestResult r = result(s, ok ? Verdict::Pass : Verdict::Fail, "");
        r.metrics = {{"failed_percent", c.failedPercent()},
                     {"fail", s.fail},
                     {"allowed_percent", s.failPercent},
                     {"max_error", c.maxNeighbourhoodError},
                     {"hard_fail", s.hardFail},
                     {"mean_error", c.meanError},
                     {"psnr", c.psnr},
                     {"non_finite", c.nonFinite},
                     {"step", step}};
        if (!options_.reportDir.empty()) {
            std::string file = goldenFile(s);
            std::string base = options_.reportDir + "/" + lab_.id + "/" + file.substr(0, file.size() - 4);
            saveImage(yours, base + "-yours.png");
            saveImage(golden, base + "-expected.png");
            saveImage(differenceImage(yours, golden, 8), base + "-difference.png");
        }
        std::string& out = r.summary;
        out = "scene " + s.name + " (step " + std::to_string(step) + "): ";
        if (c.sizeMismatch) return out += "image size differs from the golden image", r;
        out += percentAgainstLimit(c.failedPercent(), s.failPercent) + " of pixels differ by more than " +
               format("%.3g", s.fail);
        if (c.nonFinite)
            out += format("; %ld pixel%s NaN or infinite (normalize(0), 0/0, sqrt of a negative?)", c.nonFinite,
                          c.nonFinite == 1 ? " is" : "s are");
        else
            out += format("; largest difference %.3f (hard limit %.3g)", c.maxNeighbourhoodError, s.hardFail);
        if (ok) return r;
        float mine[4], want[4];
        yours.get(c.worstX, c.worstY, mine, 4);
        golden.get(c.worstX, c.worstY, want, 4);
        r.details.push_back("worst pixel " + format("(%d, %d)", c.worstX, c.worstY) + " (from the top left): yours " +
                            format("(%.3f, %.3f, %.3f)", double(mine[0]), double(mine[1]), double(mine[2])) +
                            ", expected " +
                            format("(%.3f, %.3f, %.3f)", double(want[0]), double(want[1]), double(want[2])));
        // The most specific word first: a known mistake these pixels match,
        // else the placeholder, else the scene's general hint.
        std::string mistake = matching() ? matchImageMistake(yours, c, s) : "";
        if (!mistake.empty()) {
            named_ = true;
            nameMistake(r, mistake);
        } else if (placeholderShare(yours) > 0.2) {
            r.hints.push_back(levelOneHint(
                "placeholder", "magenta is the TODO placeholder: a function this step calls is not written yet."));
        } else if (!s.hint.empty()) {
            r.hints.push_back(levelOneHint("test", s.hint));
        }
        return r;
    }

    // The mistake whose recorded image yours matches, and matches better
    // than the golden; empty if none.
    std::string matchImageMistake(const Image& yours, const ImageComparison& againstGolden, const TestSpec& s) {
        std::string best;
        MistakeMatcher matcher(yours, s.fail, s.failPercent, s.hardFail, againstGolden.meanError);
        for (auto& [name, sig] : signatures_.items()) {
            // The bound first: a candidate it rules out is not even looked for on disk.
            auto blocks = sig.find("blocks");  // absent in signatures made before them: read every image
            if (blocks != sig.end() && blocks->contains(s.id()) &&
                !matcher.mayBeCloser((*blocks)[s.id()].get<std::vector<double>>()))
                continue;
            std::string path = mistakeImagePath(lab_.id, name, s);
            if (!fs::is_regular_file(path)) continue;
            if (matcher.closer(loadImage(path))) best = name;
        }
        return best;
    }

    TestResult functionTest(const TestSpec& s) {
        const FunctionSuite* suite = findFunctionSuite(lab_.id, s.name);
        if (!suite) return result(s, Verdict::Crash, "grader error: no function suite '" + s.name + "' for " + lab_.id);
        std::string blocked = findings_.blocking({suite->task}, suite->task);
        if (!blocked.empty() && !findings_.refuses({suite->task}, suite->task))
            return result(s, Verdict::Fail, s.name + ": " + blocked);
        if (!blocked.empty()) {
            compileProbe(lab_, *suite, shaderDir_);  // as above: a program the driver rejects too is a compile error
            return result(s, Verdict::Refused, s.name + ": " + blocked);
        }
        auto early = probes_.find(suite->name());
        std::vector<std::string> isolatedFrom;
        Program probe = early != probes_.end() ? std::move(early->second) : probeFor(*suite, isolatedFrom);
        if (early != probes_.end()) isolatedFrom = isolated_[suite->name()];
        SuiteRun run = runSuite(*suite, probe, s.tolerance);
        const std::vector<FunctionCase>& cases = run.cases;
        const std::vector<Outputs>& outputs = run.outputs;
        FunctionCheck& check = run.check;
        if (std::string rule = hardwareRule(*suite);
            !rule.empty() && check.wrong && callsTheHardware(*suite, probe, cases, outputs))
            return result(s, Verdict::Fail,
                          s.name + ": breaks the lab's rule \"" + rule +
                              "\": its results change "
                              "when only the texture's own sampler settings (filter, wrap, "
                              "border, LOD bias) change, and only the hardware reads those");
        FunctionScore score = scoreFunction(s, cases, check);
        if (!score.problem.empty()) return result(s, Verdict::Crash, "grader error: " + score.problem);
        TestResult r = result(s, check.wrong ? Verdict::Fail : Verdict::Pass, "");
        r.score = score.points;
        r.isolatedFrom = isolatedFrom;
        r.metrics = {{"cases", check.total},
                     {"wrong", check.wrong},
                     {"non_finite", check.nonFinite},
                     {"max_error", std::isfinite(check.maxError) ? check.maxError : -1.0}};
        r.summary = s.name + ": " + std::to_string(check.total - check.wrong) + " of " + std::to_string(check.total) +
                    " cases right" + (check.wrong ? format(", %.2f of %g points", r.score, s.points) : "");
        if (long more = casesNotHere(*suite); more > 0) {
            r.summary +=
                format(" (the visible cases: the course's grader also runs %ld more, from the same groups)", more);
            r.metrics["cases_not_here"] = more;
        }
        nlohmann::json groups = nlohmann::json::array();
        for (const GroupResult& g : score.groups)
            groups.push_back({{"name", g.name},
                              {"cases", g.total},
                              {"wrong", g.wrong},
                              {"share", g.share},
                              {"earned", g.earned},
                              {"tolerance_used", toleranceUsed(check, cases, s.groups.empty() ? "" : g.name)}});
        r.metrics["groups"] = groups;
        if (!check.wrong) return r;
        // The most specific first: every known mistake whose recorded outputs
        // these are (two mistakes can move every point alike, a transposed
        // matrix and a missing shift, and then both are named).
        for (auto& [name, sig] : signatures_.items()) {
            if (!sig.contains("functions") || !sig["functions"].contains(s.name)) continue;
            if (!matchesRecordedOutputs(sig["functions"][s.name], cases, outputs, s.tolerance, check.caseWrong))
                continue;
            nameMistake(r, name);
        }
        for (const GroupResult& g : score.groups) {
            if (!g.wrong) continue;
            FailingGroup f{g.name,
                           g.wrong,
                           g.total,
                           g.stiff,
                           s.points * g.earned,
                           s.points * g.share,
                           caseLine(*suite, cases[size_t(g.simplest)], outputs[size_t(g.simplest)]),
                           ""};
            if (g.worst != g.simplest) f.worst = caseLine(*suite, cases[size_t(g.worst)], outputs[size_t(g.worst)]);
            r.groups.push_back(f);
            // A named mistake says it better than any group's general hint.
            if (!r.mistakes.empty()) continue;
            std::string pattern =
                outputPattern(*suite, cases, outputs, check.caseWrong, s.groups.empty() ? "" : g.name, s.tolerance);
            if (!pattern.empty()) r.hints.push_back(levelOneHint("outputs", pattern, g.name));
            if (!g.hint.empty()) r.hints.push_back(levelOneHint("group", g.hint, g.name));
        }
        if (check.nonFinite)
            r.details.push_back(std::to_string(check.nonFinite) + (check.nonFinite == 1
                                                                       ? " result was NaN or infinite"
                                                                       : " results were NaN or infinite"));
        if (!s.hint.empty() && r.mistakes.empty()) r.hints.push_back(levelOneHint("test", s.hint));
        return r;
    }

    // The suite's probe, isolated where the solutions are here (isolate.h).
    Program probeFor(const FunctionSuite& suite, std::vector<std::string>& isolatedFrom) {
        isolatedFrom.clear();
        if (!options_.isolateFunctions) return compileProbe(lab_, suite, shaderDir_);
        return isolatedProbe(lab_, plan_, suite, shaderDir_, isolatedFrom);
    }

    // A rule of the plan over this function, where the function takes a
    // sampler: then its behaviour shows the rule kept or broken.
    std::string hardwareRule(const FunctionSuite& suite) const {
        bool sampler = false;
        for (GlslType t : suite.parsed.inputs()) sampler |= t == GlslType::Sampler2D;
        for (const LabRule& rule : plan_.rules)
            if (sampler &&
                std::find(rule.functions.begin(), rule.functions.end(), suite.name()) != rule.functions.end())
                return rule.name;
        return "";
    }

    // The same cases with every texture read under plain sampler state
    // (nearest, repeat, no bias) instead of the probe's own: texelFetch reads
    // none of it, so a function that reads texels itself answers exactly as
    // before. Asked only when some case is wrong: the probe's textures are
    // bound under hostile state (code_textures.h), where no hardware read can
    // give the right answers, so all cases right means no hardware read that
    // matters, and a correct submission never pays for a second variant.
    bool callsTheHardware(const FunctionSuite& suite, Program& probe, const std::vector<FunctionCase>& cases,
                          const std::vector<Outputs>& before) {
        FunctionSuite other = suite;
        other.bind = [&suite](Program& p) {
            struct Keep {
                std::shared_ptr<void> suite;
                SamplerObject plain{nearestSampler()};
                ~Keep() {
                    for (GLuint unit = 0; unit < 7; ++unit) glBindSampler(unit, 0);
                }
            };
            auto keep = std::make_shared<Keep>();
            keep->suite = suite.bind ? suite.bind(p) : nullptr;
            for (GLuint unit = 0; unit < 7; ++unit) glBindSampler(unit, keep->plain.id());
            return std::shared_ptr<void>(keep);
        };
        std::vector<Outputs> after = runProbe(other, probe, cases);
        for (size_t i = 0; i < cases.size(); ++i)
            for (size_t k = 0; k < before[i].size(); ++k)
                if (before[i][k] != after[i][k] && !(std::isnan(before[i][k]) && std::isnan(after[i][k]))) return true;
        return false;
    }
};

}  // namespace

void runWorker(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, size_t from, size_t to, int fd,
               const GradeOptions& options) {
#if !defined(__SANITIZE_ADDRESS__)
    // ASan reserves terabytes of address space, so only plain builds get a cap.
    rlimit limit{rlim_t(options.memoryLimitMiB * 1024 * 1024), rlim_t(options.memoryLimitMiB * 1024 * 1024)};
    setrlimit(RLIMIT_AS, &limit);
#endif
    // Whatever happens, the worker ends here: returning would run the
    // parent's code (and its clean-up) in this process.
    _exit(runWorkerHere(lab, plan, shaderDir, from, to, fd, options));
}

int runWorkerHere(const Lab& lab, const TestPlan& plan, const std::string& shaderDir, size_t from, size_t to, int fd,
                  const GradeOptions& options) {
    const bool warnings = Program::warningsOn();
    Program::setWarnings(false);  // a stub leaves uniforms unused; that is no news to a student
    int status = 4;
    try {
        status = Worker(lab, plan, shaderDir, fd, options).run(from, std::min(to, plan.tests.size()));
    } catch (...) {
    }
    Program::setWarnings(warnings);
    return status;
}

}  // namespace texmap
