#include "bench/report.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "bench/truth.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/format.h"

namespace texmap::bench {

namespace fs = std::filesystem;

static const char* kHeader =
    "experiment,scene,texture,size,backend,method,path,rmse,largest,flicker,contrast,truth_contrast,ssim,"
    "fetches_per_pixel,ms_per_frame,gpu_ms_per_frame,truth_convergence,non_finite,pareto\n";

std::string rowsCsv(const std::vector<Row>& rows) {
    std::string out = kHeader;
    for (const Row& r : rows)
        out += format("%s,%s,%s,%d,%s,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4g,%.4g,%.4g,%.3g,%ld,%d\n",
                      r.experiment.c_str(), r.scene.c_str(), r.texture.c_str(), r.size, r.backend.c_str(),
                      r.method.c_str(), r.path.c_str(), r.rmse, r.largest, r.flicker, r.contrast, r.truthContrast,
                      r.ssim, r.fetches, r.ms, r.gpuMs, r.truthConvergence, r.nonFinite, int(r.pareto));
    return out;
}

Results readResults(const std::string& dir) {
    Results res;
    auto read = [&](const std::string& name) {
        std::string path = dir + "/" + name;
        if (!fs::is_regular_file(path)) throw Error(path + ": no such file (a folder `texmap bench --out` wrote?)");
        return readTextFile(path, size_t(64) << 20);
    };
    for (const char* e : {"filters", "growth", "backends"})
        for (Row& r : parseRowsCsv(read(std::string(e) + ".csv"), dir + "/" + e + ".csv")) res.rows.push_back(r);
    res.shading = parseShadingCsv(read("shading.csv"), dir + "/shading.csv");
    return res;
}

CsvLines::CsvLines(const std::string& csv, const std::string& path, size_t count) : path_(path) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);  // the header
    for (int number = 2; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        Line l{number, {}};
        std::stringstream fields(line);
        for (std::string x; std::getline(fields, x, ',');) l.fields.push_back(x);
        if (l.fields.size() != count)
            throw Error(where(path, number) + std::to_string(l.fields.size()) + " fields, not " +
                        std::to_string(count));
        lines_.push_back(l);
    }
}

double CsvLines::number(size_t line, size_t field) const {
    const std::string& x = lines_[line].fields[field];
    try {
        size_t used = 0;
        double v = std::stod(x, &used);
        if (used == x.size()) return v;
    } catch (const std::exception&) {
    }
    throw Error(where(path_, lines_[line].number) + "field " + std::to_string(field + 1) + " is not a number: '" + x +
                "'");
}

std::vector<Row> parseRowsCsv(const std::string& csv, const std::string& path) {
    std::vector<Row> rows;
    CsvLines lines(csv, path, 19);
    for (size_t i = 0; i < lines.size(); ++i) {
        auto text = [&](size_t k) { return lines.text(i, k); };
        auto number = [&](size_t k) { return lines.number(i, k); };
        Row r;
        r.experiment = text(0), r.scene = text(1), r.texture = text(2), r.size = int(number(3)), r.backend = text(4);
        r.method = text(5), r.path = text(6);
        double* numbers[] = {&r.rmse, &r.largest, &r.flicker, &r.contrast, &r.truthContrast,
                             &r.ssim, &r.fetches, &r.ms,      &r.gpuMs,    &r.truthConvergence};
        for (size_t k = 0; k < 10; ++k) *numbers[k] = number(7 + k);
        r.nonFinite = long(number(17)), r.pareto = number(18) != 0;
        rows.push_back(r);
    }
    return rows;
}

static std::vector<Row> only(const std::vector<Row>& rows, const std::string& experiment) {
    std::vector<Row> out;
    for (const Row& r : rows)
        if (r.experiment == experiment) out.push_back(r);
    return out;
}

static std::string label(const Row& r) {
    return r.method + (r.path == "shader" ? " (shader)" : "");
}

// The cases of an experiment in the order their rows came.
static std::vector<std::pair<std::string, std::vector<Row>>> cases(const std::vector<Row>& rows) {
    std::vector<std::pair<std::string, std::vector<Row>>> out;
    for (const Row& r : rows) {
        std::string key = r.scene + ", " + r.texture + format(", %dx%d", r.size, r.size);
        if (out.empty() || out.back().first != key) out.push_back({key, {}});
        out.back().second.push_back(r);
    }
    return out;
}

