// mirror_reference.h: lab 3's images recomputed on the CPU in double
// precision. The rasterizer's own surface points and normals are read back
// from float targets, so a triangle's edges are where the GPU put them and
// only the shading is compared: the lecture's formulas, and GL's LINEAR
// lookup of the picture at level 0. The answers: never exported.
#pragma once
#include "autograder/reference/picture_reference.h"
#include "framework/lab.h"

namespace texmap {

// Renders `scene` at `step` with `programs` (the solution's) and compares
// every covered pixel with the reference. Throws Error for a scene the
// reference does not handle (more than one object).
ShadingCheck checkMirrorShading(const Scene& scene, const Lab& lab, ProgramCache& programs, int step);

}  // namespace texmap
