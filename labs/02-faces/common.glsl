// Lab 2 helpers (provided, not graded).

// Loud placeholder for unfinished work: magenta, never black.
const vec4 TODO_COLOR = vec4(1.0, 0.0, 1.0, 1.0);

const float PI = 3.14159265358979;

// The lecture's square makes its texture coordinates from position, the
// naive way: (-1,-1) -> (0,0) and (1,1) -> (1,1), so t grows upwards.
vec2 squareNaiveTexCoords(vec3 pModel) {
    return (pModel.xy + 1.0) * 0.5;
}
