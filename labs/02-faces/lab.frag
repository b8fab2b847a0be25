// Lab 2 main fragment shader (provided). Calls your functions in faces.glsl
// according to the lecture step:
//   1 square, the lecture's table (texCoords attribute) -> lookupFace
//   2 square, naive st from position, your uprightTextureMatrix()
//   3 sphere, sphereTexCoordsXY, under tex1's wrap (the scenes use REPEAT)
//   4 sphere, sphereTexCoordsLatLong with plain texture(): the seam line
//   5 sphere, sphereTexCoordsLatLong with your sampleSeamless: no line
//   6 |step 4 - step 5| times diffGain
in vec3 pModel;
in vec2 fTexCoords;
out vec4 outColor;

uniform sampler2D tex1;
uniform int step;
uniform float diffGain;  // how much the difference view amplifies

void main() {
    // texture(), dFdx and fwidth need their neighbours in the 2x2 pixel quad,
    // so every step's lookup happens here, in uniform control flow, and the
    // branch below only chooses. Steps 2 to 4 call texture() themselves, so
    // each of your functions can be checked without the others.
    vec4 face = lookupFace(tex1, fTexCoords);

    mat3 upright = uprightTextureMatrix();
    vec4 matrixFace = texture(tex1, (upright * vec3(squareNaiveTexCoords(pModel), 1.0)).xy);

    vec4 firstTry = texture(tex1, sphereTexCoordsXY(pModel));

    vec2 uv = sphereTexCoordsLatLong(pModel);
    vec4 withSeam = texture(tex1, uv);
    vec4 seamless = sampleSeamless(tex1, uv);

    vec4 color;
    if (step == 1) color = face;
    else if (step == 2) color = matrixFace;
    else if (step == 3) color = firstTry;
    else if (step == 4) color = withSeam;
    else if (step == 5) color = seamless;
    else color = vec4(min(abs(withSeam - seamless).rgb * diffGain, vec3(1.0)), 1.0);
    outColor = color;
}
