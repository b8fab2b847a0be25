// Every probe draws the lecture's square over the whole target: one pixel per case.
in vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
