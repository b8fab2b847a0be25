// shading.h: labs 3 and 4's error against run time. Each lecture step of
// the mirror and the diamond, drawn by the solution in float, against the
// double-precision CPU references the grader's own tests use
// (autograder/reference/mirror_reference.h, diamond_reference.h): largest
// and mean error in 8-bit steps, NaN or infinite values, time a frame;
// Schlick against the exact Fresnel equations where a step weighs them;
// the diamond's bounce count against its error (from a converged stone) and
// its time; and the cost
// as the picture grows.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace texmap::bench {

struct ShadingRow {
    // "steps", "bounces", "fresnel-schlick", "fresnel-exact",
    // "dispersion-off", "dispersion-on", "parallax", "growth"
    std::string experiment;
    std::string lab, scene;
    int step = 0, size = 0, height = 0;  // size: the picture's width; its height keeps the scene's ratio
    int bounces = -1;                    // lab 4's bounce count where it was set, else -1
    long pixels = 0, masked = 0, overOne = 0, nonFinite = 0;
    int largest = 0;          // 8-bit steps against the reference
    double mean = 0;          // mean of each pixel's largest channel error, 8-bit steps
    int schlickVsExact = -1;  // steps between Schlick's image and the exact equations'; -1 where unweighed
    // bounces: the picture against the converged stone (a reference that
    // bounces until every path has left, up to kBounceCap): mean and largest
    // error in 8-bit steps, and how many bounces that reference took and
    // the pixels still trapped after kBounceCap.
    // parallax: the side of the cube of pictures, and at step 8 the cube
    // map's difference from the hung pictures (step 9 at gain 1), RMSE over
    // the picture and largest, in 8-bit steps.
    double cubeSide = -1, parallaxRmse = -1;
    int parallaxLargest = -1;
    double againstConverged = -1;
    int largestAgainstConverged = -1, convergedBounces = -1;
    long trapped = -1;
    double ms = 0, gpuMs = 0;
};

constexpr int kBounceCap = 1000;

struct ShadingOptions {
    bool quick = false;
    int warmup = 5, frames = 41;
    double budget = 1.5;
    std::vector<std::string> labs{"03-mirror", "04-diamond"};
    std::function<void(const std::string& what)> progress;  // after each row
};

// Needs a current context.
std::vector<ShadingRow> runShadingExperiments(const ShadingOptions& options);
int shadingUnits(const ShadingOptions& options);  // the rows it will report, for the progress bar

std::string shadingCsv(const std::vector<ShadingRow>& rows);
std::vector<ShadingRow> parseShadingCsv(const std::string& csv, const std::string& path);  // what shadingCsv wrote
std::string shadingMarkdown(const std::vector<ShadingRow>& rows);
// gnuplot lines and their data files (name -> text) for the bounces plot
// and time against pixels.
std::string shadingPlots(const std::vector<ShadingRow>& rows, std::vector<std::pair<std::string, std::string>>& data);

}  // namespace texmap::bench
