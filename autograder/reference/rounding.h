// rounding.h: the model every function test's tolerance is built from.
//
// A float32 + - * / rounds its exact result to the nearest float, off by at
// most u = 2^-24 of the result's size (GLSL 3.30 asks for IEEE 754 storage,
// and llvmpipe rounds to nearest). So a sum of n products of float terms,
// the largest of size T, is off by at most n u T, whatever order it is added
// in. A case's tolerance is that bound for the operations its answer needs,
// times its condition number where an input's own rounding is amplified
// (1 / |r'_z| for a ray meeting a plane, alpha for pow(x, alpha)). GLSL 3.30
// gives no bound for its built-ins (normalize, inversesqrt, sqrt, pow, the
// trigonometry): for them a measured floor of kBuiltin is added, which is
// about 17 u and more than llvmpipe ever used in the labs' cases (the margin
// each group uses: docs/instructor-guide.md, "Tolerances").
#pragma once

namespace texmap {

constexpr double kUnitRoundoff = 0x1p-24;
constexpr double kBuiltin = 1e-6;

// n float operations on terms of size up to `terms`, amplified by `condition`.
inline double roundingBound(double operations, double terms, double condition = 1) {
    return operations * kUnitRoundoff * terms * condition;
}

}  // namespace texmap
