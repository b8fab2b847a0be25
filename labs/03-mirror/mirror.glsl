// Lab 3: the mirror. Your file: everything you write for this lab is in
// here. Read docs/labs/03-mirror.md first; each task below names its section.
//
// Conventions for every function:
//   model space  p, n and v are in the object's model space, as in the
//           lecture; the pictures are hung in world space
//   picture space  the picture is the unit square (0,0,0)..(1,1,0): x to
//           the right, y downwards (as image rows go), z = x cross y
//   directions  unit length unless a contract says otherwise
// Helper you may use (common.glsl): the colour MIRROR_BACKGROUND.

// TODO(L3.1) Handout section 2, "Hanging the picture".
// picture2world = T R S for a picture whose upper-left corner is at o, with
// unit axes ux (right) and uy (down) and size w by h, all in world space:
// S scales x by w and y by h, R has the columns ux, uy and uz = ux x uy, and
// T moves the origin to o. GLSL matrices are built column by column.
mat4 picture2world(vec3 o, vec3 ux, vec3 uy, float w, float h) {
    // TODO(L3.1): replace this line. The identity leaves the picture at the world's unit square.
    return mat4(1.0);
}

// TODO(L3.2) Handout section 2, "Hanging the picture".
// world2picture, the inverse of picture2world for the same o, ux, uy, w and
// h. Work it out from the parts: the inverse of T R S is S^-1 R^-1 T^-1, and
// a rotation's inverse is its transpose. w and h range from 1e-4 to 2e4.
mat4 world2picture(vec3 o, vec3 ux, vec3 uy, float w, float h) {
    // TODO(L3.2): replace this line.
    return mat4(1.0);
}

// TODO(L3.3) Handout section 2, "Hanging the picture".
// model2picture, from the object's model space to picture space:
//   model2picture = world2picture * model2world
// The product's order matters: the matrix on the right is applied first.
mat4 model2picture(mat4 world2picture, mat4 model2world) {
    // TODO(L3.3): replace this line.
    return mat4(1.0);
}

// TODO(L3.4) Handout section 3, "The surface".
// The unit normal from the interpolated normal n, which between vertices is
// shorter than 1 (as short as 0.93 on the coarse sphere). n = 0 (never on
// a mesh of ours): return vec3(0.0).
vec3 surfaceNormal(vec3 n) {
    // TODO(L3.4): replace this line. vec3(0.0) paints the object one flat grey.
    return vec3(0.0);
}

// TODO(L3.5) Handout section 3, "The surface".
// The unit vector from the point p towards the point q: the eye direction v
// when q is the eye, the light direction l when q is the light. p = q: return
// vec3(0.0).
vec3 unitTowards(vec3 p, vec3 q) {
    // TODO(L3.5): replace this line.
    return vec3(0.0);
}

// TODO(L3.6) Handout section 4, "The highlight".
// The lecture's ordinary specular term dot(r_l, v)^alpha, with r_l = 2 dot(n, l) n - l
// the light direction reflected about n; n, l and v unit, alpha >= 1. It is
// 0 where dot(r_l, v) < 0 (pow of a negative number is undefined in GLSL) and
// where dot(n, l) <= 0 (the light is behind the surface).
float specular(vec3 n, vec3 l, vec3 v, float alpha) {
    // TODO(L3.6): replace this line. No highlight anywhere.
    return 0.0;
}

// TODO(L3.7) Handout section 5, "Reflecting the eye".
// The eye direction v reflected about the normal n:
//   r = 2 dot(n, v) n - v
// n and v unit, v pointing from the surface towards the eye. Write the
// formula out: the built-in reflect() does not earn the points here.
vec3 reflectEye(vec3 n, vec3 v) {
    // TODO(L3.7): replace this line. vec3(0.0) paints the object one flat grey.
    return vec3(0.0);
}

// TODO(L3.8) Handout section 6, "Hitting the picture".
// Where the ray p + s r (model space; r need not be unit) meets the picture
// of model2picture. Transform p as a point (w = 1) and r as a direction
// (w = 0) into p' and r', then s = -p'_z / r'_z puts p' + s r' in the
// picture's plane z = 0. Return s and set xy to the x and y of p' + s r'
// when s >= 0 and both lie in [0, 1], its edges included. Otherwise return
// -1.0: r'_z = 0 (the ray is parallel to the plane), s < 0 (the picture is
// behind), or x or y outside [0, 1]. Only r'_z = 0 is parallel: a tiny
// r'_z gives a huge or infinite s, which the [0, 1] test must reject (NaN
// fails every comparison); never return NaN.
float intersectPicture(vec3 p, vec3 r, mat4 model2picture, out vec2 xy) {
    // TODO(L3.8): replace these lines. Every ray "hits" the picture's centre.
    xy = vec2(0.5);
    return 0.0;
}

// TODO(L3.9) Handout section 7, "Looking the picture up".
// The colour of picture at picture coordinates xy, each in [0, 1]: (0, 0) is
// its upper-left corner, which is the image file's first row (the scenes
// load pictures with flip = false). Read level 0 with the texture's own
// filter: it is called only where a ray hits, so no screen derivatives.
vec4 pictureColor(sampler2D picture, vec2 xy) {
    // TODO(L3.9): replace this line.
    return TODO_COLOR;
}

// TODO(L3.10) Handout section 8, "Several pictures".
// Whether a hit at s should replace the best hit so far, at best: true when
// s >= 0 and either best < 0 (no best yet) or s < best.
// s is comparable between pictures because every picture's s is the same
// parameter of the same model-space ray. A tie keeps the best (false).
bool nearer(float s, float best) {
    // TODO(L3.10): replace this line. Nothing is ever nearer: only the background shows.
    return false;
}
