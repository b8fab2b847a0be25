// Probe for uprightTextureMatrix: cases0 = (s, t, 0, 0); the result is
// (M * vec3(s, t, 1)).xy, so every entry of M that matters is checked.
uniform sampler2D cases0;
out vec4 result;
void main() {
    vec4 c = texelFetch(cases0, ivec2(gl_FragCoord.xy), 0);
    vec3 st = uprightTextureMatrix() * vec3(c.xy, 1.0);
    result = vec4(st, 1.0);
}
