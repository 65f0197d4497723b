#pragma once
// Scaled object colour, SIG98 section 4.2: eq. 2 with k_cool = black and
// k_warm = kd, I = t*kd with t = (1 + l.n)/2, so the whole range of normals
// is used (black only at l.n = -1). GLSL twin: lighting/scaled_color.glsl.

#include "lighting/field_range.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

struct ScaledColorParams {
  // Default (our choice): the same mid grey as lambert. Range: in visit().
  Color kd{0.75, 0.75, 0.75};

  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
  }
};

Color scaled_color(const ScaledColorParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
