// procedural.h: test images made by code (no licence needed).
//   checkerboard  two colours, for aliasing and minification
//   uvGrid        colour ramps (red = s, green = t) under a grid with an
//                 "F" in every cell: a flip or mirror is obvious at a glance
//   sinusoid      grey 1/2 + 1/2 cos(2 pi (i + 1/2) / 8) along s: its box average
//                 over any 8 texels is exactly 1/2, a check of filters and
//                 of a ground truth
//   texelCode     every texel stores its own coordinates and mip level, so
//                 a test can tell exactly which texel and level were read
#pragma once
#include <string>
#include <vector>

#include "framework/image.h"

namespace texmap {

// The names a scene's [[texture]] may give as `procedural`, each with what
// makes it: the one list the scene reader checks and the renderer draws from.
struct ProceduralTexture {
    const char* name;  // "checker"
    // The images to upload: level 0 alone (GL builds the chain), or, where
    // `ownLevels`, every level (texelcode codes each level's own number).
    std::vector<Image> (*make)(int width, int height, int cells);
    bool ownLevels = false;
};
const std::vector<ProceduralTexture>& proceduralTextures();
const ProceduralTexture* findProcedural(const std::string& name);  // null for a name not in the list
std::string proceduralNames();                                     // "checker, uvgrid, sinusoid or texelcode"

Image makeCheckerboard(int width, int height, int cells);
Image makeUvGrid(int width, int height, int cells = 8);
// Period 8 texels along s, constant along t, RGBA8. The values come in pairs
// 1/2 + c and 1/2 - c, which round to 8 bits as k and 255 - k, so the
// average over a period stays exactly 1/2 after rounding.
Image makeSinusoid(int width, int height);

// Level L of a texel-code chain, float RGBA: R = (i + 0.5) / width_L,
// G = (j + 0.5) / height_L, B = L / 16, A = 1, with (i, j) the texel in GL's
// convention (j = 0 is the first row uploaded). Upload with ImageRows::AsStored.
std::vector<Image> makeTexelCodeLevels(int width, int height);

}  // namespace texmap
