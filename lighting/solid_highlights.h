#pragma once
// Solid colour with white highlights, SIG98 section 4.1 and Fig. 4: one
// constant object colour (the paper's figure shows only highlights and edge
// lines on it) plus the white Phong highlight of lighting/highlight.h.
// GLSL twin: lighting/solid_highlights.glsl.

#include "lighting/field_range.h"
#include "lighting/highlight.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

struct SolidHighlightsParams {
  // Defaults (our choice): mid grey, full-strength highlight, exponent 30.
  // Ranges: in visit().
  Color kd{0.5, 0.5, 0.5};
  double ks = 1.0;
  double exponent = 30.0;
  int highlight = highlight_white_blend;  // a HighlightBlend (lighting/highlight.h)

  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
    field(f, "ks", ks, kUnitRange);
    field(f, "exponent", exponent, kExponentRange);
    field(f, "highlight", highlight, kHighlightBlendRange);
  }
};

// I = kd + ks*h*(1 - kd), h the Phong highlight term.
Color solid_highlights(const SolidHighlightsParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
