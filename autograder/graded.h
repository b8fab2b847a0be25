// graded.h: one graded render. For a lab and a scene (and a step) this is
// the one place that says which scene file it is, the step it renders at,
// the format the grader compares in, where its golden image is and how
// strictly it is compared. `render`, `run`, `goldens`, the grader and the
// benchmarks all ask here.
#pragma once
#include <string>

#include "autograder/plan.h"
#include "framework/image.h"
#include "framework/lab.h"
#include "framework/program.h"
#include "framework/scene.h"

namespace texmap {

struct GradedRender {
    std::string lab;   // the lab's id
    std::string name;  // the scene's name in the lab's scenes/
    std::string scenePath, goldenPath;
    Scene scene;
    int step = 0;
    // Float, so NaN and Inf survive to be counted; golden PNGs are 8 bits.
    ColorFormat format = ColorFormat::RGBA32F;
    TestSpec test;  // the plan's entry (image tolerances); kind is empty when the plan has none
    bool graded() const { return !test.kind.empty(); }
};

GradedRender gradedRender(const Lab& lab, const TestSpec& test);
// For a scene name (or path) and an optional step: the plan's entry that
// renders that scene at that step, if there is one.
GradedRender gradedRender(const Lab& lab, const std::string& scene, int step = 0);
// The golden image for a scene at a step, "" when no plan entry makes one.
std::string goldenFor(const Lab& lab, const std::string& scene, int step);
// "plane.png", or "plane@5.png" for an entry that names its step.
std::string goldenFile(const TestSpec& test);
std::string goldenPath(const std::string& lab, const TestSpec& test);
// The golden's LOD envelope: the solution rendered again with lambda shifted
// by each of these, and per channel the smallest and the largest value of
// all the renders kept as two more images. A renderer whose LOD rounding
// differs from llvmpipe's by up to 0.1 still lands inside it.
inline constexpr float kLodEnvelopeShifts[] = {-0.1f, -0.05f, 0.05f, 0.1f};
struct GoldenImages {
    Image image, low, high;  // low and high are the image itself where no shift changes a pixel
};
// golden/<lab>/lod/<scene>[@step]-low.png and -high.png; `side` is "low" or "high".
std::string envelopePath(const std::string& lab, const TestSpec& test, const std::string& side);
GoldenImages loadGolden(const GradedRender& g);

// Renders in the grader's format; `lodShift` is added to every texture's
// LOD bias (the hardware's lambda and the lab's own alike), to check that a
// grade does not hang on one renderer's LOD rounding.
Image renderGraded(const GradedRender& g, const Lab& lab, ProgramCache& programs, float lodShift = 0);

}  // namespace texmap
