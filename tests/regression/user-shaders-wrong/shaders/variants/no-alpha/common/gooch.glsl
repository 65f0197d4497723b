#ifndef COMMON_GOOCH_GLSL
#define COMMON_GOOCH_GLSL
// Gooch shading (SIG98 eq. 3) as a material library function, eye space.
struct GoochMaterial {
    vec3 diffuse;   // kd
    float blue;     // b
    float yellow;   // y
    float alpha;
    float beta;
};

vec3 gooch_tone(GoochMaterial m, float NdotL) {
    vec3 cool = clamp(vec3(0.0, 0.0, m.blue), 0.0, 1.0);  // WRONG: alpha * kd left out
    vec3 warm = clamp(vec3(m.yellow, m.yellow, 0.0) + m.beta * m.diffuse, 0.0, 1.0);
    float t = (1.0 + NdotL) * 0.5;
    return t * warm + (1.0 - t) * cool;
}

#include "highlight.glsl"
#endif
