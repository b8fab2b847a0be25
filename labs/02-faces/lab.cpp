// Lab 2: pasted faces. Students paste an image on the lecture's square (its
// texture-coordinate table, then a texture matrix instead), then on a sphere:
// the lecture's first try with x and y, proper latitude and longitude, and
// the mip-level seam that per-fragment longitude brings with it.
#include "framework/lab.h"

namespace texmap {
namespace {

Lab makeLab() {
    Lab lab;
    lab.id = "02-faces";
    lab.title = "Pasted faces";
    lab.firstScene = "square";  // the lecture's table on the square
    lab.libraryFiles = {"common.glsl"};
    lab.studentFiles = {"faces.glsl"};
    lab.steps = {
        {"Square, the lecture's table: lookupFace",
         "row 0 of the image is its top, and the table gives it t = 0",
         {"tex1"}},
        {"Square, st from position and a texture matrix", "without the matrix the picture is upside down", {"tex1"}},
        {"Sphere, x and y as texture coordinates",
         "the lecture's first try: stretched at the sides, mirrored behind",
         {"tex1"}},
        {"Sphere, latitude and longitude, texture()",
         "right everywhere but one thin line where u jumps from 1 to 0",
         {"tex1"}},
        {"Sphere, latitude and longitude, seamless",
         "textureGrad with derivatives that do not jump: no line",
         {"tex1"}},
        {"Difference of steps 4 and 5, amplified", "black everywhere but the seam", {"tex1"}},
    };
    lab.params = {
        {"diffGain", 1, 64, 8, "amplification of the difference view"},
    };
    return lab;
}

const bool registered = registerLab(makeLab());

}  // namespace
}  // namespace texmap
