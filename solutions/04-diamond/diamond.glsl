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
// The unit direction v' in which a ray travelling along -v goes on through
// the surface with unit normal n, by the lecture's construction: v' lies in
// the plane of v and n, on the far side of the surface from v, at the angle
// theta' from the normal with sin(theta') = ratio sin(theta), theta (0 to
// 90 degrees) being v's angle from the normal.
// ratio may be any positive number, not only 1 / 2.4 and 2.4.
// n may be given pointing to either side of the surface: the answer is the
// same for n and -n.
// Head-on (v along n or -n) the ray goes straight through, and with ratio 1
// it goes on unbent, v' = -v; no input of this contract may give NaN.
// When no angle has that sine (past the critical angle: total internal
// reflection) no ray gets through: return vec3(0.0), exactly.
// Build it from the lecture's u, u' and s': GLSL's refract() does not earn
// the points here, and neither does pow for |u'|^2.
vec3 refractLecture(vec3 v, vec3 n, float ratio) {
    if (dot(v, n) < 0.0) n = -n;  // the normal on v's side
    vec3 u = v - dot(v, n) * n;   // v's part along the surface: |u| = sin(theta)
    vec3 uPrime = -ratio * u;     // Snell: sin(theta') = ratio sin(theta)
    float cos2 = 1.0 - dot(uPrime, uPrime);
    if (cos2 < 0.0) return vec3(0.0);  // past the critical angle
    return uPrime - sqrt(cos2) * n;
}

// L4.2 Handout section 3, "Leaving the sphere".
// Where the ray p + s d leaves the unit sphere round the origin: the s at
// which it crosses the sphere from inside to outside.
// p is inside the sphere or on it (a surface point from the mesh, whose |p|
// may be a little under or over 1); d need not be unit, and s counts
// lengths of d.
// From a point on the sphere, a ray heading in leaves on the far side, and
// one heading out leaves at once, at s about 0. From a p a hair outside, a
// ray heading out has already left: 0, a hair below it, or -1.0 (the lab
// clamps s at 0) are all right there, and nothing further along the ray.
// When the line p + s d does not meet the sphere at all (no real s), return
// -1.0.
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
// and outward: the stone lies where dot(n, x) <= h.
// Return the s at which the ray p + s d (p inside or on the stone) crosses
// this plane from inside to outside; d need not be unit.
// A ray that never crosses it that way (it runs parallel to the plane, or
// heads in through it) gets -1.0.
// A crossing is never below 0: a p on the plane whose ray heads out leaves
// at once, at 0, even where rounding puts p a hair to either side.
float planeExit(vec3 p, vec3 d, vec4 plane) {
    float towards = dot(plane.xyz, d);
    if (towards <= 0.0) return -1.0;
    return max((plane.w - dot(plane.xyz, p)) / towards, 0.0);
}

// L4.4 Handout section 5, "Bouncing inside".
// The direction a ray travelling along d goes on in after a mirror
// reflection off a surface with unit normal n (total internal reflection
// inside the stone): unit, like d.
// n may point either way, towards the ray or away from it: the answer is
// the same.
// d is the way the ray travels, not a v pointing away from the surface as
// in lab 3's reflectEye.
// No built-in is forbidden here.
vec3 reflectInside(vec3 d, vec3 n) {
    return d - 2.0 * dot(d, n) * n;
}

// L4.5 Handout section 6, "How much is mirror".
// The share of the light a surface reflects, 0 to 1, by Schlick's
// approximation, from c = cos(theta) = dot(n, v) in [0, 1] on the side the
// light comes from, and ratio.
// Head-on (c = 1) it is the surface's normal-incidence reflectance R0, the
// same for ratio and 1 / ratio (about 0.17 between air and diamond); at
// grazing (c = 0) it is 1 for every ratio.
// From the denser side (ratio > 1) the approximation is taken at the angle
// on the less dense side, and past the critical angle it is 1.
// c may lie a rounding step outside [0, 1] (a dot product of unit vectors):
// the answer is then that of the nearest end, never NaN.
// With ratio 1 there is no surface to speak of and R0 is 0.
float schlick(float c, float ratio) {
    float r0 = (1.0 - ratio) / (1.0 + ratio);
    r0 *= r0;
    // From the dense side the angle that counts is the one outside.
    if (ratio > 1.0) {
        float sin2 = ratio * ratio * (1.0 - c * c);
        if (sin2 >= 1.0) return 1.0;
        c = sqrt(1.0 - sin2);
    }
    float m = 1.0 - c;
    return r0 + (1.0 - r0) * (m * m) * (m * m) * m;
}

// L4.6 Handout section 7, "Mirror and window".
// What comes back from a surface that reflects the share `reflected` (0 to
// 1) of the light: that share of the mirror's colour, and the rest of the
// stone's, the light refracted through it.
// reflected = 0 gives the stone's colour alone, 1 the mirror's alone.
// Alpha comes out 1 as both are.
vec4 fresnelMix(vec4 stone, vec4 mirror, float reflected) {
    return mix(stone, mirror, reflected);
}

// L4.7 Handout section 8, "The exact equations".
// The exact share of the light a surface reflects, for unpolarized light
// (the mean of the shares of its two polarizations), by Fresnel's
// equations, from c = cos(theta) in [0, 1] on the side the light comes from
// and ratio (the refracted ray obeys sin(theta') = ratio sin(theta)).
// Head-on (c = 1) it equals Schlick's R0, and at grazing (c = 0) it is 1.
// Past the critical angle, where no refracted ray exists (total internal
// reflection), all the light is reflected: 1.
// With ratio 1 there is no surface: 0 at every angle, grazing included.
// c may lie a rounding step outside [0, 1]: the answer is then that of the
// nearest end, never NaN.
float fresnelExact(float c, float ratio) {
    if (ratio == 1.0) return 0.0;  // no surface: at grazing the formula is 0 / 0
    float sin2 = ratio * ratio * (1.0 - c * c);  // sin^2(theta')
    if (sin2 > 1.0) return 1.0;
    float ct = sqrt(1.0 - sin2);
    float rs = (ratio * c - ct) / (ratio * c + ct);
    float rp = (c - ratio * ct) / (c + ratio * ct);
    return 0.5 * (rs * rs + rp * rp);
}

// L4.8 Handout section 9, "Fire".
// Diamond's index of refraction n at the wavelength lambda, in micrometres
// (0.38 to 0.78), by Peter's dispersion formula with the constants of
// handout section 9.
// It falls from blue to red: 2.4173 at the sodium D line, lambda = 0.5893.
float diamondIndex(float lambda) {
    float L = lambda * lambda;
    return sqrt(1.0 + 4.3356 * L / (L - 0.1060 * 0.1060) + 0.3306 * L / (L - 0.1750 * 0.1750));
}
