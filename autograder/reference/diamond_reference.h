// diamond_reference.h: lab 4's images recomputed on the CPU in double
// precision, as lab 3's are (mirror_reference.h): from the rasterizer's own
// surface points and normals, every path through the stone is traced again,
// its exits and bounces, Schlick's weight and dispersion; the pictures are
// read as GL's LINEAR lookup at level 0. The answers: never exported.
#pragma once
#include "autograder/reference/mirror_reference.h"

namespace texmap {

struct StoneCheck : ShadingCheck {
    // Where the step weighs mirror against stone (5 and 7 with Fresnel): the
    // largest difference, in 8-bit steps, between the image Schlick's weight
    // gives and the one the exact Fresnel equations would give.
    int schlickVsExactSteps = 0;
    // Steps 4, 5 and 7: the most bounces a compared pixel's path took before
    // it left the stone, and the pixels whose path had still not left after
    // the reference's bounces (drawn as the trapped colour).
    int bouncesTaken = 0;
    long trapped = 0;
};

// Renders `scene` at `step` with `programs` (the solution's) and compares
// every covered pixel with the reference. Step 6 is rendered at diffGain 1,
// so none of its difference is clipped. Throws Error for a scene the
// reference does not handle (more than one object).
//
// What the reference does may differ from what the image does, to measure
// a method against a better answer (-1: as the scene says): `bounces`, as
// often as that (the image against a converged stone); `dispersion`, each
// channel its own index or not; `exactFresnel`, the exact equations'
// share in place of Schlick's.
struct StoneReference {
    int bounces = -1, dispersion = -1, exactFresnel = -1;
};
StoneCheck checkDiamondShading(const Scene& scene, const Lab& lab, ProgramCache& programs, int step,
                               StoneReference reference = {});

// Peter's dispersion formula for diamond's index, lambda in micrometres.
double peterIndex(double lambda);

// The share reflected, as the lab's schlick() and fresnelExact() define it,
// in double: c = dot(n, v) on the incident side, ratio = n_from / n_to.
double schlickShare(double c, double ratio);
double exactShare(double c, double ratio);

}  // namespace texmap
