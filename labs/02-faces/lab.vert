// Lab 2 vertex shader (provided): positions through the usual matrices, the
// texture coordinates copied through as in the lecture, and the model-space
// position, from which the fragment shader makes its own texture coordinates.
in vec3 position;
in vec2 texCoords;

uniform mat4 model2world;
uniform mat4 world2eye;
uniform mat4 eye2clip;
uniform mat3 texMatrix;  // the scene's uv_scale and uv_offset

out vec3 pModel;
out vec2 fTexCoords;

void main() {
    gl_Position = eye2clip * world2eye * model2world * vec4(position, 1.0);
    // Interpolated across a triangle, so between vertices it lies slightly
    // inside the sphere: the fragment shader normalizes where that matters.
    pModel = position;
    fTexCoords = (texMatrix * vec3(texCoords, 1.0)).xy;
}
