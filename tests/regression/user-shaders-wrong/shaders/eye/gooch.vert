#version 410 core
// A scene-graph viewer's vertex stage: everything in eye space.
layout(location = 0) in vec4 a_vertex;
layout(location = 2) in vec3 a_normal;

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;

out vec3 v_eyePosition;
out vec3 v_eyeNormal;

void main() {
    vec4 eye = u_modelView * a_vertex;
    v_eyePosition = eye.xyz;
    v_eyeNormal = u_normalMatrix * a_normal;
    gl_Position = u_projection * eye;
}
