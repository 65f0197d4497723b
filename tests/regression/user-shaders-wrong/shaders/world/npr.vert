#version 330 core
// A forward renderer's mesh vertex stage: world-space position and normal
// out, one view-projection matrix for the camera.
in vec3 inPosition;
in vec3 inNormal;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProj;

out vec3 vWorldPos;
out vec3 vWorldNormal;

void main() {
    vec4 world = uModel * vec4(inPosition, 1.0);
    vWorldPos = world.xyz;
    vWorldNormal = uNormalMatrix * inNormal;
    gl_Position = uViewProj * world;
}
