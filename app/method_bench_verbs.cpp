// `texmap bench`: error against run time of the methods lab 1 teaches
// (bench/experiments.h). Only in the instructor's repository: the bench
// measures the solutions, and its ground truth is lab 1's sampling in C++.
#include "app/verbs.h"

#ifdef TEXMAP_HAVE_BENCH
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "bench/experiments.h"
#include "bench/report.h"
#include "bench/truth.h"
#include "bench/view_measure.h"
#include "framework/error.h"
#include "framework/lab.h"

namespace texmap {

// A bar on a terminal; elsewhere (a log, CI) a line at every tenth.
static void showProgress(int done, int total, const std::string& what) {
    static int lastTenth = -1;
    double share = total ? std::min(1.0, double(done) / total) : 1;
    if (isatty(2)) {
        int filled = int(share * 30);
        std::fprintf(stderr, "\r[%s%s] %3d%%  %-60.60s", std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(30 - filled), '-').c_str(), int(share * 100), what.c_str());
        if (done >= total) std::fprintf(stderr, "\n");
    } else if (int(share * 10) != lastTenth) {
        lastTenth = int(share * 10);
        std::fprintf(stderr, "bench: %3d%%  %s\n", int(share * 100), what.c_str());
    }
}

static int runBench(const std::string& out, const std::vector<std::string>& labNames, bool quick, bool noPlots,
                    const std::vector<std::string>& backends, const std::string& command) {
    std::vector<std::string> labs;
    for (const std::string& name : labNames) {
        const std::string id = findLab(name).id;
        if (id == "02-faces")
            throw Error(
                "bench: lab 02-faces has no error-against-time experiment: it maps a texture onto faces, with no "
                "choice of method to trade error for time (01-filters, 03-mirror and 04-diamond have one)");
        if (std::find(labs.begin(), labs.end(), id) == labs.end()) labs.push_back(id);
    }
    if (out.find('\'') != std::string::npos) throw Error("bench: --out must not contain a quote: " + out);
    if (!noPlots && std::system("command -v gnuplot > /dev/null 2>&1") != 0)
        throw Error(
            "bench: gnuplot is not on PATH; it draws the plots. `./texmap bench ...` installs it (the [bench] part "
            "of framework/packages/), or pass --no-plots for the CSV and the summary alone");
    bench::Options o;
    o.labs = labs;
    o.quick = quick;
    if (quick) o.warmup = 1, o.frames = 5, o.budget = 0.2, o.positions = 2;
    o.backends.clear();
    for (const std::string& b : backends) o.backends.push_back(parseBackend(b));
    o.progress = showProgress;
    auto t0 = std::chrono::steady_clock::now();
    bench::Results results = bench::runExperiments(o);
    bench::RunInfo info{command, int(sysconf(_SC_NPROCESSORS_ONLN)),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
    bench::writeResults(out, results, info, !noPlots);
    std::printf("wrote %s/summary.md, filters.csv, growth.csv, backends.csv, shading.csv%s\n", out.c_str(),
                noPlots ? "" : " and plots/*.svg");
    for (const bench::Row& r : results.rows)
        if (r.truthConvergence > bench::kTruthTolerance) {
            std::fprintf(stderr, "bench: the ground truth of %s %s did not converge (%.2e > %.2e)\n", r.scene.c_str(),
                         r.texture.c_str(), r.truthConvergence, bench::kTruthTolerance);
            return 1;
        }
    return 0;
}

void addMethodBenchVerbs(CLI::App& app, Verbs& verbs) {
    // The lab 1 window shows its error against the ground truth live.
    setViewMeasure("01-filters", bench::measureLab1View);
    auto out = std::make_shared<std::string>();
    auto labs =
        std::make_shared<std::vector<std::string>>(std::vector<std::string>{"01-filters", "03-mirror", "04-diamond"});
    auto quick = std::make_shared<bool>(false), noPlots = std::make_shared<bool>(false);
    auto replot = std::make_shared<std::string>();
    auto backends = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"osmesa", "egl", "window"});
    CLI::App* b = app.add_subcommand(
        "bench", "Error against run time of every filtering method, against a converged ground truth, plotted");
    b->add_option("--out", *out, "Folder for the CSVs, summary.md and plots/");
    b->add_option("--replot", *replot, "Draw DIR/plots/ again from DIR's CSVs, measuring nothing");
    b->add_option("--lab", *labs, "A lab measured (repeatable; default 01-filters, 03-mirror and 04-diamond)");
    b->add_flag("--quick", *quick, "A small run: small pictures, two lab 1 scenes, few frames (the test suite's)");
    b->add_flag("--no-plots", *noPlots, "Write the CSVs and the summary only (no gnuplot)");
    b->add_option("--backends", *backends, "Backends compared (osmesa, egl, window)")
        ->delimiter(',')
        ->check(CLI::IsMember({"osmesa", "egl", "window"}));
    verbs.add(b, [=] {
        if (!replot->empty()) {
            if (replot->find('\'') != std::string::npos)
                throw Error("bench: --replot must not contain a quote: " + *replot);
            if (!out->empty()) throw Error("bench: --replot DIR draws into DIR; give it without --out");
            bench::writePlots(*replot, bench::readResults(*replot));
            std::printf("drew %s/plots/ again from its CSVs\n", replot->c_str());
            return 0;
        }
        if (out->empty()) throw Error("bench: --out DIR is required (or --replot DIR)");
        std::string command =
            "texmap bench --out " + *out + (*quick ? " --quick" : "") + (*noPlots ? " --no-plots" : "");
        if (*labs != std::vector<std::string>{"01-filters", "03-mirror", "04-diamond"})
            for (const std::string& l : *labs) command += " --lab " + l;
        if (*backends != std::vector<std::string>{"osmesa", "egl", "window"})
            for (const std::string& b : *backends) command += " --backends " + b;
        return runBench(*out, *labs, *quick, *noPlots, *backends, command);
    });
}

}  // namespace texmap
#else
void texmap::addMethodBenchVerbs(CLI::App&, Verbs&) {}  // the student copy has no bench/
#endif
