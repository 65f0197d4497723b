#version 330 core
// An engine's one material program, compiled once per variant with
// #defines written after the #version line, as Magnum compiles Phong.vert
// and Phong.frag. Both stages see the same defines (material.frag lists them).
#ifndef LIGHT_COUNT
#error "the engine sets LIGHT_COUNT (gooch shader-info -D LIGHT_COUNT=1)"
#endif

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 transformationMatrix;  // object to eye
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

out vec3 transformedNormal;
out vec3 cameraDirection;

void main() {
    vec4 eye = transformationMatrix * vec4(position, 1.0);
    transformedNormal = normalMatrix * normal;
    cameraDirection = -eye.xyz;
    gl_Position = projectionMatrix * eye;
}
