#version 150
// A tutorial-style Gouraud vertex stage: the colour is computed per vertex
// in world space and interpolated.
#include <gooch_vertex.glsl>

in vec3 vertexPosition_modelspace;
in vec3 vertexNormal_modelspace;

uniform mat4 MVP;
uniform mat4 M;
uniform vec3 LightDirection_worldspace;
uniform vec3 EyePosition_worldspace;
uniform vec3 MaterialDiffuseColor;
uniform vec4 CoolWarm;
uniform vec2 Phong;

out vec3 fragmentColor;

void main() {
    gl_Position = MVP * vec4(vertexPosition_modelspace, 1.0);
    vec3 p = (M * vec4(vertexPosition_modelspace, 1.0)).xyz;
    vec3 n = normalize(mat3(M) * vertexNormal_modelspace);
    vec3 l = normalize(LightDirection_worldspace);
    vec3 v = normalize(EyePosition_worldspace - p);
    fragmentColor = goochVertexColor(n, l, v, MaterialDiffuseColor, CoolWarm, Phong);
}
