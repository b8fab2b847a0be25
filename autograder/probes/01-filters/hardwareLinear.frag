// Not a student function: the hardware's own GL_LINEAR / GL_NEAREST at level
// 0, to measure how closely the solution's samplers match llvmpipe.
// cases0 = (u, v, 0, 0), cases1 = (wrapS, wrapT, texture, 0); the suite sets
// each texture's wrap and filter to match.
uniform sampler2D cases0;
uniform sampler2D cases1;
uniform sampler2D code8x8;
uniform sampler2D code7x5;
uniform sampler2D code1x1;
out vec4 result;
void main() {
    vec4 a = texelFetch(cases0, ivec2(gl_FragCoord.xy), 0);
    vec4 b = texelFetch(cases1, ivec2(gl_FragCoord.xy), 0);
    if (b.z == 0.0) result = textureLod(code8x8, a.xy, 0.0);
    else if (b.z == 1.0) result = textureLod(code7x5, a.xy, 0.0);
    else result = textureLod(code1x1, a.xy, 0.0);
}
