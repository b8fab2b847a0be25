// Lab 1 helpers (provided, not graded): GL's enum values, so your code can
// compare a wrap or filter uniform with the same names the C++ side uses,
// and the one texel read your samplers are allowed.
const int NEAREST = 0x2600;
const int LINEAR = 0x2601;
const int NEAREST_MIPMAP_NEAREST = 0x2700;
const int LINEAR_MIPMAP_NEAREST = 0x2701;
const int NEAREST_MIPMAP_LINEAR = 0x2702;
const int LINEAR_MIPMAP_LINEAR = 0x2703;
const int REPEAT = 0x2901;
const int MIRRORED_REPEAT = 0x8370;
const int CLAMP_TO_EDGE = 0x812F;
const int CLAMP_TO_BORDER = 0x812D;

// Loud placeholder for unfinished work: magenta, never black.
const vec4 TODO_COLOR = vec4(1.0, 0.0, 1.0, 1.0);

// The texel (i, j) of mip `level`, or `border` when either index is -1 (what
// wrapIndex returns outside a CLAMP_TO_BORDER texture).
vec4 fetchTexel(sampler2D t, ivec2 ij, int level, vec4 border) {
    if (ij.x < 0 || ij.y < 0) return border;
    return texelFetch(t, ij, level);
}

// The size of mip `level`: level 0's size halved `level` times, at least 1.
// Use this, not textureSize(t, level): llvmpipe (Mesa 22) answers
// textureSize once per 2x2 pixel quad, so where lambda crosses a whole
// number inside a quad, some pixels get the size of the wrong level.
ivec2 levelSize(sampler2D t, int level) {
    return max(textureSize(t, 0) >> level, ivec2(1));
}
