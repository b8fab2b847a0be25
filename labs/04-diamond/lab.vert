// Lab 4 vertex shader (provided): positions through the usual matrices; the
// fragment shader works in model space, as the lecture does, so the point
// and the normal go through as they are.
in vec3 position;
in vec3 normal;

uniform mat4 model2world;
uniform mat4 world2eye;
uniform mat4 eye2clip;

out vec3 pModel;
// Interpolated across a triangle, so between vertices it is shorter than 1
// (much shorter on the coarse sphere; the diamond's facets are flat): the fragment shader renormalizes it.
out vec3 nModel;

void main() {
    gl_Position = eye2clip * world2eye * model2world * vec4(position, 1.0);
    pModel = position;
    nModel = normal;
}
