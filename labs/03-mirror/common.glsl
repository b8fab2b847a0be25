// Lab 3 helpers (provided, not graded).

// Loud placeholder for unfinished work: magenta, never black.
const vec4 TODO_COLOR = vec4(1.0, 0.0, 1.0, 1.0);

// What the mirror shows where its reflected ray meets no picture.
const vec4 MIRROR_BACKGROUND = vec4(0.2, 0.22, 0.28, 1.0);

// The colour an object shows under the highlight in the steps without a
// mirror, so the highlight has something to sit on.
const vec3 SURFACE_GREY = vec3(0.08);
