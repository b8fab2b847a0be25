// Probe for levelOfDetail: cases0 = (du/dx, dv/dx, du/dy, dv/dy), cases1 = (width, height, bias, 0).
uniform sampler2D cases0;
uniform sampler2D cases1;
out vec4 result;
void main() {
    vec4 d = texelFetch(cases0, ivec2(gl_FragCoord.xy), 0);
    vec4 b = texelFetch(cases1, ivec2(gl_FragCoord.xy), 0);
    result = vec4(levelOfDetail(d.xy, d.zw, ivec2(b.xy), b.z), 0.0, 0.0, 1.0);
}
