// mirror_reference.h: lab 3's images recomputed on the CPU in double
// precision. The rasterizer's own surface points and normals are read back
// from float targets, so a triangle's edges are where the GPU put them and
// only the shading is compared: the lecture's formulas, and GL's LINEAR
// lookup of the picture at level 0. The answers: never exported.
#pragma once
#include "framework/lab.h"

namespace texmap {

struct ShadingCheck {
    long pixels = 0;     // covered by the object and compared
    long masked = 0;     // left out: a hit within float error of a picture's border
    long nonFinite = 0;  // NaN or infinite channels in the GPU's float render
    // Largest difference in 8-bit steps over the compared pixels; for the
    // amplified difference (step 9), of the difference before diffGain.
    int worstSteps = 0;
    long overOne = 0;  // compared pixels more than one step off
    // Sum over compared pixels of the largest channel's difference between
    // the reference and the float render, in 8-bit steps, unrounded.
    double sumSteps = 0;
    double meanSteps() const { return pixels ? sumSteps / double(pixels) : 0; }
};

// Renders `scene` at `step` with `programs` (the solution's) and compares
// every covered pixel with the reference. Throws Error for a scene the
// reference does not handle (more than one object).
ShadingCheck checkMirrorShading(const Scene& scene, const Lab& lab, ProgramCache& programs, int step);

}  // namespace texmap
