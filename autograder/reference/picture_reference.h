// picture_reference.h: lab 3's hung pictures in double precision, for the
// double references of labs 3 and 4: the pictures' texels as uploaded, GL's
// LINEAR lookup at level 0, and a ray's hit on a picture with a flag where
// float rounding could decide it either way. The answers: never exported.
#pragma once
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "framework/program.h"
#include "framework/scene.h"

namespace texmap {

// A picture's texels as uploaded (RGBA8, row 0 at t = 0), read with
// LINEAR and CLAMP_TO_EDGE at level 0 as GL 4.6 section 8.14.2 states.
struct Texels {
    int width = 0, height = 0;
    std::vector<glm::dvec4> texel;
    glm::dvec4 at(long i, long j) const;
    glm::dvec4 bilinear(glm::dvec2 xy) const;
};

// Throws Error naming the scene's line for a texture the reference does not
// read as the lab's pictures are read (LINEAR, CLAMP_TO_EDGE, flip = false).
Texels texelsOf(const Scene& scene, const std::string& name);

// A hung picture in double: T R S from the scene's values, inverted exactly.
struct PictureRef {
    glm::dmat4 model2picture;
    Texels texels;
};
std::vector<PictureRef> picturesOf(const Scene& scene, const glm::dmat4& model2world);

// One ray against one picture: s (or -1) and xy, and whether the hit lies
// so close to the border, or the ray so close to the plane, that float
// rounding may decide it either way.
struct Hit {
    double s = -1;
    glm::dvec2 xy{0};
    bool doubtful = false;
};
Hit intersect(const PictureRef& pic, glm::dvec3 p, glm::dvec3 r);

// The nearest picture the ray p + s r meets, or `background`; `doubtful`
// is set where a border or a tie between two pictures is within rounding.
glm::dvec4 nearestPicture(const std::vector<PictureRef>& pictures, glm::dvec3 p, glm::dvec3 r, glm::dvec4 background,
                          bool& doubtful);

class SceneRenderer;

// What a double reference reads of one step: the rasterizer's own surface
// points and normals (float G-buffers, alpha 2 where covered) and the
// shaded image as 8 bits and as float.
struct ReferenceRenders {
    Image position, normal, shown, shownFloat;
};
ReferenceRenders renderForReference(SceneRenderer& renderer, ProgramCache& programs, const Scene& scene, int step);

// What a double reference measures of one step's render.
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

// A scene's one object in double, as lab.cpp sets it up in float, with the
// renders the reference reads. Throws Error for a scene of more objects.
struct ReferenceSetup {
    glm::dmat4 model2world;
    glm::dvec3 eye;  // in model space
    std::vector<PictureRef> pictures;
    ReferenceRenders renders;
};
ReferenceSetup setUpReference(SceneRenderer& renderer, ProgramCache& programs, const Scene& scene, int step);

// A pixel the object covers, in model space: the rasterizer's point, its
// unit normal, and the unit vector from it to the eye.
struct CoveredPixel {
    int i = 0, j = 0;
    glm::dvec3 p, n, v;
};
// Each covered pixel's reference colour, from `want`, compared with both
// renders into `check`; `want` returns false where float rounding may
// decide the pixel either way, and that pixel is masked instead.
using WantedColor = std::function<bool(const CoveredPixel&, glm::dvec4& want)>;
void compareCoveredPixels(const ReferenceSetup& setup, ShadingCheck& check, const WantedColor& want);

// How far the 8-bit render and the float one (clamped, as the grader compares
// it) are from `want`, in 8-bit steps: the larger, over the four channels.
int stepsOff(glm::dvec4 want, const float got[4], const float gotFloat[4]);
// The float render's distance from `want`, both clamped, in 8-bit steps and
// not rounded: the largest of the four channels.
double floatStepsOff(glm::dvec4 want, const float gotFloat[4]);

}  // namespace texmap
