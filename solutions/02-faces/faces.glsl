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
// The colour of texture t at texCoords, which come from the lecture's table
// (top edge t = 0). Filtering and wrapping are t's own sampler state, so any
// texCoords is valid, also outside [0,1].
vec4 lookupFace(sampler2D t, vec2 texCoords) {
    // texture() is GLSL 3.30's name for the lecture's texture2D().
    return texture(t, texCoords);
}

// L2.2 Handout section 3, "A texture matrix".
// The 3x3 matrix M for 2D texture coordinates in homogeneous form, applied
// as (M * vec3(st, 1.0)).xy to the naive st = ((x+1)/2, (y+1)/2) of the
// square, that shows the image upright: s stays, t becomes 1 - t. GLSL
// matrices are built column by column. No degenerate case.
mat3 uprightTextureMatrix() {
    return mat3(1.0, 0.0, 0.0,    // column 0: where s goes
                0.0, -1.0, 0.0,   // column 1: t is negated...
                0.0, 1.0, 1.0);   // column 2: ...and shifted up by 1
}

// L2.3 Handout section 4, "The lecture's first try".
// The sphere's x and y taken directly as texture coordinates, each in -1..1
// (the scenes use REPEAT, so every unit of coordinate is one copy of the
// image). Return them unchanged: no scaling, no flip. No degenerate case.
vec2 sphereTexCoordsXY(vec3 pModel) {
    return pModel.xy;
}

// L2.4 Handout section 5, "Latitude and longitude".
// Longitude and latitude of the direction of pModel, in the convention of
// the sphere mesh (framework/mesh.cpp), y up:
//   u = atan(x, z) / (2 pi), wrapped into [0,1): 0 at +z, growing towards +x
//   v = acos(y) / pi: 0 at the north pole (y = +1), 1 at the south pole
// Normalize pModel first; clamp the acos argument to [-1,1] anyway.
// Degenerate cases: at a pole (x = z = 0) atan is undefined: return u = 0.
// pModel = 0 (the centre, never on the surface): return (0, 0.5).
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
// texture(t, uv) for uv from sphereTexCoordsLatLong, but without the line
// at the seam: sample at uv with textureGrad, giving it derivatives of u
// that do not jump. Of fract(u) (jumps at u = 0) and fract(u + 0.5) - 0.5
// (the same point, jumps at u = 0.5 instead) use the derivatives of the one
// whose fwidth is smaller; v's derivatives are dFdx(uv.y) and dFdy(uv.y).
// Takes derivatives: call it in uniform control flow. No degenerate case.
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
