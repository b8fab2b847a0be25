// Lab 1: filters and wrapping. Students write GL's texture sampling
// themselves (wrap modes, nearest, linear, level of detail, trilinear) and
// compare it with the hardware's, side by side and as a difference.
#include "framework/lab.h"

namespace texmap {
namespace {

Lab makeLab() {
    Lab lab;
    lab.id = "01-filters";
    lab.title = "Filters and wrapping";
    lab.firstScene = "plane";  // the lecture's receding floor, not the timing scene
    lab.libraryFiles = {"common.glsl"};
    lab.studentFiles = {"filters.glsl"};
    // tex2 is always the hardware's (the lecture multiplies by it); tex1 only
    // where the hardware's own result is shown.
    lab.steps = {
        {"Hardware sampler: texture(tex1, uv)", "what GL gives for this texture's filter and wrap", {"tex1", "tex2"}},
        {"Your nearest (level 0)", "blocky under magnification, shimmering under minification", {"tex2"}},
        {"Your bilinear (level 0)", "smooth close up; still aliased far away: no mip levels yet", {"tex2"}},
        {"Your trilinear", "lambda from screen derivatives picks and blends two mip levels", {"tex2"}},
        {"Your sampler, chosen by tex1's filters", "the same decisions GL makes", {"tex2"}},
        {"Side by side: hardware left, yours right", "drag 'split' to move the boundary", {"tex1", "tex2"}},
        {"Difference, amplified", "black where you agree with the hardware", {"tex1"}},
    };
    lab.params = {
        {"useTex2", 0, 1, 0, "multiply by tex2 as the lecture's shader does", LabParam::Kind::Switch},
        {"diffGain", 1, 64, 8, "amplification of the difference view"},
        {"split", 0, 1, 0.5f, "where the side-by-side view splits"},
    };
    // lab.frag's choices: tex1's filters where a step calls yourSampler, and
    // whether tex2 is multiplied in at all.
    lab.defines = [](const Specialization& s) {
        const Sampler none, *tex1 = s.sampler("tex1") ? s.sampler("tex1") : &none;
        std::string out;
        if (s.step >= 5)
            out += "#define TEX1_MIN_FILTER " + std::to_string(tex1->minFilter) + "\n#define TEX1_MAG_FILTER " +
                   std::to_string(tex1->magFilter) + "\n";
        return out + "#define USE_TEX2 " + (s.sampler("tex2") && s.param("useTex2") > 0.5f ? "1" : "0") + "\n";
    };
    return lab;
}

const bool registered = registerLab(makeLab());

}  // namespace
}  // namespace texmap
