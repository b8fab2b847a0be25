// Lab 4: the diamond. Your file: everything you write for this lab is in
// here. Read docs/labs/04-diamond.md first; each task below names its section.
// Lab 4 also calls your lab 3 functions (03-mirror/mirror.glsl) to find and
// look up the pictures: finish lab 3 first.
//
// Conventions for every function:
//   model space  p, n, v and d are in the stone's model space; the sphere is
//           the unit sphere around the origin
//   v       points away from the surface, back along the traced ray
//           (towards the eye, as in lab 3); d is the way a ray travels
//   ratio   sin(theta') / sin(theta) across a surface: the index the light
//           comes from over the index it goes into (1 / 2.4 entering
//           diamond from air, 2.4 leaving it)
//   directions  unit length unless a contract says otherwise

// TODO(L4.1) Handout section 2, "Into the stone".
// The lecture's refraction of v through the surface with unit normal n:
//   u = v - dot(v, n) n,   u' = -ratio u,   s' = sqrt(1 - dot(u', u')),
//   v' = u' - s' n
// n may point to either side: use the normal on v's side (flip n when
// dot(v, n) < 0). When 1 - dot(u', u') < 0 no ray gets through (total
// internal reflection): return vec3(0.0). Write it out: GLSL's refract()
// does not earn the points here, and neither does pow for |u'|^2.
vec3 refractLecture(vec3 v, vec3 n, float ratio) {
    // TODO(L4.1): replace this line. vec3(0.0) lets no ray through: step 1 shows grey.
    return vec3(0.0);
}

// TODO(L4.2) Handout section 3, "Leaving the sphere".
// The ray p + s d starts inside the unit sphere, or on it (a surface point
// from the mesh, whose |p| may be a little under or over 1); d need not be
// unit. Return the larger s with |p + s d| = 1: where the ray leaves. No
// real s (the line misses the sphere): return -1.0.
float sphereExit(vec3 p, vec3 d) {
    // TODO(L4.2): replace this line. 0 never leaves: the ray refracts out where it came in.
    return 0.0;
}

// TODO(L4.3) Handout section 4, "Leaving the faceted stone".
// One facet's plane dot(n, x) = h, given as plane = vec4(n, h) with n unit
// and outward. Where the ray p + s d (p inside or on the stone) leaves
// through that plane: s = (h - dot(n, p)) / dot(n, d) when the ray heads
// out of it, dot(n, d) > 0, and never below 0 (p on the plane gives 0,
// rounding may give less); otherwise (parallel or heading in) -1.0.
float planeExit(vec3 p, vec3 d, vec4 plane) {
    // TODO(L4.3): replace this line. -1 leaves through no facet.
    return -1.0;
}

// TODO(L4.4) Handout section 5, "Bouncing inside".
// The travelling direction d reflected off a surface with unit normal n,
// either way round: d - 2 dot(d, n) n. GLSL's reflect() is allowed here.
vec3 reflectInside(vec3 d, vec3 n) {
    // TODO(L4.4): replace this line. The ray goes on as it was.
    return d;
}

// TODO(L4.5) Handout section 6, "How much is mirror".
// Schlick's approximation of the share of light reflected at a surface:
//   R0 = ((1 - ratio) / (1 + ratio))^2,   R = R0 + (1 - R0) (1 - c)^5
// with c = cos(theta) = dot(n, v) in [0, 1] on the side the light comes from.
float schlick(float c, float ratio) {
    // TODO(L4.5): replace this line. No mirror at all.
    return 0.0;
}

// TODO(L4.6) Handout section 7, "Mirror and window".
// What comes back from a surface that reflects the share `reflected` (0 to
// 1) of the light: that share of the mirror's colour, and the rest of the
// stone's, the light refracted through it. Alpha comes out 1 as both are.
vec4 fresnelMix(vec4 stone, vec4 mirror, float reflected) {
    // TODO(L4.6): replace this line. The stone shows the placeholder.
    return TODO_COLOR;
}

// TODO(L4.7) Handout section 8, "The exact equations".
// The exact share reflected for unpolarized light, from c = cos(theta) in
// [0, 1] and ratio: sin(theta') = ratio sin(theta); 1 when that is over 1
// (total internal reflection); else with c' = cos(theta')
//   r_s = (ratio c - c') / (ratio c + c'),   r_p = (c - ratio c') / (c + ratio c')
// and R = (r_s^2 + r_p^2) / 2.
float fresnelExact(float c, float ratio) {
    // TODO(L4.7): replace this line.
    return 0.0;
}

// TODO(L4.8) Handout section 9, "Fire".
// Diamond's index of refraction at the wavelength lambda, in micrometres
// (0.38 to 0.78), by Peter's dispersion formula:
//   n^2 = 1 + 4.3356 L / (L - 0.1060^2) + 0.3306 L / (L - 0.1750^2),  L = lambda^2
float diamondIndex(float lambda) {
    // TODO(L4.8): replace this line. 2.4 for every colour: no fire.
    return 2.4;
}
