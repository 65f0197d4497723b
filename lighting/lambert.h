#pragma once
// Lambert, SIG98 section 4.1, eq. 1: I = kd*ka + kd*max(0, l.n), clamped to
// [0,1] like every model (kd*(1+ka) exceeds 1 for bright kd).
// "Every normal facing away from the light gets one constant colour": the
// baseline the paper improves on. GLSL twin: lighting/lambert.glsl.

#include "lighting/field_range.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

struct LambertParams {
  // Defaults: a mid-grey object, ambient 0.1 (our choice; SIG98 gives no
  // value for eq. 1). Ranges: in visit().
  Color kd{0.75, 0.75, 0.75};
  double ka = 0.1;

  // Every field by name with its range: GLSL uniforms (lambert.kd,
  // lambert.ka), suite parameters (ranges enforced), the documentation's
  // table and content hashes all walk this one list (lighting/field_range.h).
  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
    field(f, "ka", ka, kUnitRange);
  }
};

// n, l: unit normal and unit vector towards the light (v unused).
Color lambert(const LambertParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
