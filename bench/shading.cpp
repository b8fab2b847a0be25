#include "bench/shading.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <sstream>

#include "autograder/reference/diamond_reference.h"
#include "autograder/reference/mirror_reference.h"
#include "bench/methods.h"
#include "bench/report.h"
#include "framework/error.h"
#include "framework/files.h"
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

// Lab 3's cube of pictures, scaled about the sphere (side 8 times these:
// the last is cube-map-far's 800); lab 4's scenes for Schlick against exact.
const float kCubeScales[] = {1, 2, 4, 16, 100};
const char* const kFresnelScenes[] = {"fresnel", "bubble"};

int shadingUnits(const ShadingOptions& o) {
    int n = 0;
    for (const std::string& id : o.labs) {
        n += findLab(id).lastStep() + int(growthSizes(o.quick).size());
        if (id == "03-mirror") n += 2 * int(std::size(kCubeScales));  // steps 7 and 8
        // Each bounce count, Schlick and exact on each scene, dispersion off and on.
        if (id == "04-diamond") n += mostBounces() + 1 + 2 * int(std::size(kFresnelScenes)) + 2;
    }
    return n;
}

// The solution with schlick() returning the exact equations' share: their
// cost in the same program. The copy is written to `copy`.
static ProgramFiles exactFresnelFiles(const Lab& lab, const std::string& copy) {
    std::string dir = shaderDir(lab, true, ""), path = dir + "/diamond.glsl", text = readTextFile(path);
    const std::string head = "float schlick(float c, float ratio) {";
    size_t at = text.find(head);
    if (at == std::string::npos) throw Error(where(path) + "no `" + head + "` for the bench to replace");
    text.replace(at, head.size(),
                 "float fresnelExact(float c, float ratio);\n"
                 "float schlick(float c, float ratio) { return fresnelExact(c, ratio); }\n"
                 "float schlickAsWritten(float c, float ratio) {");
    writeFileAtomic(copy, text);
    ProgramFiles files = lab.programFiles(dir);
    std::replace(files.fragment.begin(), files.fragment.end(), path, copy);
    return files;
}

// A difference image's RMSE and largest channel, in 8-bit steps.
static void differenceSteps(const Image& difference, double& rmse, int& largest) {
    double sum = 0;
    float rgb[3];
    for (int y = 0; y < difference.height; ++y)
        for (int x = 0; x < difference.width; ++x) {
            difference.get(x, y, rgb, 3);
            for (float c : rgb) {
                double d = std::clamp(double(c), 0.0, 1.0) * 255;
                sum += d * d, largest = std::max(largest, int(std::lround(d)));
            }
        }
    rmse = std::sqrt(sum / (3.0 * difference.width * difference.height));
}

static void resize(Scene& scene, int width) {
    scene.height = std::max(1, int(std::lround(double(width) * scene.height / scene.width)));
    scene.width = width;
}

