#include "bench/shading.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "autograder/reference/diamond_reference.h"
#include "autograder/reference/mirror_reference.h"
#include "bench/methods.h"
#include "bench/report.h"
#include "framework/error.h"
#include "framework/format.h"
#include "framework/framebuffer.h"
#include "framework/lab.h"
#include "framework/renderer.h"

namespace texmap::bench {

// Lab 4's largest `bounces`, as its parameter allows.
static int mostBounces() {
    for (const LabParam& p : findLab("04-diamond").params)
        if (p.name == "bounces") return int(p.hi);
    throw Error("bench: lab 04-diamond has no `bounces` parameter");
}

static std::vector<int> growthSizes(bool quick) {
    return quick ? std::vector<int>{32, 64} : std::vector<int>{128, 256, 512, 1024};
}

int shadingUnits(const ShadingOptions& o) {
    int n = 0;
    for (const std::string& id : o.labs) {
        n += findLab(id).lastStep() + int(growthSizes(o.quick).size());
        if (id == "04-diamond") n += mostBounces() + 1;
    }
    return n;
}

static void resize(Scene& scene, int width) {
    scene.height = std::max(1, int(std::lround(double(width) * scene.height / scene.width)));
    scene.width = width;
}

static ShadingRow measure(const std::string& experiment, const Scene& scene, const std::string& name, const Lab& lab,
                          ProgramCache& programs, int step, const ShadingOptions& o) {
    ShadingRow row;
    row.experiment = experiment, row.lab = lab.id, row.scene = name, row.step = step, row.size = scene.width;
    row.height = scene.height;
    if (auto b = scene.params.find("bounces"); b != scene.params.end()) row.bounces = int(b->second.value);
    ShadingCheck check;
    if (lab.id == "04-diamond") {
        StoneCheck stone = checkDiamondShading(scene, lab, programs, step);
        check = stone;
        bool weighs = step == 5 || (step == 7 && scene.param("fresnel", 1) >= 0.5);
        row.schlickVsExact = weighs ? stone.schlickVsExactSteps : -1;
    } else {
        check = checkMirrorShading(scene, lab, programs, step);
    }
    row.pixels = check.pixels, row.masked = check.masked, row.overOne = check.overOne;
    row.nonFinite = check.nonFinite, row.largest = check.worstSteps, row.mean = check.meanSteps();
    SceneRenderer renderer(scene, lab);
    Framebuffer target(scene.width, scene.height, ColorFormat::RGBA8, scene.depth);
    target.bind();
    FrameTimes t = timeFrames([&] { renderer.draw(programs, step, scene.camera, scene.width, scene.height); }, o.warmup,
                              o.frames, o.budget);
    row.ms = t.ms, row.gpuMs = t.gpuMs;
    if (o.progress) o.progress(experiment + ": " + lab.id + " " + name + format(" step %d", step));
    return row;
}

static double rmseSteps(const Image& a, const Image& b) {
    double sum = 0;
    long n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float p[3], q[3];
            a.get(x, y, p, 3), b.get(x, y, q, 3);
            for (int k = 0; k < 3; ++k) {
                double d = (std::clamp(double(p[k]), 0.0, 1.0) - std::clamp(double(q[k]), 0.0, 1.0)) * 255;
                sum += d * d, ++n;
            }
        }
    return n ? std::sqrt(sum / double(n)) : 0;
}

