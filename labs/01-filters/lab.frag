// Lab 1 main fragment shader (provided). Calls your functions in
// filters.glsl according to the lecture step, and lays out the comparisons.
in vec2 fTexCoords;
out vec4 outColor;

uniform sampler2D tex1;
uniform sampler2D tex2;
uniform ivec2 tex1Wrap;
uniform ivec2 tex1Filter;  // (min, mag)
uniform vec4 tex1Border;
uniform float tex1LodBias;
uniform int tex1Levels;  // mip levels that exist: 1 unless tex1's min filter uses mipmaps
uniform int step;
uniform vec2 viewportSize;
uniform float useTex2;   // 1: multiply by tex2, as the lecture's shader does
uniform float diffGain;  // how much the difference view amplifies
uniform float split;     // where the side-by-side view splits, 0..1


// Your samplers, put together the way GL does for tex1's min and mag filters.
vec4 yourSampler(vec2 uv) {
    ivec2 size = textureSize(tex1, 0);
    float lambda = levelOfDetail(dFdx(uv), dFdy(uv), size, tex1LodBias);
    int minFilter = tex1Filter.x, magFilter = tex1Filter.y;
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

void main() {
    vec2 uv = fTexCoords;
    vec4 hardware = texture(tex1, uv);
    vec4 second = useTex2 > 0.5 ? texture(tex2, uv) : vec4(1.0);
    // Derivatives must be taken in uniform control flow, so every step
    // computes lambda here, before any branch.
    float lambda = levelOfDetail(dFdx(uv), dFdy(uv), textureSize(tex1, 0), tex1LodBias);
    vec4 yours = yourSampler(uv);
    vec4 color;
    if (step == 1) color = hardware;
    else if (step == 2) color = sampleNearest(tex1, uv, 0, tex1Wrap, tex1Border);
    else if (step == 3) color = sampleBilinear(tex1, uv, 0, tex1Wrap, tex1Border);
    else if (step == 4) color = sampleTrilinear(tex1, uv, lambda, tex1Levels - 1, tex1Wrap, tex1Border);
    else if (step == 5) color = yours;
    else if (step == 6) color = gl_FragCoord.x < split * viewportSize.x ? hardware : yours;
    else color = vec4(min(abs(hardware - yours).rgb * diffGain, vec3(1.0)), 1.0);
    outColor = step == 7 ? color : color * second;
}
