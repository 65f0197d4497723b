// Cool-to-warm lighting of a forward renderer's "NPR" material, in world
// space. SIG98 (Gooch, Gooch, Shirley, Cohen), eq. 3:
//   k_cool = (0, 0, b) + alpha * kd,  k_warm = (y, y, 0) + beta * kd,
//   I = t * k_warm + (1 - t) * k_cool,  t = (1 + l.n) / 2,
// with a white Phong highlight blended over it: c + s * (1 - c).
#pragma once

struct PointLight {
    vec3 position;   // world space
    vec3 color;      // unused by the NPR model, kept by the engine
    float intensity; // 0 switches a light off
};

vec3 npr_cool(vec3 kd, float b, float alpha) { return clamp(vec3(0.0, 0.0, b) + alpha * kd, 0.0, 1.0); }
vec3 npr_warm(vec3 kd, float y, float beta) { return clamp(vec3(y, y, 0.0) + beta * kd, 0.0, 1.0); }

vec3 npr_shade(vec3 N, vec3 L, vec3 V, vec3 kd, float b, float y, float alpha, float beta, float ks, float shininess) {
    float t = 0.5 * (1.0 + dot(N, L));
    vec3 base = mix(npr_cool(kd, b, alpha), npr_warm(kd, y, beta), t);
    vec3 R = reflect(-L, N);
    float rv = max(dot(R, V), 0.0);
    float s = rv > 0.0 ? ks * pow(rv, shininess) : 0.0;
    return clamp(base + s * (vec3(1.0) - base), 0.0, 1.0);
}