static std::string frontOf(const std::vector<Row>& rows) {
    std::vector<Row> front;
    for (const Row& r : rows)
        if (r.pareto) front.push_back(r);
    std::sort(front.begin(), front.end(), [](const Row& a, const Row& b) { return a.ms < b.ms; });
    std::string s;
    for (const Row& r : front) s += (s.empty() ? "" : " → ") + label(r);
    return s;
}

std::string summaryMarkdown(const Results& res, const RunInfo& info) {
    std::vector<Row> filters = only(res.rows, "filters"), growth = only(res.rows, "growth"),
                     backends = only(res.rows, "backends");
    double convergence = 0;
    long nonFinite = 0;
    for (const Row& r : res.rows) convergence = std::max(convergence, r.truthConvergence), nonFinite += r.nonFinite;
    std::string md = "# Error against run time\n\n";
    md += format("`%s` on %s, %d cores, %.0f s.\n\n", info.command.c_str(), res.renderer.c_str(), info.cores,
                 info.seconds);
    if (res.rows.empty()) return md + shadingMarkdown(res.shading);
    md += "## Lab 1: filters\n\n";
    md += format(
        "- **Ground truth**: the box integral over each pixel of the bilinear level-0 texture, in double "
        "precision, sampled at the centres of an Nx x Ny grid of cells and again of a 2Nx x 2Ny one. The largest "
        "RMSE between the two over all cases is %.2e; the tolerance is %.2e (half an 8-bit step), so %s. The "
        "largest difference in one channel of one pixel is %.2e (%.2f of an 8-bit step): a pixel still more "
        "than half a step apart is estimated again at twice N, up to %d in each direction (%ld pixels were, "
        "%ld of them still apart at %d). An error within the tolerance of the first of a rank shares its rank "
        "(=).\n",
        convergence, kTruthTolerance, convergence <= kTruthTolerance ? "every truth is accepted" : "SOME TRUTH IS NOT",
        res.truthLargest, res.truthLargest * 255, TruthOptions{}.refineTo, res.truthRefined, res.truthUnsettled,
        TruthOptions{}.refineTo);
    md += format(
        "- **Analytic check**: at 8 texels a pixel the sinusoid's box average is exactly 1/2; the truth of "
        "one-axis/sinusoid is at most %.2e from it.\n",
        res.analyticLargest);
    md += format("- NaN or infinite values in any method's picture: %ld.\n", nonFinite);
    md +=
        "- Errors in 8-bit steps (1/255). Flicker: the RMS frame-to-frame change the motion does not explain. "
        "Contrast: the sinusoid's, the method's over the truth's (under 1 blurs, over 1 aliases). Texels: read a "
        "pixel by GL's rules. Times: median ms a frame, glFinish included, and GL_TIME_ELAPSED.\n\n";
    md += "### Every method on every scene and texture\n\n";
    for (auto& [name, rows] : cases(filters)) {
        std::vector<Row> sorted = rows;
        std::stable_sort(sorted.begin(), sorted.end(), [](const Row& a, const Row& b) { return a.rmse < b.rmse; });
        md += "#### " + name + "\n\nPareto front (fastest first): " + frontOf(rows) + "\n\n";
        md += "| rank | method | RMSE | largest | flicker | SSIM | contrast | texels | ms | GPU ms | front |\n";
        md += "|---|---|---|---|---|---|---|---|---|---|---|\n";
        int rank = 0;
        double last = -1;
        for (size_t i = 0; i < sorted.size(); ++i) {
            const Row& r = sorted[i];
            bool tie = i > 0 && r.rmse - last <= kTruthTolerance;
            if (!tie) rank = int(i) + 1, last = r.rmse;
            std::string c = r.texture == "sinusoid" && r.truthContrast > 0.01
                                ? format("%.2f", r.contrast / r.truthContrast)
                                : std::string("");
            md += format("| %s%d | %s | %.2f | %.1f | %.2f | %.3f | %s | %.1f | %.2f | %.2f | %s |\n", tie ? "=" : "",
                         rank, label(r).c_str(), r.rmse * 255, r.largest * 255, r.flicker * 255, r.ssim, c.c_str(),
                         r.fetches, r.ms, r.gpuMs, r.pareto ? "yes" : "");
        }
        md += "\n";
    }
    if (!growth.empty()) {
        std::set<int> sizes;
        for (const Row& r : growth) sizes.insert(r.size);
        md += "### Growth: floor-10, checker, ms a frame against pixels\n\n| method |";
        for (int s : sizes) md += format(" %dx%d |", s, s);
        md += " ms per megapixel at the largest |\n|---|";
        for (size_t i = 0; i <= sizes.size(); ++i) md += "---|";
        md += "\n";
        std::vector<std::string> order;
        std::map<std::string, std::map<int, double>> ms;
        for (const Row& r : growth) {
            if (!ms.count(label(r))) order.push_back(label(r));
            ms[label(r)][r.size] = r.ms;
        }
        int largest = *sizes.rbegin();
        for (const std::string& m : order) {
            md += "| " + m + " |";
            for (int s : sizes) md += format(" %.2f |", ms[m][s]);
            md += format(" %.1f |\n", ms[m][largest] / (double(largest) * largest / 1e6));
        }
        md += "\n";
    }
    md += "### Backends: floor-10, checker, ms a frame\n\n";
    std::vector<std::string> names;
    std::vector<std::string> order;
    std::map<std::string, std::map<std::string, Row>> by;
    for (const Row& r : backends) {
        if (std::find(names.begin(), names.end(), r.backend) == names.end()) names.push_back(r.backend);
        if (!by.count(label(r))) order.push_back(label(r));
        by[label(r)][r.backend] = r;
    }
    if (!names.empty()) {
        md += "| method |";
        for (const std::string& b : names) md += " " + b + " ms | " + b + " RMSE |";
        md += "\n|---|";
        for (size_t i = 0; i < names.size(); ++i) md += "---|---|";
        md += "\n";
        for (const std::string& m : order) {
            md += "| " + m + " |";
            for (const std::string& b : names) {
                auto it = by[m].find(b);
                md += it == by[m].end() ? " | |" : format(" %.2f | %.2f |", it->second.ms, it->second.rmse * 255);
            }
            md += "\n";
        }
        md += "\n";
    }
    for (const std::string& u : res.unavailable) md += "- Not measured: " + u + "\n";
    return md + "\n" + shadingMarkdown(res.shading);
}

