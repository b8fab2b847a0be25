// Probe for lookupFace: cases0 = (s, t, 0, 0). The texture is a texel-code
// image with NEAREST filters and no mip levels, so the lookup does not
// depend on derivatives between neighbouring cases.
uniform sampler2D cases0;
uniform sampler2D code8x8;
out vec4 result;
void main() {
    vec2 st = texelFetch(cases0, ivec2(gl_FragCoord.xy), 0).xy;
    result = lookupFace(code8x8, st);
}
