// Probe for sampleTrilinear: cases0 = (u, v, lambda, lastLevel), cases1 = (wrapS, wrapT, texture, 0).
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
    int last = int(a.w);
    if (b.z == 0.0) result = sampleTrilinear(code8x8, a.xy, a.z, last, wrap, border);
    else if (b.z == 1.0) result = sampleTrilinear(code7x5, a.xy, a.z, last, wrap, border);
    else result = sampleTrilinear(code1x1, a.xy, a.z, last, wrap, border);
}
