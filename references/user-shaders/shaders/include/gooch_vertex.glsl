// Per-vertex cool-to-warm shading (SIG98 eq. 3) for a Gouraud pipeline.
vec3 goochVertexColor(vec3 n, vec3 l, vec3 v, vec3 kd, vec4 coolWarm, vec2 phong) {
    // coolWarm = (b, y, alpha, beta); phong = (ks, exponent)
    vec3 kCool = clamp(vec3(0.0, 0.0, coolWarm.x) + coolWarm.z * kd, 0.0, 1.0);
    vec3 kWarm = clamp(vec3(coolWarm.y, coolWarm.y, 0.0) + coolWarm.w * kd, 0.0, 1.0);
    float t = 0.5 * (1.0 + dot(n, l));
    vec3 c = t * kWarm + (1.0 - t) * kCool;
    vec3 r = reflect(-l, n);
    float rv = max(0.0, dot(r, v));
    float s = rv > 0.0 ? phong.x * pow(rv, phong.y) : 0.0;
    return clamp(c + s * (1.0 - c), 0.0, 1.0);
}
