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

// L4.1 Handout section 2, "Into the stone".
// The lecture's refraction of v through the surface with unit normal n:
//   u = v - dot(v, n) n,   u' = -ratio u,   s' = sqrt(1 - dot(u', u')),
//   v' = u' - s' n
// n may point to either side: use the normal on v's side (flip n when
// dot(v, n) < 0). When 1 - dot(u', u') < 0 no ray gets through (total
// internal reflection): return vec3(0.0). Write it out: GLSL's refract()
// does not earn the points here, and neither does pow for |u'|^2.
vec3 refractLecture(vec3 v, vec3 n, float ratio) {
    if (dot(v, n) < 0.0) n = -n;  // the normal on v's side
    vec3 u = v - dot(v, n) * n;   // v's part along the surface: |u| = sin(theta)
    vec3 uPrime = -ratio * u;     // Snell: sin(theta') = ratio sin(theta)
    float cos2 = 1.0 - dot(uPrime, uPrime);
    if (cos2 < 0.0) return vec3(0.0);  // past the critical angle
    return uPrime - sqrt(cos2) * n;
}

// L4.2 Handout section 3, "Leaving the sphere".
// The ray p + s d starts inside the unit sphere, or on it (a surface point
// from the mesh, whose |p| may be a little under or over 1); d need not be
// unit. Return the larger s with |p + s d| = 1: where the ray leaves. No
// real s (the line misses the sphere): return -1.0.
float sphereExit(vec3 p, vec3 d) {
    // a s^2 + 2 b s + c = 0. Far root (-b + sqrt(b^2 - a c)) / a, which
    // cancels when b > 0 and c is tiny (leaving at once): then its equal
    // -c / (b + sqrt(b^2 - a c)) keeps the digits.
    float a = dot(d, d), b = dot(p, d), c = dot(p, p) - 1.0;
    // The discriminant b^2 - a c as a (1 - |f|^2), with f the line's point
    // nearest the centre: written so, it keeps its digits when the line grazes.
    vec3 f = p - (b / a) * d;
    float disc = a * (1.0 - dot(f, f));
    if (disc < 0.0) return -1.0;
    float root = sqrt(disc);
    return b > 0.0 ? -c / (b + root) : (root - b) / a;
}

// L4.3 Handout section 4, "Leaving the faceted stone".
// One facet's plane dot(n, x) = h, given as plane = vec4(n, h) with n unit
// and outward. Where the ray p + s d (p inside or on the stone) leaves
// through that plane: s = (h - dot(n, p)) / dot(n, d) when the ray heads
// out of it, dot(n, d) > 0, and never below 0 (p on the plane gives 0,
// rounding may give less); otherwise (parallel or heading in) -1.0.
float planeExit(vec3 p, vec3 d, vec4 plane) {
    float towards = dot(plane.xyz, d);
    if (towards <= 0.0) return -1.0;
    return max((plane.w - dot(plane.xyz, p)) / towards, 0.0);
}

// L4.4 Handout section 5, "Bouncing inside".
// The travelling direction d reflected off a surface with unit normal n,
// either way round: d - 2 dot(d, n) n. GLSL's reflect() is allowed here.
vec3 reflectInside(vec3 d, vec3 n) {
    return d - 2.0 * dot(d, n) * n;
}

// L4.5 Handout section 6, "How much is mirror".
// Schlick's approximation of the share of light reflected at a surface:
//   R0 = ((1 - ratio) / (1 + ratio))^2,   R = R0 + (1 - R0) (1 - c)^5
// with c = cos(theta) = dot(n, v) in [0, 1] on the side the light comes from.
float schlick(float c, float ratio) {
    float r0 = (1.0 - ratio) / (1.0 + ratio);
    r0 *= r0;
    float m = 1.0 - c;
    return r0 + (1.0 - r0) * (m * m) * (m * m) * m;
}

// L4.6 Handout section 7, "Mirror and window".
// What comes back from a surface that reflects the share `reflected` (0 to
// 1) of the light: that share of the mirror's colour, and the rest of the
// stone's, the light refracted through it. Alpha comes out 1 as both are.
vec4 fresnelMix(vec4 stone, vec4 mirror, float reflected) {
    return mix(stone, mirror, reflected);
}

// L4.7 Handout section 8, "The exact equations".
// The exact share reflected for unpolarized light, from c = cos(theta) in
// [0, 1] and ratio: sin(theta') = ratio sin(theta); 1 when that is over 1
// (total internal reflection); else with c' = cos(theta')
//   r_s = (ratio c - c') / (ratio c + c'),   r_p = (c - ratio c') / (c + ratio c')
// and R = (r_s^2 + r_p^2) / 2.
float fresnelExact(float c, float ratio) {
    float sin2 = ratio * ratio * (1.0 - c * c);  // sin^2(theta')
    if (sin2 > 1.0) return 1.0;
    float ct = sqrt(1.0 - sin2);
    float rs = (ratio * c - ct) / (ratio * c + ct);
    float rp = (c - ratio * ct) / (c + ratio * ct);
    return 0.5 * (rs * rs + rp * rp);
}

// L4.8 Handout section 9, "Fire".
// Diamond's index of refraction at the wavelength lambda, in micrometres
// (0.38 to 0.78), by Peter's dispersion formula:
//   n^2 = 1 + 4.3356 L / (L - 0.1060^2) + 0.3306 L / (L - 0.1750^2),  L = lambda^2
float diamondIndex(float lambda) {
    float L = lambda * lambda;
    return sqrt(1.0 + 4.3356 * L / (L - 0.1060 * 0.1060) + 0.3306 * L / (L - 0.1750 * 0.1750));
}
