// experiments.h: lab 1's error against run time. Each case is a scene and a
// texture drawn at one size; every filtering method is drawn on it, timed,
// and measured against the ground truth.
//
//   filters   seven scenes (a floor seen from 90, 30, 10 and 3 degrees above
//             it, down to grazing; a one-axis minification; a 45-degree
//             rotated one; a magnified close-up) x three textures (a
//             checkerboard, a photograph, the sinusoid)
//   growth    one floor at 128 to 1024 pixels square: how cost grows
//   backends  one floor on OSMesa, EGL and a GLFW window (under Xvfb here)
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "bench/shading.h"
#include "framework/context.h"

namespace texmap::bench {

struct Row {
    std::string experiment, scene, texture, backend, method, path;
    int size = 0;  // pixels on a side
    double rmse = 0, largest = 0, flicker = 0, contrast = 0, truthContrast = 0, ssim = 0;
    double fetches = 0, ms = 0, gpuMs = 0, truthConvergence = 0;
    long nonFinite = 0;
    bool pareto = false;
};

struct Options {
    // 01-filters: the filters, growth and backends experiments; 03-mirror
    // and 04-diamond: shading.h's.
    std::vector<std::string> labs{"01-filters", "03-mirror", "04-diamond"};
    bool quick = false;
    int warmup = 5, frames = 41;  // timed frames per method, at most
    double budget = 1.5;          // seconds of timing per method; at least 5 frames are kept
    int positions = 4;            // frames of motion for the flicker measure
    std::vector<Backend> backends{Backend::OSMesa, Backend::EGL, Backend::Window};
    // Told after each unit of work: units done, units in all, what was done
    // (the progress bar).
    std::function<void(int done, int total, const std::string& what)> progress;
};

struct Results {
    std::vector<Row> rows;
    std::vector<ShadingRow> shading;
    std::string renderer;                  // GL_RENDERER of the main context
    std::vector<std::string> unavailable;  // "window: why", for backends that could not run
    double truthLargest = 0;               // the largest one-pixel, one-channel difference between N and 2N
    long truthRefined = 0;                 // pixels estimated again at a larger N (TruthOptions::refineTo)
    long truthUnsettled = 0;               // of those, still over half a step apart at the largest
    double analyticLargest = 0;            // the one-axis sinusoid truth's largest distance from 1/2
};

// Runs the labs' experiments; makes its own contexts (the backends each in
// a child process of their own, before this one makes any).
Results runExperiments(const Options& options);

// The scenes' TOML, for the tests and for `texmap render`: `name` from
// sceneNames(), `texture` "checker", "photo" or "sinusoid".
std::vector<std::string> sceneNames();
std::string sceneToml(const std::string& name, const std::string& texture, int size);

// Two frame times closer than this ratio are one time: at 256x256 most
// methods take a tenth of a millisecond, and runs differ by more than
// their differences.
constexpr double kTimeTie = 1.1;

// Marks the rows of each case (experiment, scene, texture, size, backend)
// that no other row of it beats: no slower (within kTimeTie) and lower in
// error by more than the truth's tolerance, or faster (beyond kTimeTie)
// and no higher beyond it.
void markPareto(std::vector<Row>& rows);

}  // namespace texmap::bench
