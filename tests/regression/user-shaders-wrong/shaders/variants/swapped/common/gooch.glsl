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
    vec3 cool = clamp(vec3(0.0, 0.0, m.blue) + m.alpha * m.diffuse, 0.0, 1.0);
    vec3 warm = clamp(vec3(m.yellow, m.yellow, 0.0) + m.beta * m.diffuse, 0.0, 1.0);
    float t = (1.0 + NdotL) * 0.5;
    return t * cool + (1.0 - t) * warm;  // WRONG: cool and warm swapped (the printed eq. 2 read literally)
}

#include "highlight.glsl"
#endif
