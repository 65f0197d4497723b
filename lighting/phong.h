#pragma once
// Phong, SIG98 section 4.1 and Fig. 3: I = ka*kd + kd*max(0, l.n) +
// ks*max(0, r.v)^p, clamped to [0,1]. The paper's Fig. 3 uses kd = 1,
// ka = 0: the unlit half is flat black and highlights are lost on the
// saturated lit side, which is what the NPR models improve on.
// GLSL twin: lighting/phong.glsl.

#include "lighting/field_range.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

struct PhongParams {
  // Defaults: kd = 1, ka = 0 as in SIG98 Fig. 3; ks = 1 (a white
  // highlight) and exponent 30 are our choice, SIG98 gives none.
  // Ranges: in visit().
  Color kd{1.0, 1.0, 1.0};
  double ka = 0.0;
  double ks = 1.0;
  double exponent = 30.0;

  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
    field(f, "ka", ka, kUnitRange);
    field(f, "ks", ks, kUnitRange);
    field(f, "exponent", exponent, kExponentRange);
  }
};

// n, l, v: unit normal, unit vector towards the light, unit vector to the eye.
Color phong(const PhongParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
