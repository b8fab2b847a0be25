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

// Floored modulus, never negative. GLSL leaves % undefined for negative
// operands, so negative i is folded by hand.
int floorMod(int i, int n) {
    return i >= 0 ? i % n : n - 1 - (-i - 1) % n;
}

// L1.1 Handout section 3, "Wrapping".
// The texel index GL reads for index i in a row (or column) of `size`
// texels under wrap `mode`, for any i: i inside the row, negative i,
// i >= size and far i (10000 and more either side). Under CLAMP_TO_BORDER an
// i outside 0..size-1 has no texel: return -1 (fetchTexel shows the border).
int wrapIndex(int i, int size, int mode) {
    if (mode == REPEAT) return floorMod(i, size);
    if (mode == MIRRORED_REPEAT) {
        int m = floorMod(i, 2 * size) - size;  // -size .. size-1
        return (size - 1) - (m >= 0 ? m : -(1 + m));
    }
    if (mode == CLAMP_TO_BORDER) return (i < 0 || i >= size) ? -1 : i;
    return clamp(i, 0, size - 1);  // CLAMP_TO_EDGE
}

ivec2 wrapTexel(ivec2 ij, ivec2 size, ivec2 wrap) {
    ivec2 w = ivec2(wrapIndex(ij.x, size.x, wrap.x), wrapIndex(ij.y, size.y, wrap.y));
    // One border index makes the whole texel the border colour.
    return (w.x < 0 || w.y < 0) ? ivec2(-1) : w;
}

// L1.2 Handout section 4, "Nearest".
// GL_NEAREST on mip `level`: the one texel whose square contains uv, in that
// level's own texel grid (a uv exactly on a texel edge belongs to the higher
// index). Each axis is wrapped by its own mode, wrap.x for s and wrap.y for
// t; this holds for uv far from 0 and for any texture size down to 1x1.
vec4 sampleNearest(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border) {
    ivec2 size = levelSize(t, level);
    // floor, not int(): int() truncates towards zero and is wrong for uv < 0.
    ivec2 ij = ivec2(floor(uv * vec2(size)));
    return fetchTexel(t, wrapTexel(ij, size, wrap), level, border);
}

// L1.3 Handout section 5, "Linear".
// GL_LINEAR on mip `level`: the four texels whose centres surround uv,
// blended by linear interpolation along s and along t, in that level's own
// texel grid. Texel centres sit at half-integers in texel space, and on a
// centre that texel alone counts. Each of the four indices is wrapped on its
// own, by its axis's mode; this holds for uv far from 0 and for any texture
// size down to 1x1.
vec4 sampleBilinear(sampler2D t, vec2 uv, int level, ivec2 wrap, vec4 border) {
    ivec2 size = levelSize(t, level);
    vec2 a = uv * vec2(size) - 0.5;  // the half-texel offset: centres at i + 0.5
    vec2 base = floor(a);
    vec2 f = a - base;
    ivec2 ij = ivec2(base);
    vec4 t00 = fetchTexel(t, wrapTexel(ij, size, wrap), level, border);
    vec4 t10 = fetchTexel(t, wrapTexel(ij + ivec2(1, 0), size, wrap), level, border);
    vec4 t01 = fetchTexel(t, wrapTexel(ij + ivec2(0, 1), size, wrap), level, border);
    vec4 t11 = fetchTexel(t, wrapTexel(ij + ivec2(1, 1), size, wrap), level, border);
    return mix(mix(t00, t10, f.x), mix(t01, t11, f.x), f.y);
}

// L1.4 Handout section 6, "Level of detail".
// lambda for a pixel whose uv changes by uvDx to the next pixel right and by
// uvDy to the next one up, on a texture whose level 0 is `size` texels: the
// mip level, fractional and unclamped, whose texels are as wide as the longer
// of the two steps measured in level-0 texels, plus `bias`. A zero or
// not-a-number footprint gives -1000.0 (GL's default minimum); an infinite
// one gives +infinity.
float levelOfDetail(vec2 uvDx, vec2 uvDy, ivec2 size, float bias) {
    vec2 dx = uvDx * vec2(size), dy = uvDy * vec2(size);
    float rho = max(length(dx), length(dy));
    // Written so that NaN also fails the test: NaN > 0.0 is false.
    if (!(rho > 0.0)) return -1000.0;
    return log2(rho) + bias;
}

// L1.5 Handout section 7, "Trilinear".
// GL_LINEAR_MIPMAP_LINEAR: the bilinear colours (L1.3) of the two mip levels
// either side of lambda, blended linearly in lambda, so that a whole-number
// lambda gives its own level alone. Only levels 0 to lastLevel may be read:
// lambda <= 0 gives level 0 alone, lambda past `lastLevel` gives lastLevel
// alone, and lastLevel may be 0.
vec4 sampleTrilinear(sampler2D t, vec2 uv, float lambda, int lastLevel, ivec2 wrap, vec4 border) {
    float d = clamp(lambda, 0.0, float(lastLevel));
    int lower = int(floor(d));
    int upper = min(lower + 1, lastLevel);
    vec4 a = sampleBilinear(t, uv, lower, wrap, border);
    vec4 b = sampleBilinear(t, uv, upper, wrap, border);
    return mix(a, b, d - float(lower));
}
