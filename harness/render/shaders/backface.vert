#version 330 core
// Back faces for the silhouette methods of ITI (harness/render/backface_silhouette_pass.h):
// positions only, camera-relative as in surface.vert.
layout(location = 0) in vec3 position;

uniform mat4 u_model;            // translate(-eye) * model
uniform mat4 u_view_projection;  // projection * view * translate(eye)

void main() { gl_Position = u_view_projection * (u_model * vec4(position, 1.0)); }
