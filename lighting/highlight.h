#pragma once
// White highlights, SIG98 section 4.1: "the traditional Phong exponential
// term" in white, from the single light; SIG98 gives no exponent, so every
// model keeps it a parameter. GLSL twin: lighting/highlight.glsl.

#include <algorithm>
#include <cmath>
#include <string_view>

#include "lighting/field_range.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

// max(0, r.v)^exponent with r = 2(n.l)n - l, the mirror of l about n.
// pow(0, 0) is taken as 1, so exponent 0 is a highlight of constant strength
// (C's pow agrees; GLSL's pow leaves it undefined, hence the twin's branch).
// Not gated on l.n > 0: the term stays continuous at the terminator, and with
// the SIG98 light (perpendicular to the gaze) r.v <= 0 on the unlit side.
// Range: kExponentRange (lighting/field_range.h), enforced where suites are
// read; a negative exponent still counts as 0 here.
inline double phong_highlight(const Vec3& n, const Vec3& l, const Vec3& v, double exponent) {
  const Vec3 r = 2.0 * glm::dot(n, l) * n - l;
  const double rv = std::max(0.0, glm::dot(r, v));
  if (exponent <= 0.0) return 1.0;
  if (rv <= 0.0) return 0.0;
  return std::pow(rv, exponent);
}

// A white highlight of strength s in [0,1] over a display colour c in
// [0,1]: c + s*(1 - c), which reaches white at s = 1 and never leaves [0,1]
// (the "s*white + (1-s)*c" of Real-Time Rendering 4th ed. eq. 5.1). It is
// also what additive-style blending glBlendFunc(GL_ONE_MINUS_DST_COLOR,
// GL_ONE) computes, so two_light's second GL pass gives the same value.
inline Color add_white_highlight(const Color& c, double s) { return c + s * (Color(1.0) - c); }

// How a highlight of strength s meets the colour c under it: the
// `highlight` field of the models with white highlights (gooch,
// solid_highlights, restricted_phong, metal). Engines differ here, and a
// shader is judged exactly only against the variant it computes.
enum HighlightBlend : int {
  // c + s(1 - c), add_white_highlight: SIG98's white highlight; the default.
  highlight_white_blend = 0,
  // c + s where l.n > 0, c elsewhere, then clamped by the model (as a
  // framebuffer clamps): the gated additive term of Qt3D's QGoochMaterial
  // and the copies of it (QGIS).
  highlight_additive = 1,
  // c + s everywhere, then clamped: the ungated pow(max(r.v, 0), p) added by
  // 3Dlabs' Gooch shader (Rost, "OpenGL Shading Language", Gooch shading)
  // and its many copies.
  highlight_additive_ungated = 2,
};
inline constexpr std::string_view kHighlightBlendNames[] = {"white_blend", "additive", "additive_ungated"};
inline constexpr FieldRange kHighlightBlendRange{0, 2, kHighlightBlendNames};

// c with a highlight of strength s >= 0 by `blend` (a HighlightBlend), at a
// point where l.n = n_dot_l; not clamped (the models clamp last).
inline Color apply_highlight(int blend, const Color& c, double s, double n_dot_l) {
  if (blend == highlight_additive) return n_dot_l > 0.0 ? c + Color(s) : c;
  if (blend == highlight_additive_ungated) return c + Color(s);
  return add_white_highlight(c, s);
}

// Display values live in [0,1]; every model clamps its result last.
inline Color clamp_display(const Color& c) { return glm::clamp(c, Color(0.0), Color(1.0)); }

}  // namespace gooch::lighting
