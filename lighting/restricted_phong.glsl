// Restricted-intensity Phong, SIG98 section 4.1 and Fig. 5: eq. 1 with ka
// raised and kd lowered, range kd*ka .. kd*(1+ka), plus white highlights.
// CPU twin: lighting/restricted_phong.h.
#include "lighting/highlight.glsl"
struct RestrictedPhongParams {
  vec3 kd;
  float ka;
  float ks;
  float exponent;
  int highlight;
};
uniform RestrictedPhongParams restricted_phong;

vec3 shade(vec3 n, vec3 l, vec3 v) {
  float x = dot(n, l);
  vec3 base = clamp_display(restricted_phong.kd * restricted_phong.ka + restricted_phong.kd * max(0.0, x));
  float h = phong_highlight(n, l, v, restricted_phong.exponent);
  return clamp_display(apply_highlight(restricted_phong.highlight, base, restricted_phong.ks * h, dot(n, l)));
}
