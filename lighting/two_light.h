#pragma once
// The OpenGL approximation of the cool-to-warm model, SIG98 section 6
// (hardware) and Fig. 11: two directional lights, l with colour
// (k_warm - k_cool)/2 and -l with colour (k_cool - k_warm)/2 (negative
// colours are legal for GL lights), ambient (k_cool + k_warm)/2, a white
// surface. (k_w-k_c)/2*max(0,x) + (k_c-k_w)/2*max(0,-x) = (k_w-k_c)/2*x for
// every x, so per pixel this is exactly eq. 2/3 (lighting/gooch.h) without
// highlights; evaluated per vertex (Gouraud) it interpolates x across each
// triangle instead, which is the approximation's only, measurable, error.
// Highlights are off in the lights pass (the negative light would spoil
// them) and come from a second pass blended over it.
// GLSL twin: lighting/two_light.glsl.

#include "lighting/gooch.h"
#include "lighting/field_range.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

struct TwoLightParams {
  // The cool and warm ends are those of lighting/gooch.h, same defaults and
  // ranges. per_vertex: evaluate at the vertices (Gouraud), as the fixed
  // function pipeline the paper targeted did.
  Color kd{0.75, 0.75, 0.75};
  double b = kCoolWarmDefault.b;
  double y = kCoolWarmDefault.y;
  double alpha = kCoolWarmDefault.alpha;
  double beta = kCoolWarmDefault.beta;
  double ks = 1.0;
  double exponent = 30.0;
  bool per_vertex = false;

  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
    field(f, "b", b, kUnitRange);
    field(f, "y", y, kUnitRange);
    field(f, "alpha", alpha, kUnitRange);
    field(f, "beta", beta, kUnitRange);
    field(f, "ks", ks, kUnitRange);
    field(f, "exponent", exponent, kExponentRange);
    field(f, "per_vertex", per_vertex);
  }
};

GoochParams as_gooch(const TwoLightParams& p);

// First pass: ambient + the two opposite lights on a white surface.
Color two_light_lights(const TwoLightParams& p, const Vec3& n, const Vec3& l);
// Second pass: the highlight strength ks*h, blended as c + s*(1 - c).
double two_light_highlight(const TwoLightParams& p, const Vec3& n, const Vec3& l, const Vec3& v);
// Both passes, as the framebuffer holds them after the second.
Color two_light(const TwoLightParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
