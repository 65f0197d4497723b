#pragma once
// Phong metal, SIG98 section 5 and Fig. 10: the comparison partner of the
// anisotropic metal model, "Phong-shaded metal": the Phong formula of
// lighting/phong.h with metal-like parameters (dim diffuse, strong broad
// specular). GLSL twin: lighting/phong_metal.glsl.

#include "lighting/field_range.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

struct PhongMetalParams {
  // Defaults (our choice; SIG98 gives no values): a dark grey diffuse
  // kd = 0.35 with ambient 0.2, specular 0.8 with a broad exponent 12, so
  // the highlight spreads like the sheen of brushed metal.
  // Ranges: in visit().
  Color kd{0.35, 0.35, 0.35};
  double ka = 0.2;
  double ks = 0.8;
  double exponent = 12.0;

  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
    field(f, "ka", ka, kUnitRange);
    field(f, "ks", ks, kUnitRange);
    field(f, "exponent", exponent, kExponentRange);
  }
};

Color phong_metal(const PhongMetalParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
