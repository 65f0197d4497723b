#pragma once
// White highlight over a tone: the Phong lobe blended towards white.
vec3 white_highlight(vec3 tone, vec3 N, vec3 L, vec3 V, float ks, float shininess) {
    vec3 R = 2.0 * dot(N, L) * N - L;
    float rv = max(0.0, dot(R, V));
    float s = rv > 0.0 ? ks * pow(rv, shininess) : 0.0;
    return tone + vec3(s);  // WRONG: the highlight added, not blended towards white: it overflows
}
