// Lab 1: filters and wrapping. Students write GL's texture sampling
// themselves (wrap modes, nearest, linear, level of detail, trilinear) and
// compare it with the hardware's, side by side and as a difference.
#include "lab.h"

namespace texmap {
namespace {

Lab makeLab() {
    Lab lab;
    lab.id = "01-filters";
    lab.title = "Filters and wrapping";
    lab.firstScene = "plane";  // the lecture's receding floor, not the timing scene
    lab.libraryFiles = {"common.glsl"};
    lab.studentFiles = {"filters.glsl"};
    lab.steps = {
        {"Hardware sampler: texture(tex1, uv)", "what GL gives for this texture's filter and wrap"},
        {"Your nearest (level 0)", "blocky under magnification, shimmering under minification"},
        {"Your bilinear (level 0)", "smooth close up; still aliased far away: no mip levels yet"},
        {"Your trilinear", "lambda from screen derivatives picks and blends two mip levels"},
        {"Your sampler, chosen by tex1's filters", "the same decisions GL makes"},
        {"Side by side: hardware left, yours right", "drag 'split' to move the boundary"},
        {"Difference, amplified", "black where you agree with the hardware"},
    };
    lab.params = {
        {"useTex2", 0, 1, 0, "multiply by tex2 as the lecture's shader does"},
        {"diffGain", 1, 64, 8, "amplification of the difference view"},
        {"split", 0, 1, 0.5f, "where the side-by-side view splits"},
    };
    return lab;
}

const bool registered = registerLab(makeLab());

}  // namespace
}  // namespace texmap
