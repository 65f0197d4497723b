// Anisotropic metal, SIG98 section 5 and Fig. 10, with ITI's table variant.
// CPU twin: lighting/metal.h, whose file comment defines the stripe
// coordinate (angle around the milling axis, 0 at the poles), the white
// stripe, the cool-to-warm shift and the highlight. The table itself is
// drawn on the CPU and arrives as metal_stripes[].
#include "lighting/vectors.glsl"
#include "lighting/highlight.glsl"
#include "lighting/cool_warm.glsl"
struct MetalParams {
  int variant;
  vec3 axis;
  int stripe_count;
  int seed;
  float stripe_min;
  float stripe_max;
  bool white_stripe;
  float iti_bias;
  float iti_scale;
  vec3 kd;
  float cool_warm_shift;
  float b;
  float y;
  float alpha;
  float beta;
  float ks;
  float exponent;
  int highlight;
};
uniform MetalParams metal;
uniform float metal_stripes[64];  // kMaxMetalStripes; stripe_count are used

const float METAL_PI = 3.14159265358979;

float metal_wrap(float s, int n) { return s - float(n) * floor(s / float(n)); }

float metal_angle(vec3 b1, vec3 b2, vec3 d) {
  float x = dot(d, b1), y = dot(d, b2);
  if (x * x + y * y < 1e-12) return 0.0;
  return atan(y, x);
}

vec3 shade(vec3 n, vec3 l, vec3 v) {
  vec3 a = safe_normalize(metal.axis, vec3(0.0, 1.0, 0.0));
  vec3 helper = abs(a.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 b1 = normalize(cross(a, helper));
  vec3 b2 = cross(a, b1);
  int count = metal.stripe_count;
  float phi = metal_angle(b1, b2, n);
  float u = metal.variant == 1 ? abs(phi) / METAL_PI : phi / (2.0 * METAL_PI);
  float s = metal_wrap(u * float(count) - 0.5, count);
  int i0 = min(int(floor(s)), count - 1);
  int i1 = (i0 + 1) % count;
  float f = s - float(i0);
  int white = -1;
  if (metal.variant == 0 && metal.white_stripe) {
    float sl = metal_wrap(metal_angle(b1, b2, l) / (2.0 * METAL_PI) * float(count) - 0.5, count);
    white = int(floor(sl + 0.5)) % count;
  }
  float v0 = i0 == white ? 1.0 : metal_stripes[i0];
  float v1 = i1 == white ? 1.0 : metal_stripes[i1];
  float intensity = v0 + f * (v1 - v0);

  vec3 base = intensity * metal.kd;
  float t = 0.5 * (1.0 + dot(n, l));
  vec3 shifted = t * gooch_warm(metal.y, metal.beta, base) + (1.0 - t) * gooch_cool(metal.b, metal.alpha, base);
  vec3 c = clamp_display(base + metal.cool_warm_shift * (shifted - base));
  float h = phong_highlight(n, l, v, metal.exponent);
  return clamp_display(apply_highlight(metal.highlight, c, metal.ks * h, dot(n, l)));
}