static std::string inQuotes(const std::string& s) {
    return "\"" + s + "\"";
}

// The plots' point labels: the method names would cover each other.
static std::string shortName(const std::string& method) {
    const std::map<std::string, std::string> names = {{"NEAREST", "N"},
                                                      {"LINEAR", "L"},
                                                      {"NEAREST_MIPMAP_NEAREST", "NMN"},
                                                      {"LINEAR_MIPMAP_NEAREST", "LMN"},
                                                      {"NEAREST_MIPMAP_LINEAR", "NML"},
                                                      {"LINEAR_MIPMAP_LINEAR", "LML"},
                                                      {"aniso 2x", "A2"},
                                                      {"aniso 4x", "A4"},
                                                      {"aniso 8x", "A8"},
                                                      {"aniso 16x", "A16"},
                                                      {"trilinear 2x2", "S2"},
                                                      {"trilinear 4x4", "S4"}};
    auto it = names.find(method);
    return it == names.end() ? method : it->second;
}

static const char* kLegend =
    "N, L: NEAREST, LINEAR; NMN, LMN, NML, LML: the MIPMAP filters (LML trilinear); "
    "A2-A16: anisotropic 2x-16x; S2, S4: trilinear supersampled 2x2, 4x4";

// One error-against-time plot per case of the filters experiment; one
// time-against-pixels plot.
static std::string plotScript(const Results& res, std::map<std::string, std::string>& data) {
    std::string gp =
        "# Made by texmap bench: run `gnuplot plots.gp` in this folder to draw the SVGs again.\n"
        "set terminal svg size 800,520 dynamic font 'sans,11' background rgb 'white'\n"
        "set termoption noenhanced\nset logscale xy\nset grid\nset key outside right top\nset bmargin 5\n";
    for (auto& [name, rows] : cases(only(res.rows, "filters"))) {
        const Row& first = rows.front();
        std::string file = "filters-" + first.scene + "-" + first.texture;
        std::string points, front;
        std::vector<Row> sorted = rows;
        std::sort(sorted.begin(), sorted.end(), [](const Row& a, const Row& b) { return a.ms < b.ms; });
        for (const Row& r : sorted) {
            points += format("%.6g %.6g %d %s\n", r.ms, std::max(r.rmse * 255, 1e-3), r.path == "shader",
                             inQuotes(shortName(r.method)).c_str());
            if (r.pareto) front += format("%.6g %.6g\n", r.ms, std::max(r.rmse * 255, 1e-3));
        }
        data["data/" + file + ".dat"] = points + "\n\n" + front;
        gp += "set output '" + file + ".svg'\nset label 1 '" + std::string(kLegend) +
              "' at screen 0.01, 0.02 font ',8'\n";
        gp += "set title '" + name + ": error against time, one point a method'\n";
        gp +=
            "set xlabel 'ms a frame (median, glFinish included)'\nset ylabel 'RMSE against the ground truth (8-bit "
            "steps)'\n";
        gp += "plot 'data/" + file +
              ".dat' index 1 using 1:2 with lines lw 2 lc rgb '#888888' title 'Pareto front', \\\n"
              "     '' index 0 using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#1f5fa8' title 'hardware "
              "sampler', \\\n"
              "     '' index 0 using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 0.9 lc rgb '#c0392b' title 'shader "
              "sampler (solution)', \\\n"
              "     '' index 0 using 1:2:4 with labels font ',7' offset 0.6,0.5 left notitle\n";
    }
    std::vector<Row> growth = only(res.rows, "growth");
    if (!growth.empty()) {
        std::vector<std::string> order;
        std::map<std::string, std::string> series;
        for (const Row& r : growth) {
            std::string key = label(r);
            if (!series.count(key)) order.push_back(key);
            series[key] += format("%.0f %.6g\n", double(r.size) * r.size, r.ms);
        }
        gp += "unset label 1\nset output 'growth.svg'\nset title 'floor-10, checker: time against pixels'\n";
        gp += "set xlabel 'pixels'\nset ylabel 'ms a frame (median, glFinish included)'\nplot ";
        std::string all;
        for (size_t i = 0; i < order.size(); ++i) all += series[order[i]] + "\n\n";
        data["data/growth.dat"] = all;
        for (size_t i = 0; i < order.size(); ++i)
            gp += format("%s'data/growth.dat' index %zu using 1:2 with linespoints title %s", i ? ", \\\n     " : "", i,
                         inQuotes(order[i]).c_str());
        gp += "\n";
    }
    return gp;
}

