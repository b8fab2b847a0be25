// Lab 1 vertex shader (provided): positions through the usual matrices, and
// the texture coordinates copied through, as the lecture's vertex shader does.
in vec3 position;
in vec2 texCoords;

uniform mat4 model2world;
uniform mat4 world2eye;
uniform mat4 eye2clip;
uniform mat3 texMatrix;  // the scene's uv_scale and uv_offset

out vec2 fTexCoords;

void main() {
    gl_Position = eye2clip * world2eye * model2world * vec4(position, 1.0);
    fTexCoords = (texMatrix * vec3(texCoords, 1.0)).xy;
}
