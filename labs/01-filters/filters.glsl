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
// The texel index GL reads for integer index i in a row of `size` texels,
// under wrap `mode`. Must be right for negative i and for i >= size. For
// CLAMP_TO_BORDER return -1 when i falls outside 0..size-1 (fetchTexel then
// returns the border colour).
int wrapIndex(int i, int size, int mode) {
    // TODO(L1.1): replace this line.
    return 0;
}

// TODO(L1.2) Handout section 4, "Nearest".
// GL_NEAREST on one mip level: the texel whose square contains uv.
vec4 sampleNearest(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border) {
    // TODO(L1.2): replace this line.
    return TODO_COLOR;
}

// TODO(L1.3) Handout section 5, "Linear".
// GL_LINEAR on one mip level: the weighted average of the four texels whose
// centres surround uv. Texel centres sit at half-integers in texel space.
// Wrap each of the four indices on its own.
vec4 sampleBilinear(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border) {
    // TODO(L1.3): replace this line.
    return TODO_COLOR;
}

// TODO(L1.4) Handout section 6, "Level of detail".
// lambda for a pixel whose uv changes by uvDx per pixel to the right and uvDy
// per pixel up, on a texture whose level 0 is `size` texels: log2 of the
// larger footprint length in texels, plus `bias`. When the footprint is zero
// (or not a number) return -1000.0, GL's default minimum. An infinite
// footprint gives lambda = +infinity (the last level), as log2 does.
float levelOfDetail(vec2 uvDx, vec2 uvDy, ivec2 size, float bias) {
    // TODO(L1.4): replace this line.
    return 0.0;
}

// TODO(L1.5) Handout section 7, "Trilinear".
// GL_LINEAR_MIPMAP_LINEAR for a given lambda: bilinear on level floor(lambda)
// and the next, blended by the fraction of lambda. lambda <= 0 reads level 0
// only; past `lastLevel` use lastLevel alone.
vec4 sampleTrilinear(sampler2D t, vec2 uv, float lambda, int lastLevel, ivec2 wrap, vec4 border) {
    // TODO(L1.5): replace this line.
    return TODO_COLOR;
}
