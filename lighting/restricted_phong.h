#pragma once
// Restricted-intensity Phong, SIG98 section 4.1 and Fig. 5: eq. 1,
// I = kd*ka + kd*max(0, l.n), with ka raised so the unlit side stays clear
// of the black edge lines and kd lowered so the lit side stays clear of the
// white highlights; the shading range is kd*ka .. kd*(1 + ka). White Phong
// highlights on top. GLSL twin: lighting/restricted_phong.glsl.

#include <string>

#include "lighting/field_range.h"
#include "lighting/highlight.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

struct RestrictedPhongParams {
  // Defaults: SIG98 says only "hand-tuned ka and kd" (the caption values are
  // not confirmed), so we choose kd = 0.6, ka = 0.4: range 0.24 .. 0.84,
  // 0.24 above black and 0.16 below white. ks = 1, exponent 30 our choice.
  // Ranges: in visit(), and kd*(1+ka) <= 1 in every channel
  // (cross_field_error): above, the lit side saturates to white, which the
  // restriction exists to avoid.
  Color kd{0.6, 0.6, 0.6};
  double ka = 0.4;
  double ks = 1.0;
  double exponent = 30.0;
  int highlight = highlight_white_blend;  // a HighlightBlend (lighting/highlight.h)

  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
    field(f, "ka", ka, kUnitRange);
    field(f, "ks", ks, kUnitRange);
    field(f, "exponent", exponent, kExponentRange);
    field(f, "highlight", highlight, kHighlightBlendRange);
  }

  // What the per-field ranges cannot say: the rule, and the first way the
  // fields break it (empty when they agree).
  static constexpr const char* cross_field_rule = "kd*(1+ka) <= 1 in every channel";
  std::string cross_field_error() const;
};

Color restricted_phong(const RestrictedPhongParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
