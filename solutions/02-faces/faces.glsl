// Lab 2: pasted faces. Your file: everything you write for this lab is in
// here. Read docs/labs/02-faces.md first; each task below names its section.
//
// Conventions for every function:
//   texCoords, st, uv  texture coordinates: (0,0) is the first texel
//           uploaded, which is the top-left pixel of an image file loaded
//           with flip = false; (1,1) is the far corner
//   pModel  the fragment's position in model space, interpolated from the
//           vertices: on the square z = 0; on the unit sphere slightly
//           inside it between vertices
// Helper you may use (common.glsl): the constant PI.

// L2.1 Handout section 2, "The lecture's square".
// The colour of texture t at texCoords, filtered and wrapped by the
// texture's own sampler state. texCoords come from the lecture's table:
// t = 0 is the top edge of the square, where the image's top row belongs.
// Any texCoords is valid, also outside [0,1]: there the texture's wrap mode
// decides what is read.
vec4 lookupFace(sampler2D t, vec2 texCoords) {
    // texture() is GLSL 3.30's name for the lecture's texture2D().
    return texture(t, texCoords);
}

// L2.2 Handout section 3, "A texture matrix".
// The texture matrix M, acting on 2D texture coordinates in homogeneous
// form (s, t, 1), that puts the image upright at step 2. The lab applies it
// to the square's naive coordinates st = ((x+1)/2, (y+1)/2), in which t
// grows upwards, and keeps the first two components of the product. At
// every point of the square those must be the (s, t) of the lecture's
// table. Points outside the square go through the same map. GLSL matrices
// are built column by column. No degenerate case.
mat3 uprightTextureMatrix() {
    return mat3(1.0, 0.0, 0.0,    // column 0: where s goes
                0.0, -1.0, 0.0,   // column 1: t is negated...
                0.0, 1.0, 1.0);   // column 2: ...and shifted up by 1
}

// L2.3 Handout section 4, "The lecture's first try".
// Texture coordinates for the sphere by the lecture's first try: s is the
// model-space x of pModel and t its y. They keep their own range, -1..1,
// unscaled and unflipped: the scenes use REPEAT, so every unit of coordinate
// is one more copy of the image. Points a little inside the sphere and
// points on its axis follow the same rule. No degenerate case.
vec2 sphereTexCoordsXY(vec3 pModel) {
    return pModel.xy;
}

// L2.4 Handout section 5, "Latitude and longitude".
// Longitude and latitude of the direction of pModel as texture coordinates
// (u, v), in the convention of the sphere mesh (framework/mesh.cpp), y up.
// u is the longitude in turns, in [0,1): 0 at +z, growing towards +x (0.25
// at +x, 0.5 at -z). v is the angle from the north pole in half turns: 0 at
// y = +1, 0.5 on the equator, 1 at y = -1. Only the direction counts: a
// point a little inside the sphere gets the (u, v) of the surface point
// straight out from the centre. u stays below 1 everywhere, also a hair
// either side of +z. On the y axis (the poles) every longitude meets:
// return u = 0 there. Rounding may leave the direction's y a hair past 1 in
// size: v must still come out 0 or 1 there, never NaN. pModel = 0 (the
// centre, never on the surface) has no direction: return (0, 0.5).
vec2 sphereTexCoordsLatLong(vec3 pModel) {
    // normalize(0) is NaN, so the centre is answered before it.
    if (pModel == vec3(0.0)) return vec2(0.0, 0.5);
    vec3 p = normalize(pModel);
    float u = 0.0;
    if (p.x != 0.0 || p.z != 0.0) {
        u = atan(p.x, p.z) / (2.0 * PI);  // -0.5 .. 0.5
        if (u < 0.0) u += 1.0;
        // -1e-9 + 1.0 rounds to exactly 1.0 in float: keep u below 1.
        if (u >= 1.0) u = 0.0;
    }
    // Rounding can put |p.y| a hair above 1, and acos is undefined there.
    float v = acos(clamp(p.y, -1.0, 1.0)) / PI;
    return vec2(u, v);
}

// L2.5 Handout section 6, "The seam".
// The colour of texture t at uv, for uv from sphereTexCoordsLatLong,
// filtered as if u did not wrap round. Away from the seam it is what
// texture(t, uv) gives. Across the seam, where u jumps from 1 back to 0, the
// picture has no line: the level of detail there is the one the pixels
// beside the seam get. That holds at whatever slant the seam crosses the
// pixel rows. Takes derivatives: call it in uniform control flow. No
// degenerate case.
vec4 sampleSeamless(sampler2D t, vec2 uv) {
    float uSeamAtZero = fract(uv.x);
    float uSeamAtHalf = fract(uv.x + 0.5) - 0.5;
    // Every derivative before the choice: a dFdx in a branch that pixels of
    // one 2x2 quad take differently is undefined.
    vec2 dZero = vec2(dFdx(uSeamAtZero), dFdy(uSeamAtZero));
    vec2 dHalf = vec2(dFdx(uSeamAtHalf), dFdy(uSeamAtHalf));
    // Away from the poles a quad straddles at most one of the two jumps
    // (they are half a turn apart), so the smaller footprint is the true one.
    vec2 du = fwidth(uSeamAtZero) <= fwidth(uSeamAtHalf) ? dZero : dHalf;
    vec2 dx = vec2(du.x, dFdx(uv.y)), dy = vec2(du.y, dFdy(uv.y));
    return textureGrad(t, uv, dx, dy);
}
