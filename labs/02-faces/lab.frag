// Lab 2 main fragment shader (provided). Calls your functions in faces.glsl
// according to the lecture step:
//   1 square, the lecture's table (texCoords attribute) -> lookupFace
//   2 square, naive st from position, your uprightTextureMatrix()
//   3 sphere, sphereTexCoordsXY, under tex1's wrap (the scenes use REPEAT)
//   4 sphere, sphereTexCoordsLatLong with plain texture(): the seam line
//   5 sphere, sphereTexCoordsLatLong with your sampleSeamless: no line
//   6 |step 4 - step 5| times diffGain
//
// Each step is its own program: the framework compiles this file with
// "#define STEP n", so a step holds only its own lookup.
in vec3 pModel;
in vec2 fTexCoords;
out vec4 outColor;

uniform sampler2D tex1;
uniform float diffGain;  // how much the difference view amplifies

void main() {
    // texture(), dFdx and fwidth need their neighbours in the 2x2 pixel
    // quad, so no lookup here is inside a branch. Steps 2 to 4 call
    // texture() themselves, so each of your functions can be checked
    // without the others.
#if STEP == 1
    outColor = lookupFace(tex1, fTexCoords);
#elif STEP == 2
    mat3 upright = uprightTextureMatrix();
    outColor = texture(tex1, (upright * vec3(squareNaiveTexCoords(pModel), 1.0)).xy);
#elif STEP == 3
    outColor = texture(tex1, sphereTexCoordsXY(pModel));
#else
    vec2 uv = sphereTexCoordsLatLong(pModel);
#if STEP == 4
    outColor = texture(tex1, uv);
#elif STEP == 5
    outColor = sampleSeamless(tex1, uv);
#else
    outColor = vec4(min(abs(texture(tex1, uv) - sampleSeamless(tex1, uv)).rgb * diffGain, vec3(1.0)), 1.0);
#endif
#endif
}
