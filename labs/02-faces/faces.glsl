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

// TODO(L2.1) Handout section 2, "The lecture's square".
// The colour of texture t at texCoords, filtered and wrapped by the
// texture's own sampler state. texCoords come from the lecture's table:
// t = 0 is the top edge of the square, where the image's top row belongs.
// Any texCoords is valid, also outside [0,1]: there the texture's wrap mode
// decides what is read.
vec4 lookupFace(sampler2D t, vec2 texCoords) {
    // TODO(L2.1): replace this line.
    return TODO_COLOR;
}

// TODO(L2.2) Handout section 3, "A texture matrix".
// The texture matrix M, acting on 2D texture coordinates in homogeneous
// form (s, t, 1), that puts the image upright at step 2. The lab applies it
// to the square's naive coordinates st = ((x+1)/2, (y+1)/2), in which t
// grows upwards, and keeps the first two components of the product. At
// every point of the square those must be the (s, t) of the lecture's
// table. Points outside the square go through the same map. GLSL matrices
// are built column by column. No degenerate case.
mat3 uprightTextureMatrix() {
    // TODO(L2.2): replace this line. The identity leaves the picture upside down.
    return mat3(1.0);
}

// TODO(L2.3) Handout section 4, "The lecture's first try".
// Texture coordinates for the sphere by the lecture's first try: s is the
// model-space x of pModel and t its y. They keep their own range, -1..1,
// unscaled and unflipped: the scenes use REPEAT, so every unit of coordinate
// is one more copy of the image. Points a little inside the sphere and
// points on its axis follow the same rule. No degenerate case.
vec2 sphereTexCoordsXY(vec3 pModel) {
    // TODO(L2.3): replace this line. (0,0) paints the sphere one flat colour.
    return vec2(0.0);
}

// TODO(L2.4) Handout section 5, "Latitude and longitude".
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
    // TODO(L2.4): replace this line. (0,0) paints the sphere one flat colour.
    return vec2(0.0);
}

// TODO(L2.5) Handout section 6, "The seam".
// The colour of texture t at uv, for uv from sphereTexCoordsLatLong,
// filtered as if u did not wrap round. Away from the seam it is what
// texture(t, uv) gives. Across the seam, where u jumps from 1 back to 0, the
// picture has no line: the level of detail there is the one the pixels
// beside the seam get. That holds at whatever slant the seam crosses the
// pixel rows. Takes derivatives: call it in uniform control flow. No
// degenerate case.
vec4 sampleSeamless(sampler2D t, vec2 uv) {
    // TODO(L2.5): replace this line.
    return TODO_COLOR;
}