std::vector<ShadingRow> runShadingExperiments(const ShadingOptions& o) {
    std::vector<ShadingRow> rows;
    for (const std::string& id : o.labs) {
        const Lab& lab = findLab(id);
        ProgramCache programs(lab.programFiles(shaderDir(lab, true, "")));
        for (int step = 1; step <= lab.lastStep(); ++step) {
            std::string name = sceneShowingStep(lab, step);
            Scene scene = loadScene(lab.scenePath(name));
            if (o.quick) resize(scene, 48);
            rows.push_back(measure("steps", scene, name, lab, programs, step, o));
        }
        if (id == "04-diamond") {
            // The bounces step on its own scene: each count against the
            // reference, and the picture against the one at the most bounces.
            std::string name = sceneShowingStep(lab, 4);
            Scene scene = loadScene(lab.scenePath(name));
            if (o.quick) resize(scene, 48);
            std::vector<Image> pictures;
            std::vector<ShadingRow> counted;
            for (int b = 0, most = mostBounces(); b <= most; ++b) {
                scene.params["bounces"].value = b;
                counted.push_back(measure("bounces", scene, name, lab, programs, 4, o));
                Scene floatScene = scene;
                floatScene.format = ColorFormat::RGBA32F;
                pictures.push_back(renderScene(floatScene, lab, programs, 4));
            }
            for (size_t b = 0; b < counted.size(); ++b) {
                counted[b].againstMostBounces = rmseSteps(pictures[b], pictures.back());
                rows.push_back(counted[b]);
            }
        }
        // The first scene at its own step (lab 3's mirror, lab 4's full diamond) as the picture grows.
        for (int size : growthSizes(o.quick)) {
            Scene scene = loadScene(lab.scenePath(lab.firstScene));
            resize(scene, size);
            rows.push_back(measure("growth", scene, lab.firstScene, lab, programs, lab.stepFor(scene), o));
        }
    }
    return rows;
}

std::string shadingCsv(const std::vector<ShadingRow>& rows) {
    std::string out =
        "experiment,lab,scene,step,size,height,bounces,pixels,masked,largest_steps,mean_steps,over_one,non_finite,"
        "schlick_vs_exact_steps,against_most_bounces,ms_per_frame,gpu_ms_per_frame\n";
    for (const ShadingRow& r : rows)
        out += format("%s,%s,%s,%d,%d,%d,%d,%ld,%ld,%d,%.4g,%ld,%ld,%d,%.4g,%.4g,%.4g\n", r.experiment.c_str(),
                      r.lab.c_str(), r.scene.c_str(), r.step, r.size, r.height, r.bounces, r.pixels, r.masked,
                      r.largest, r.mean, r.overOne, r.nonFinite, r.schlickVsExact, r.againstMostBounces, r.ms, r.gpuMs);
    return out;
}

std::vector<ShadingRow> parseShadingCsv(const std::string& csv, const std::string& path) {
    std::vector<ShadingRow> rows;
    CsvLines lines(csv, path, 17);
    for (size_t i = 0; i < lines.size(); ++i) {
        auto integer = [&](size_t k) { return long(lines.number(i, k)); };
        ShadingRow r;
        r.experiment = lines.text(i, 0), r.lab = lines.text(i, 1), r.scene = lines.text(i, 2);
        r.step = int(integer(3)), r.size = int(integer(4)), r.height = int(integer(5)), r.bounces = int(integer(6));
        r.pixels = integer(7), r.masked = integer(8), r.largest = int(integer(9));
        r.mean = lines.number(i, 10), r.overOne = integer(11), r.nonFinite = integer(12);
        r.schlickVsExact = int(integer(13)), r.againstMostBounces = lines.number(i, 14);
        r.ms = lines.number(i, 15), r.gpuMs = lines.number(i, 16);
        rows.push_back(r);
    }
    return rows;
}