static ShadingRow measure(const std::string& experiment, const Scene& scene, const std::string& name, const Lab& lab,
                          ProgramCache& programs, int step, const ShadingOptions& o, StoneReference reference = {}) {
    ShadingRow row;
    row.experiment = experiment, row.lab = lab.id, row.scene = name, row.step = step, row.size = scene.width;
    row.height = scene.height;
    if (auto b = scene.params.find("bounces"); b != scene.params.end()) row.bounces = int(b->second.value);
    ShadingCheck check;
    if (lab.id == "04-diamond") {
        StoneCheck stone = checkDiamondShading(scene, lab, programs, step, reference);
        check = stone;
        bool weighs = step == 5 || (step == 7 && scene.param("fresnel", 1) >= 0.5);
        row.schlickVsExact = weighs && reference.exactFresnel <= 0 ? stone.schlickVsExactSteps : -1;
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
        if (id == "03-mirror") {
            // The cube map against the six hung pictures, the cube of
            // pictures growing about the sphere. The cube map looks r up
            // alone, the hung pictures where p + s r meets them: step 9's
            // difference at gain 1 is that parallax. Step 7 draws the hung
            // pictures alone, step 8 both (so the cube map's own cost is the
            // difference of the two). Side 800 is `cube-map-far`'s.
            Scene base = loadScene(lab.scenePath("cube-map"));
            if (o.quick) resize(base, 48);
            for (float k : kCubeScales) {
                Scene scene = base;
                for (PictureDesc& p : scene.pictures) p.origin *= k, p.width *= k, p.height *= k;
                scene.params["diffGain"].value = 1;
                for (int step : {7, 8}) {
                    ShadingRow row = measure("parallax", scene, "cube-map", lab, programs, step, o);
                    row.cubeSide = 8.0 * k;
                    if (step == 8) {
                        Scene floatScene = scene;
                        floatScene.format = ColorFormat::RGBA32F;
                        floatScene.background = glm::vec4(0, 0, 0, 1);  // off the sphere: no difference
                        differenceSteps(renderScene(floatScene, lab, programs, 9), row.parallaxRmse,
                                        row.parallaxLargest);
                    }
                    rows.push_back(row);
                }
            }
        }
        if (id == "04-diamond") {
            // The bounces step on its own scene: each count against the
            // reference at the same count (the solution's arithmetic), and
            // against a converged stone. Inside the stone total internal
            // reflection keeps all of the light, so a path's weight never
            // falls below half a step: converged means every path has left.
            std::string name = sceneShowingStep(lab, 4);
            Scene scene = loadScene(lab.scenePath(name));
            if (o.quick) resize(scene, 48);
            for (int b = 0, most = mostBounces(); b <= most; ++b) {
                scene.params["bounces"].value = b;
                ShadingRow row = measure("bounces", scene, name, lab, programs, 4, o);
                StoneCheck converged = checkDiamondShading(scene, lab, programs, 4, {kBounceCap});
                row.againstConverged = converged.meanSteps(), row.largestAgainstConverged = converged.worstSteps;
                row.convergedBounces = converged.bouncesTaken, row.trapped = converged.trapped;
                rows.push_back(row);
            }
            // Schlick against the exact Fresnel equations, each timed and
            // both against a reference weighed by the exact ones, on both
            // sides of the interface: light entering the stone (`fresnel`)
            // and leaving a bubble's denser medium (`bubble`).
            std::string copy = (std::filesystem::temp_directory_path() / "texmap-bench-exact-fresnel.glsl").string();
            ProgramCache exact(exactFresnelFiles(lab, copy));
            for (const char* name : kFresnelScenes) {
                Scene scene = loadScene(lab.scenePath(name));
                if (o.quick) resize(scene, 48);
                rows.push_back(measure("fresnel-schlick", scene, name, lab, programs, 5, o, {-1, -1, 1}));
                rows.push_back(measure("fresnel-exact", scene, name, lab, exact, 5, o, {-1, -1, 1}));
            }
            std::filesystem::remove(copy);
            // Dispersion: three traces a pixel against the colour error of
            // one, both against a reference with each channel's own index.
            Scene full = loadScene(lab.scenePath(lab.firstScene));
            if (o.quick) resize(full, 48);
            for (int on : {0, 1}) {
                full.params["dispersion"].value = float(on);
                rows.push_back(measure(on ? "dispersion-on" : "dispersion-off", full, lab.firstScene, lab, programs, 7,
                                       o, {-1, 1, -1}));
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
        "schlick_vs_exact_steps,against_converged_mean_steps,against_converged_largest_steps,converged_bounces,"
        "trapped,cube_side,parallax_rmse_steps,parallax_largest_steps,ms_per_frame,gpu_ms_per_frame\n";
    for (const ShadingRow& r : rows)
        out += format("%s,%s,%s,%d,%d,%d,%d,%ld,%ld,%d,%.4g,%ld,%ld,%d,%.4g,%d,%d,%ld,%.4g,%.4g,%d,%.4g,%.4g\n",
                      r.experiment.c_str(), r.lab.c_str(), r.scene.c_str(), r.step, r.size, r.height, r.bounces,
                      r.pixels, r.masked, r.largest, r.mean, r.overOne, r.nonFinite, r.schlickVsExact,
                      r.againstConverged, r.largestAgainstConverged, r.convergedBounces, r.trapped, r.cubeSide,
                      r.parallaxRmse, r.parallaxLargest, r.ms, r.gpuMs);
    return out;
}

std::vector<ShadingRow> parseShadingCsv(const std::string& csv, const std::string& path) {
    std::vector<ShadingRow> rows;
    CsvLines lines(csv, path, 23);
    for (size_t i = 0; i < lines.size(); ++i) {
        auto integer = [&](size_t k) { return long(lines.number(i, k)); };
        ShadingRow r;
        r.experiment = lines.text(i, 0), r.lab = lines.text(i, 1), r.scene = lines.text(i, 2);
        r.step = int(integer(3)), r.size = int(integer(4)), r.height = int(integer(5)), r.bounces = int(integer(6));
        r.pixels = integer(7), r.masked = integer(8), r.largest = int(integer(9));
        r.mean = lines.number(i, 10), r.overOne = integer(11), r.nonFinite = integer(12);
        r.schlickVsExact = int(integer(13)), r.againstConverged = lines.number(i, 14);
        r.largestAgainstConverged = int(integer(15)), r.convergedBounces = int(integer(16)), r.trapped = integer(17);
        r.cubeSide = lines.number(i, 18), r.parallaxRmse = lines.number(i, 19);
        r.parallaxLargest = int(integer(20));
        r.ms = lines.number(i, 21), r.gpuMs = lines.number(i, 22);
        rows.push_back(r);
    }
    return rows;
}

// The parallax rows at step 8 with the time of the hung pictures alone
// (the step 7 row of the same cube).
static std::vector<std::pair<const ShadingRow*, double>> parallaxWithHung(const std::vector<ShadingRow>& rows) {
    std::vector<std::pair<const ShadingRow*, double>> out;
    for (const ShadingRow& r : rows)
        if (r.experiment == "parallax" && r.step == 8)
            for (const ShadingRow& h : rows)
                if (h.experiment == "parallax" && h.step == 7 && h.cubeSide == r.cubeSide) out.push_back({&r, h.ms});
    return out;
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
        "Against the reference at the same count (the arithmetic), and against the converged stone (the "
        "answer).\n\n"
        "| bounces | largest vs reference | mean | mean vs converged | largest vs converged | ms | GPU ms |\n"
        "|---|---|---|---|---|---|---|\n";
    const ShadingRow* converged = nullptr;
    for (const ShadingRow& r : rows)
        if (r.experiment == "bounces")
            converged = &r, md += format("| %d | %d | %.3f | %.2f | %d | %.2f | %.2f |\n", r.bounces, r.largest, r.mean,
                                         r.againstConverged, r.largestAgainstConverged, r.ms, r.gpuMs);
    if (converged)
        md += format("\nThe converged stone took up to %d bounces; %ld pixels were still trapped after %d.\n",
                     converged->convergedBounces, converged->trapped, kBounceCap);
    md +=
        "\n### The cube map against the hung pictures: lab 3, the cube of pictures growing\n\n"
        "Step 7 draws the six hung pictures, step 8 them and the cube map; the parallax is the cube map's "
        "difference from the hung pictures (step 9 at gain 1) over the whole picture.\n\n"
        "| cube side | hung pictures ms | both ms | parallax RMSE | parallax largest |\n"
        "|---|---|---|---|---|\n";
    for (auto [r, hung] : parallaxWithHung(rows))
        md +=
            format("| %g | %.2f | %.2f | %.2f | %d |\n", r->cubeSide, hung, r->ms, r->parallaxRmse, r->parallaxLargest);
    md +=
        "\n### Schlick against the exact Fresnel equations, and dispersion\n\n"
        "Every row against the reference of the better method (the exact equations' share; each channel its own "
        "index), so the first of each pair is the method's error and the second the arithmetic's.\n\n"
        "| method | scene | step | largest | mean | over 1 step | ms | GPU ms |\n"
        "|---|---|---|---|---|---|---|---|\n";
    for (const ShadingRow& r : rows)
        if (r.experiment.rfind("fresnel-", 0) == 0 || r.experiment.rfind("dispersion-", 0) == 0)
            md += format("| %s | %s | %d | %d | %.3f | %ld | %.2f | %.2f |\n", r.experiment.c_str(), r.scene.c_str(),
                         r.step, r.largest, r.mean, r.overOne, r.ms, r.gpuMs);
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
    for (const ShadingRow& r : rows)
        if (r.experiment == "bounces") bounces += format("%d %.6g %.6g\n", r.bounces, r.againstConverged, r.ms);
    if (!bounces.empty()) {
        data.push_back({"data/bounces.dat", bounces});
        gp +=
            "unset label 1\nunset logscale\nset datafile missing '-'\nset yrange [0:*]\nset y2tics\n"
            "set output 'bounces.svg'\nset title 'lab 4, step 4: bounces against error and time'\n"
            "set xlabel 'bounces'\nset ylabel 'mean error against the converged stone (8-bit steps)'\n"
            "set y2label 'ms a frame'\n"
            "plot 'data/bounces.dat' using 1:2 with linespoints pt 7 title 'error', "
            "'' using 1:3 axes x1y2 with linespoints pt 5 title 'time'\n"
            "unset y2tics\nunset y2label\nset autoscale y\n";
    }
    std::string parallax;
    for (auto [r, hung] : parallaxWithHung(rows))
        parallax += format("%g %.6g %.6g %.6g\n", r->cubeSide, r->parallaxRmse, hung, r->ms);
    if (!parallax.empty()) {
        data.push_back({"data/parallax.dat", parallax});
        gp +=
            "unset label 1\nset logscale x\nset yrange [0:*]\nset y2tics\n"
            "set output 'parallax.svg'\nset title 'lab 3: the cube map against the hung pictures'\n"
            "set xlabel 'side of the cube of pictures'\nset ylabel 'parallax, RMSE (8-bit steps)'\n"
            "set y2label 'ms a frame'\n"
            "plot 'data/parallax.dat' using 1:2 with linespoints pt 7 title 'cube map error', "
            "'' using 1:3 axes x1y2 with linespoints pt 5 title 'hung pictures (step 7) ms', "
            "'' using 1:4 axes x1y2 with linespoints pt 9 title 'both (step 8) ms'\n"
            "unset y2tics\nunset y2label\nunset logscale\nset autoscale y\n";
    }
    std::string methods;
    for (const ShadingRow& r : rows)
        if (r.experiment.rfind("fresnel-", 0) == 0 || r.experiment.rfind("dispersion-", 0) == 0)
            methods += format("%.6g %.6g \"%s %s\"\n", r.ms, r.mean, r.experiment.c_str(), r.scene.c_str());
    if (!methods.empty()) {
        data.push_back({"data/lab4-methods.dat", methods});
        gp +=
            "unset label 1\nunset logscale\nset logscale y\n"
            "set output 'lab4-methods.svg'\nset title 'lab 4: each method against the better one, and its time'\n"
            "set xlabel 'ms a frame'\nset ylabel 'mean error against the better method (8-bit steps)'\n"
            "plot 'data/lab4-methods.dat' using 1:2 with points pt 7 notitle, "
            "'' using 1:2:3 with labels offset 1,0.5 left notitle\n"
            "unset logscale\n";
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
