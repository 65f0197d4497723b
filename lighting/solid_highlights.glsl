// Solid colour with white highlights, SIG98 section 4.1 and Fig. 4.
// CPU twin: lighting/solid_highlights.h.
#include "lighting/highlight.glsl"
struct SolidHighlightsParams {
  vec3 kd;
  float ks;
  float exponent;
  int highlight;
};
uniform SolidHighlightsParams solid_highlights;

vec3 shade(vec3 n, vec3 l, vec3 v) {
  vec3 base = clamp_display(solid_highlights.kd);
  float h = phong_highlight(n, l, v, solid_highlights.exponent);
  return clamp_display(apply_highlight(solid_highlights.highlight, base, solid_highlights.ks * h, dot(n, l)));
}
