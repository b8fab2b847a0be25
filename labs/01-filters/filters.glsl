// Lab 1: filters and wrapping. Your file: everything you write for this lab
// is in here. Read docs/labs/01-filters.md first; each task below names its
// section. Read texels with fetchTexel (texelFetch) only: calling texture()
// here would hand the job back to the hardware.
//
// Conventions for every function:
//   uv      texture coordinates, (0,0) at the first texel uploaded, (1,1) at
//           the far corner; any value, also far outside [0,1]
//   level   mip level, 0 is the full-size image
//   wrap    (wrap mode for s, wrap mode for t): REPEAT, MIRRORED_REPEAT,
//           CLAMP_TO_EDGE or CLAMP_TO_BORDER (common.glsl)
//   border  the colour CLAMP_TO_BORDER shows outside the texture
// Helpers you may call (common.glsl): fetchTexel(t, ij, level, border) and
// levelSize(t, level).

// TODO(L1.1) Handout section 3, "Wrapping".
// The texel index GL reads for index i in a row (or column) of `size`
// texels under wrap `mode`, for any i: i inside the row, negative i,
// i >= size and far i (10000 and more either side). Under CLAMP_TO_BORDER an
// i outside 0..size-1 has no texel: return -1 (fetchTexel shows the border).
int wrapIndex(int i, int size, int mode) {
    // TODO(L1.1): replace this line.
    return 0;
}

// TODO(L1.2) Handout section 4, "Nearest".
// GL_NEAREST on mip `level`: the one texel whose square contains uv, in that
// level's own texel grid (a uv exactly on a texel edge belongs to the higher
// index). Each axis is wrapped by its own mode, wrap.x for s and wrap.y for
// t; this holds for uv far from 0 and for any texture size down to 1x1.
vec4 sampleNearest(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border) {
    // TODO(L1.2): replace this line.
    return TODO_COLOR;
}

// TODO(L1.3) Handout section 5, "Linear".
// GL_LINEAR on mip `level`: the four texels whose centres surround uv,
// blended by linear interpolation along s and along t, in that level's own
// texel grid. Texel centres sit at half-integers in texel space, and on a
// centre that texel alone counts. Each of the four indices is wrapped on its
// own, by its axis's mode; this holds for uv far from 0 and for any texture
// size down to 1x1.
vec4 sampleBilinear(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border) {
    // TODO(L1.3): replace this line.
    return TODO_COLOR;
}

// TODO(L1.4) Handout section 6, "Level of detail".
// lambda for a pixel whose uv changes by uvDx to the next pixel right and by
// uvDy to the next one up, on a texture whose level 0 is `size` texels: the
// mip level, fractional and unclamped, whose texels are as wide as the longer
// of the two steps measured in level-0 texels, plus `bias`. A zero or
// not-a-number footprint gives -1000.0 (GL's default minimum); an infinite
// one gives +infinity.
float levelOfDetail(vec2 uvDx, vec2 uvDy, ivec2 size, float bias) {
    // TODO(L1.4): replace this line.
    return 0.0;
}

// TODO(L1.5) Handout section 7, "Trilinear".
// GL_LINEAR_MIPMAP_LINEAR: the bilinear colours (L1.3) of the two mip levels
// either side of lambda, blended linearly in lambda, so that a whole-number
// lambda gives its own level alone. Only levels 0 to lastLevel may be read:
// lambda <= 0 gives level 0 alone, lambda past `lastLevel` gives lastLevel
// alone, and lastLevel may be 0.
vec4 sampleTrilinear(sampler2D t, vec2 uv, float lambda, int lastLevel, ivec2 wrap, vec4 border) {
    // TODO(L1.5): replace this line.
    return TODO_COLOR;
}
