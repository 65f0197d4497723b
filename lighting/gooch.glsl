// The full cool-to-warm model, SIG98 section 4.2, eq. 3 and Fig. 7, with
// k_cool/k_warm clamped to [0,1] and optional white highlights.
// CPU twin: lighting/gooch.h.
#include "lighting/highlight.glsl"
#include "lighting/cool_warm.glsl"
struct GoochParams {
  vec3 kd;
  float b;
  float y;
  float alpha;
  float beta;
  float ks;
  float exponent;
  int highlight;
};
uniform GoochParams gooch;

vec3 shade(vec3 n, vec3 l, vec3 v) {
  float t = 0.5 * (1.0 + dot(n, l));
  vec3 base = t * gooch_warm(gooch.y, gooch.beta, gooch.kd) + (1.0 - t) * gooch_cool(gooch.b, gooch.alpha, gooch.kd);
  float h = phong_highlight(n, l, v, gooch.exponent);
  return clamp_display(apply_highlight(gooch.highlight, base, gooch.ks * h, dot(n, l)));
}
