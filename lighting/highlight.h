#pragma once
// White highlights, SIG98 section 4.1: "the traditional Phong exponential
// term" in white, from the single light; SIG98 gives no exponent, so every
// model keeps it a parameter. GLSL twin: lighting/highlight.glsl.

#include <algorithm>
#include <cmath>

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

// Display values live in [0,1]; every model clamps its result last.
inline Color clamp_display(const Color& c) { return glm::clamp(c, Color(0.0), Color(1.0)); }

}  // namespace gooch::lighting