std::string shadingMarkdown(const std::vector<ShadingRow>& rows) {
    if (rows.empty()) return "";
    std::string md =
        "## Labs 3 and 4: shading against their double-precision references\n\n"
        "The solution in float against the CPU in double, every pixel the object covers (masked: hits within float "
        "error of a picture's border, left out). Errors in 8-bit steps; Schlick: its image against the exact Fresnel "
        "equations', where the step weighs mirror and stone.\n\n"
        "| lab | scene | step | size | pixels | masked | largest | mean | NaN/Inf | Schlick vs exact | ms | GPU ms |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ShadingRow& r : rows)
        if (r.experiment == "steps")
            md += format("| %s | %s | %d | %d | %ld | %ld | %d | %.3f | %ld | %s | %.2f | %.2f |\n", r.lab.c_str(),
                         r.scene.c_str(), r.step, r.size, r.pixels, r.masked, r.largest, r.mean, r.nonFinite,
                         r.schlickVsExact < 0 ? "" : std::to_string(r.schlickVsExact).c_str(), r.ms, r.gpuMs);
    md +=
        "\n### Bounces: lab 4's step 4, each count\n\n"
        "| bounces | largest vs reference | mean | RMSE against the most bounces | ms | GPU ms |\n"
        "|---|---|---|---|---|---|\n";
    for (const ShadingRow& r : rows)
        if (r.experiment == "bounces")
            md += format("| %d | %d | %.3f | %.2f | %.2f | %.2f |\n", r.bounces, r.largest, r.mean,
                         r.againstMostBounces, r.ms, r.gpuMs);
    md +=
        "\n### Growth: each lab's first scene at its own step\n\n"
        "| lab | scene | step | size | largest | mean | ms | GPU ms | ms per megapixel |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
    for (const ShadingRow& r : rows)
        if (r.experiment == "growth")
            md += format("| %s | %s | %d | %d | %d | %.3f | %.2f | %.2f | %.1f |\n", r.lab.c_str(), r.scene.c_str(),
                         r.step, r.size, r.largest, r.mean, r.ms, r.gpuMs, r.ms / (double(r.size) * r.height / 1e6));
    return md + "\n";
}

std::string shadingPlots(const std::vector<ShadingRow>& rows, std::vector<std::pair<std::string, std::string>>& data) {
    std::string bounces, gp;
    // The most bounces is the error's reference itself: no error point there.
    int most = 0;
    for (const ShadingRow& r : rows)
        if (r.experiment == "bounces") most = std::max(most, r.bounces);
    for (const ShadingRow& r : rows)
        if (r.experiment == "bounces")
            bounces += r.bounces == most ? format("%d - %.6g\n", r.bounces, r.ms)
                                         : format("%d %.6g %.6g\n", r.bounces, r.againstMostBounces, r.ms);
    if (!bounces.empty()) {
        data.push_back({"data/bounces.dat", bounces});
        gp +=
            "unset label 1\nunset logscale\nset datafile missing '-'\nset yrange [0:*]\nset y2tics\n"
            "set output 'bounces.svg'\nset title 'lab 4, step 4: bounces against error and time'\n"
            "set xlabel 'bounces'\nset ylabel 'RMSE against the most bounces (8-bit steps)'\nset y2label 'ms a frame'\n"
            "plot 'data/bounces.dat' using 1:2 with linespoints pt 7 title 'error', "
            "'' using 1:3 axes x1y2 with linespoints pt 5 title 'time'\n"
            "unset y2tics\nunset y2label\nset autoscale y\n";
    }
    std::map<std::string, std::string> growth;
    for (const ShadingRow& r : rows)
        if (r.experiment == "growth")
            growth[r.lab + " " + r.scene + format(" step %d", r.step)] +=
                format("%.0f %.6g\n", double(r.size) * r.height, r.ms);
    if (!growth.empty()) {
        std::string all;
        gp +=
            "set logscale xy\nset output 'shading-growth.svg'\nset title 'labs 3 and 4: time against pixels'\n"
            "set xlabel 'pixels'\nset ylabel 'ms a frame (median, glFinish included)'\nplot ";
        size_t i = 0;
        for (auto& [name, points] : growth) {
            all += points + "\n\n";
            gp += format("%s'data/shading-growth.dat' index %zu using 1:2 with linespoints title '%s'",
                         i ? ", \\\n     " : "", i, name.c_str());
            ++i;
        }
        data.push_back({"data/shading-growth.dat", all});
        gp += "\n";
    }
    return gp;
}

}  // namespace texmap::bench
