// Probe for sphereTexCoordsLatLong: cases0 = pModel.
uniform sampler2D cases0;
out vec4 result;
void main() {
    vec3 p = texelFetch(cases0, ivec2(gl_FragCoord.xy), 0).xyz;
    result = vec4(sphereTexCoordsLatLong(p), 0.0, 1.0);
}
