// Probe for wrapIndex: cases0 = (i, size, mode, 0).
uniform sampler2D cases0;
out vec4 result;
void main() {
    vec4 c = texelFetch(cases0, ivec2(gl_FragCoord.xy), 0);
    result = vec4(float(wrapIndex(int(c.x), int(c.y), int(c.z))), 0.0, 0.0, 1.0);
}
