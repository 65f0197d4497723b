#version 410 core
// A scene-graph viewer's Gooch material: one directional light given in eye
// space, the eye at the origin.
#include "common/gooch.glsl"

uniform GoochMaterial u_material;
uniform vec3 u_lightDirection;  // eye space, towards the light
uniform float u_specular;
uniform float u_shininess;

in vec3 v_eyePosition;
in vec3 v_eyeNormal;

out vec4 o_color;
out vec4 o_normal;  // a second target of the viewer's G-buffer, unused here

void main() {
    vec3 N = normalize(v_eyeNormal);
    vec3 L = normalize(u_lightDirection);
    vec3 V = normalize(-v_eyePosition);
    vec3 c = white_highlight(gooch_tone(u_material, dot(N, L)), N, L, V, u_specular, u_shininess);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
    o_normal = vec4(N * 0.5 + 0.5, 1.0);
}
