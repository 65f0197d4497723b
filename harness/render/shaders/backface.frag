#version 330 core
// The line colour, for every back-face fragment that passes the depth test
// (harness/render/backface_silhouette_pass.h).
uniform vec3 u_color;

out vec4 frag_color;

void main() { frag_color = vec4(u_color, 1.0); }
