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
// picture2world: the matrix from picture space to world space for a picture
// whose upper-left corner is at o, whose rows run along ux (to the right) and
// whose columns run down along uy, w wide and h high, all in world space; ux
// and uy are unit and perpendicular. It takes the picture's corner (0, 0, 0)
// to o, (1, 0, 0) to its upper-right corner, (0, 1, 0) to its lower-left
// corner, and one unit along picture z to one unit along the picture's normal
// ux x uy. Points (fourth component 1) are placed in the world, position
// included. Directions (fourth component 0) are turned and stretched with the
// picture but not moved. w and h range from 1e-4 to 2e4 and need not be
// equal. GLSL matrices are built column by column.
mat4 picture2world(vec3 o, vec3 ux, vec3 uy, float w, float h) {
    // TODO(L3.1): replace this line. The identity leaves the picture at the world's unit square.
    return mat4(1.0);
}

// TODO(L3.2) Handout section 2, "Hanging the picture".
// world2picture: the matrix from world space back to picture space, the
// inverse of picture2world for the same o, ux, uy, w and h. A world point on
// the hung picture comes out with z = 0 and x, y in [0, 1]; a point off it
// gets as z its signed distance from the picture's plane, in world units,
// positive on the side ux x uy points to. Directions (fourth component 0)
// come back turned and rescaled but not moved. The picture's axes may point
// any way, not only along the world's. w and h range from 1e-4 to 2e4, and
// the result must keep its accuracy there too.
mat4 world2picture(vec3 o, vec3 ux, vec3 uy, float w, float h) {
    // TODO(L3.2): replace this line.
    return mat4(1.0);
}

// TODO(L3.3) Handout section 2, "Hanging the picture".
// model2picture: the one matrix that takes the object's model space straight
// to picture space, made from world2picture (world to picture space) and
// model2world (model to world space). Applied to a point it must give what
// model2world and then world2picture give in turn. Directions (fourth
// component 0) go through it the same way.
mat4 model2picture(mat4 world2picture, mat4 model2world) {
    // TODO(L3.3): replace this line.
    return mat4(1.0);
}

// TODO(L3.4) Handout section 3, "The surface".
// The unit normal at a fragment from the interpolated normal n, which points
// the right way but between vertices is shorter than 1 (as short as 0.93 on
// the coarse sphere). Whatever n's length, long or short, the result has
// length 1 and n's direction: for every n of finite float components, as
// short as 1e-30 or as long as 1e30, where n's squared length is below or
// above what a float holds. n = 0 has no direction (never on a mesh of
// ours): return vec3(0.0), never NaN.
vec3 surfaceNormal(vec3 n) {
    // TODO(L3.4): replace this line. vec3(0.0) paints the object one flat grey.
    return vec3(0.0);
}

// TODO(L3.5) Handout section 3, "The surface".
// The unit vector from the point p towards the point q: the eye direction v
// when q is the eye, the light direction l when q is the light. q may be very
// far from p or very close to it: the result is unit length all the same,
// for every q - p of finite float components, as short as 1e-30 or as long
// as 1e30. p = q has no direction: return vec3(0.0), never NaN.
vec3 unitTowards(vec3 p, vec3 q) {
    // TODO(L3.5): replace this line.
    return vec3(0.0);
}

// TODO(L3.6) Handout section 4, "The highlight".
// The lecture's ordinary specular term: the cosine of the angle between v and
// r_l, the light direction l mirrored about n, raised to the power alpha. n,
// l and v are unit, l and v point from the surface towards the light and the
// eye, and alpha >= 1. On the lit side it is 1 where v is exactly r_l. Where
// r_l and v are more than 90 degrees apart it is 0 (pow of a negative number
// is undefined in GLSL, and must not leak into the result). Where the light
// is behind the surface or exactly in its plane it is 0 too, however close
// r_l comes to v.
float specular(vec3 n, vec3 l, vec3 v, float alpha) {
    // TODO(L3.6): replace this line. No highlight anywhere.
    return 0.0;
}

// TODO(L3.7) Handout section 5, "Reflecting the eye".
// The eye direction v mirrored about the normal n: the direction r in which
// the eye, looking at this point of the mirror, sees. n and v are unit, v
// pointing from the surface towards the eye. r is unit, makes the same angle
// with n as v does, lies in the plane of n and v on the other side of n, and
// points away from the surface when v does. Head-on (v = n) r is v; grazing
// (v perpendicular to n) r is -v. Write it out yourself: the built-in
// reflect() does not earn the points here.
vec3 reflectEye(vec3 n, vec3 v) {
    // TODO(L3.7): replace this line. vec3(0.0) paints the object one flat grey.
    return vec3(0.0);
}

// TODO(L3.8) Handout section 6, "Hitting the picture".
// Where the ray from the model-space point p along the model-space direction
// r (not necessarily unit) meets the picture that model2picture maps to
// picture space, where the picture is the unit square of the plane z = 0. On
// a hit return s >= 0, the ray's own parameter: the hit is the model-space
// point p + s r, for the r given. Set xy to the hit's picture coordinates x
// and y. The square's edges and corners are on the picture, and so is p
// itself (s = 0). On a miss return -1.0 (xy is then not used). It misses
// when it meets the plane outside the square, when only its backward
// extension (s < 0) meets the plane, and when it runs parallel to the plane,
// beside it or in it. A nearly parallel ray meets the plane very far away,
// where s may overflow to infinity: the answer must still be a miss or a hit
// inside the square, never NaN. A ray broken further up, with an infinite or
// NaN component in p or r, misses.
float intersectPicture(vec3 p, vec3 r, mat4 model2picture, out vec2 xy) {
    // TODO(L3.8): replace these lines. Every ray "hits" the picture's centre.
    xy = vec2(0.5);
    return 0.0;
}

// TODO(L3.9) Handout section 7, "Looking the picture up".
// The colour of picture at the picture coordinates xy, each in [0, 1], edges
// included: (0, 0) is the picture's upper-left corner, which is the image
// file's first row (the scenes load pictures with flip = false), x runs along
// the rows and y down the columns. The colour is what the texture's own
// filter and wrap (as the scene set them) give at that point of its
// full-size image, level 0. It is called only where a ray hits, so the level
// cannot come from screen derivatives.
vec4 pictureColor(sampler2D picture, vec2 xy) {
    // TODO(L3.9): replace this line.
    return TODO_COLOR;
}

// TODO(L3.10) Handout section 8, "Several pictures".
// Whether a hit at s should replace the best hit so far, at best, as the
// pictures are tried in turn for one ray. A negative value means no hit: a
// negative s never replaces anything, and a negative best (no best yet) is
// replaced by any hit. An s or best of 0 is a hit, at the ray's start.
// Between two hits the one nearer the ray's start wins; a tie keeps the best
// (false). s is comparable between pictures because every picture's s is the
// same parameter of the same model-space ray.
bool nearer(float s, float best) {
    // TODO(L3.10): replace this line. Nothing is ever nearer: only the background shows.
    return false;
}