void writeResults(const std::string& dir, const Results& res, const RunInfo& info, bool plots) {
    fs::create_directories(dir);
    for (const char* e : {"filters", "growth", "backends"})
        writeFileAtomic(dir + "/" + e + ".csv", rowsCsv(only(res.rows, e)));
    writeFileAtomic(dir + "/shading.csv", shadingCsv(res.shading));
    writeFileAtomic(dir + "/summary.md", summaryMarkdown(res, info));
    if (plots) writePlots(dir, res);
}

void writePlots(const std::string& dir, const Results& res) {
    std::map<std::string, std::string> data;
    std::string script = plotScript(res, data);
    std::vector<std::pair<std::string, std::string>> shading;
    script += shadingPlots(res.shading, shading);
    for (auto& [file, text] : shading) data[file] = text;
    fs::create_directories(dir + "/plots/data");
    for (auto& [file, text] : data) writeFileAtomic(dir + "/plots/" + file, text);
    writeFileAtomic(dir + "/plots/plots.gp", script);
    std::string log = dir + "/plots/gnuplot.log";
    std::string command = "cd '" + dir + "/plots' && gnuplot plots.gp > gnuplot.log 2>&1";
    if (std::system(command.c_str()) != 0)
        throw Error(dir + "/plots/plots.gp: gnuplot failed; its messages are in " + log);
    fs::remove(log);
}

}  // namespace texmap::bench
