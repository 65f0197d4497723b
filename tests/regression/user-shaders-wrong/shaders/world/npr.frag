#version 330 core
// The engine's NPR material: point lights in world space, the first
// `uLightCount` of them shading the surface.
#pragma include lighting.glsl

#define MAX_LIGHTS 2
uniform PointLight lights[MAX_LIGHTS];
uniform int uLightCount;
uniform vec3 uCameraPos;

uniform vec3 uBaseColor;
uniform float uCoolBlue, uWarmYellow, uAlpha, uBeta;
uniform float uSpecular, uShininess;

in vec3 vWorldPos;
in vec3 vWorldNormal;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 V = normalize(uCameraPos - vWorldPos);
    vec3 color = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L = normalize(lights[i].position - vWorldPos);
        color += lights[i].intensity *
                 npr_shade(N, L, V, uBaseColor, uCoolBlue, uWarmYellow, uAlpha, uBeta, uSpecular, uShininess);
    }
    fragColor = vec4(color, 1.0);
}
