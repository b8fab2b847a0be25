// Lab 1 main fragment shader (provided). Calls your functions in
// filters.glsl according to the lecture step, and lays out the comparisons.
//
// Each step is its own program: the framework compiles this file with
// "#define STEP n" and the scene's choices, so a step holds only the code it
// shows:
//   STEP             the lecture step, 1 to 7
//   TEX1_MIN_FILTER  tex1's filters, as GL's numbers (common.glsl names them)
//   TEX1_MAG_FILTER
//   USE_TEX2         1 when the scene has tex2 and its useTex2 is on, else 0
in vec2 fTexCoords;
out vec4 outColor;

uniform sampler2D tex1;
uniform sampler2D tex2;
uniform ivec2 tex1Wrap;
uniform vec4 tex1Border;
uniform float tex1LodBias;
uniform int tex1Levels;  // mip levels that exist: 1 unless tex1's min filter uses mipmaps
uniform vec2 viewportSize;
uniform float diffGain;  // how much the difference view amplifies
uniform float split;     // where the side-by-side view splits, 0..1

#if STEP >= 5
// Your samplers, put together the way GL does for tex1's min and mag
// filters. The filters are constants here, so the compiler drops every
// branch this scene cannot take.
vec4 yourSampler(vec2 uv, float lambda) {
    const int minFilter = TEX1_MIN_FILTER, magFilter = TEX1_MAG_FILTER;
    // The spec moves the switch-over to 0.5 in this one case, so that the
    // picture does not jump as lambda crosses zero.
    float c = (magFilter == LINEAR && (minFilter == NEAREST_MIPMAP_NEAREST ||
                                       minFilter == NEAREST_MIPMAP_LINEAR)) ? 0.5 : 0.0;
    if (lambda <= c || minFilter == NEAREST || minFilter == LINEAR) {
        int f = lambda <= c ? magFilter : minFilter;
        return f == NEAREST ? sampleNearest(tex1, uv, 0, tex1Wrap, tex1Border)
                            : sampleBilinear(tex1, uv, 0, tex1Wrap, tex1Border);
    }
    int last = tex1Levels - 1;
    if (minFilter == LINEAR_MIPMAP_LINEAR)
        return sampleTrilinear(tex1, uv, lambda, last, tex1Wrap, tex1Border);
    if (minFilter == NEAREST_MIPMAP_LINEAR) {
        // GL_NEAREST_MIPMAP_LINEAR: nearest on the two levels around lambda, blended.
        float level = clamp(lambda, 0.0, float(last));
        int below = int(floor(level));
        return mix(sampleNearest(tex1, uv, below, tex1Wrap, tex1Border),
                   sampleNearest(tex1, uv, min(below + 1, last), tex1Wrap, tex1Border), fract(level));
    }
    // *_MIPMAP_NEAREST: the level nearest to lambda.
    int level = lambda <= 0.5 ? 0 : min(int(ceil(lambda + 0.5)) - 1, last);
    return minFilter == NEAREST_MIPMAP_NEAREST ? sampleNearest(tex1, uv, level, tex1Wrap, tex1Border)
                                               : sampleBilinear(tex1, uv, level, tex1Wrap, tex1Border);
}
#endif

void main() {
    vec2 uv = fTexCoords;
    // Derivatives need the whole 2x2 pixel quad, so lambda is computed here,
    // outside any branch.
    float lambda = levelOfDetail(dFdx(uv), dFdy(uv), textureSize(tex1, 0), tex1LodBias);
#if STEP == 1 || STEP >= 6
    vec4 hardware = texture(tex1, uv);  // also before any branch: it takes derivatives too
#endif
#if STEP == 1
    vec4 color = hardware;
#elif STEP == 2
    vec4 color = sampleNearest(tex1, uv, 0, tex1Wrap, tex1Border);
#elif STEP == 3
    vec4 color = sampleBilinear(tex1, uv, 0, tex1Wrap, tex1Border);
#elif STEP == 4
    vec4 color = sampleTrilinear(tex1, uv, lambda, tex1Levels - 1, tex1Wrap, tex1Border);
#elif STEP == 5
    vec4 color = yourSampler(uv, lambda);
#elif STEP == 6
    vec4 color = gl_FragCoord.x < split * viewportSize.x ? hardware : yourSampler(uv, lambda);
#else
    vec4 color = vec4(min(abs(hardware - yourSampler(uv, lambda)).rgb * diffGain, vec3(1.0)), 1.0);
#endif
#if USE_TEX2 && STEP != 7
    color *= texture(tex2, uv);  // as the lecture's shader does
#endif
    outColor = color;
}
