// Lab 4 helpers (provided, not graded). Lab 3's common.glsl comes first:
// TODO_COLOR and MIRROR_BACKGROUND are from there.

// What a ray trapped in the stone shows: it was totally reflected inside
// more often than the step allows (step 3 allows no bounce at all).
const vec4 TRAPPED_COLOR = vec4(0.45, 0.0, 0.05, 1.0);
