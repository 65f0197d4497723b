// White highlights, SIG98 section 4.1: the traditional Phong term in white.
// CPU twin: lighting/highlight.h (same names, same branches).
float phong_highlight(vec3 n, vec3 l, vec3 v, float exponent) {
  vec3 r = 2.0 * dot(n, l) * n - l;
  float rv = max(0.0, dot(r, v));
  if (exponent <= 0.0) return 1.0;  // pow(0, 0) := 1; GLSL leaves it undefined
  if (rv <= 0.0) return 0.0;
  return pow(rv, exponent);
}

vec3 add_white_highlight(vec3 c, float s) { return c + s * (vec3(1.0) - c); }

// HIGHLIGHT_* are lighting/highlight.h's HighlightBlend values.
const int HIGHLIGHT_ADDITIVE = 1;
const int HIGHLIGHT_ADDITIVE_UNGATED = 2;
vec3 apply_highlight(int blend, vec3 c, float s, float n_dot_l) {
  if (blend == HIGHLIGHT_ADDITIVE) return n_dot_l > 0.0 ? c + vec3(s) : c;
  if (blend == HIGHLIGHT_ADDITIVE_UNGATED) return c + vec3(s);
  return add_white_highlight(c, s);
}

vec3 clamp_display(vec3 c) { return clamp(c, vec3(0.0), vec3(1.0)); }
