// Probe for sampleNearest: cases0 = (u, v, level, 0), cases1 = (wrapS, wrapT, texture, 0).
// The textures store their own texel coordinates and level (texel code).
uniform sampler2D cases0;
uniform sampler2D cases1;
uniform sampler2D code8x8;
uniform sampler2D code7x5;
uniform sampler2D code1x1;
uniform vec4 border;
out vec4 result;
void main() {
    vec4 a = texelFetch(cases0, ivec2(gl_FragCoord.xy), 0);
    vec4 b = texelFetch(cases1, ivec2(gl_FragCoord.xy), 0);
    ivec2 wrap = ivec2(b.xy);
    int level = int(a.z);
    if (b.z == 0.0) result = sampleNearest(code8x8, a.xy, level, wrap, border);
    else if (b.z == 1.0) result = sampleNearest(code7x5, a.xy, level, wrap, border);
    else result = sampleNearest(code1x1, a.xy, level, wrap, border);
}
