#pragma once
// Anisotropic metal, SIG98 section 5 and Fig. 10, with the table variant of
// ITI section 4 (metal shading). GLSL twin: lighting/metal.glsl.
//
// SIG98: about twenty stripes of random intensity in [0, 0.5] laid so the
// streaks run along the milling axis; the stripe closest to the light
// direction is white; colours are linearly interpolated between stripe
// centres; optionally a cool-to-warm shift. ITI: a 1D table of b + r*a
// (b = -0.1, a = 1.4, r random in [0,1]), each entry filtered with its
// neighbours (weights 1-5-1), clamped to [0,1], periodic, indexed by the
// normal's dot product with an axis orthogonal to the milling direction
// remapped to [0,1]; Phong highlights (coefficient ~0.3, power 30-50).
//
// Stripe coordinate (neither paper gives one for a mesh without a
// parameterisation): the angle phi of the normal around the milling axis a,
// phi = atan2(n.b2, n.b1) with (b1, b2, a) an orthonormal frame chosen from
// a alone. Stripe i is centred at phi = 2*pi*(i + 0.5)/N. Streaks then run
// along a on any surface of revolution about a. At the poles (n parallel to
// a, |n - (n.a)a| < 1e-6) phi is undefined; we take phi = 0 there, so no NaN
// and the stripes meet in a point, as on a milled cylinder's end.
// ITI variant: ITI's acos(n.b1)/pi would be the index; we use |phi|/pi,
// which equals it for normals orthogonal to a (ITI's cylinder case, where
// the cosine remap makes bands even) and, unlike acos at +-1, is well
// conditioned, so float GLSL and the double reference agree. The white
// stripe is SIG98's only (ITI uses highlights instead).
//
// Colour: intensity I times kd; the cool-to-warm shift mixes in eq. 3
// (lighting/gooch.h) with I*kd as the object colour:
// c = mix(I*kd, t*k_warm + (1-t)*k_cool, cool_warm_shift). Then the white
// highlight of lighting/highlight.h with strength ks*h.
//
// The stripe table is drawn once on the CPU (metal_stripe_table) from raw
// std::mt19937 outputs through unit_random (harness/core/portable_random.h:
// the engine's sequence is fixed by the C++ standard;
// std::uniform_real_distribution is not portable across standard libraries),
// and sent to GLSL as the uniform float array metal_stripes[].

#include <string>
#include <array>
#include <string_view>
#include <vector>

#include "lighting/field_range.h"
#include "lighting/highlight.h"
#include "lighting/gooch.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

inline constexpr int kMaxMetalStripes = 64;  // = the GLSL array size in metal.glsl
// Each component of the milling axis (any length works; see MetalParams).
inline constexpr FieldRange kMetalAxisRange{-1e3, 1e3};
inline constexpr double kMinMetalAxisLength = 1e-3;

enum MetalVariant : int {
  metal_sig98 = 0,  // random stripes in [stripe_min, stripe_max], the one nearest the light white
  metal_iti = 1,    // ITI's filtered table b + r*a
};

struct MetalParams {
  // Defaults: twenty stripes in [0, 0.5] (SIG98), ITI's b = -0.1, a = 1.4,
  // ks = 0.3 and exponent 40 (ITI: "about 0.3", "30-50"); seed 1998, a
  // y-up milling axis, white tint and no cool-to-warm shift are our choice;
  // the shift's b, y, alpha, beta are lighting/gooch.h's defaults (kCoolWarmDefault).
  // Ranges: in visit(), and (cross_field_error) stripe_min <= stripe_max;
  // the axis either zero (meaning y) or at least 1e-3 long, since a shorter
  // one underflows float's squared length in the GLSL twin, which would then
  // fall back on y where the double reference does not.
  int variant = metal_sig98;
  Vec3 axis{0.0, 1.0, 0.0};
  int stripe_count = 20;
  int seed = 1998;
  double stripe_min = 0.0;
  double stripe_max = 0.5;
  bool white_stripe = true;
  double iti_bias = -0.1;
  double iti_scale = 1.4;
  Color kd{1.0, 1.0, 1.0};
  double cool_warm_shift = 0.0;
  double b = kCoolWarmDefault.b;
  double y = kCoolWarmDefault.y;
  double alpha = kCoolWarmDefault.alpha;
  double beta = kCoolWarmDefault.beta;
  double ks = 0.3;
  double exponent = 40.0;
  int highlight = highlight_white_blend;  // a HighlightBlend (lighting/highlight.h)

  template <typename F>
  void visit(F&& f) {
    field(f, "variant", variant, {0, 1});
    field(f, "axis", axis, kMetalAxisRange);
    field(f, "stripe_count", stripe_count, {1, kMaxMetalStripes});
    field(f, "seed", seed, {0, 2147483647});
    field(f, "stripe_min", stripe_min, kUnitRange);
    field(f, "stripe_max", stripe_max, kUnitRange);
    field(f, "white_stripe", white_stripe);
    field(f, "iti_bias", iti_bias, {-1.0, 1.0});
    field(f, "iti_scale", iti_scale, {0.0, 2.0});
    field(f, "kd", kd, kUnitRange);
    field(f, "cool_warm_shift", cool_warm_shift, kUnitRange);
    field(f, "b", b, kUnitRange);
    field(f, "y", y, kUnitRange);
    field(f, "alpha", alpha, kUnitRange);
    field(f, "beta", beta, kUnitRange);
    field(f, "ks", ks, kUnitRange);
    field(f, "exponent", exponent, kExponentRange);
    field(f, "highlight", highlight, kHighlightBlendRange);
  }

  // What the per-field ranges cannot say: the rule, and the first way the
  // fields break it (empty when they agree).
  static constexpr const char* cross_field_rule = "stripe_min <= stripe_max; axis zero (meaning y) or at least 1e-3 long";
  std::string cross_field_error() const;

  // Every field (the CPU twin's cache of the stripe table keys on the whole
  // struct, so no field can be left out of the key).
  bool operator==(const MetalParams&) const = default;

  // The fields the GLSL twin does not read: the stripe table is drawn from
  // them on the CPU (metal_stripe_table) and sent as metal_stripes[] instead.
  // They are not set as uniforms; every other field must be an active one
  // (render::require_model_uniforms).
  static constexpr std::array<std::string_view, 5> cpu_only_fields{"seed", "stripe_min", "stripe_max", "iti_bias",
                                                                   "iti_scale"};
};

// The stripe_count table entries in [0,1], before the white stripe.
// Throws gooch::Error(ExitCode::input) for a stripe_count outside 1..64 or
// an unknown variant.
std::vector<double> metal_stripe_table(const MetalParams& p);

struct MetalFrame {
  Vec3 axis, b1, b2;  // orthonormal, b1 x b2 = axis
};
MetalFrame metal_frame(const Vec3& axis);

// Angle of d around the frame's axis in (-pi, pi]; 0 at the poles.
double metal_angle(const MetalFrame& frame, const Vec3& d);
// Continuous stripe position of normal n in [0, N]: stripe i's centre at i.
double metal_stripe_position(const MetalParams& p, const MetalFrame& frame, const Vec3& n);
// The stripe SIG98 sets white (nearest the light's angle), or -1 if none.
int metal_white_stripe(const MetalParams& p, const MetalFrame& frame, const Vec3& l);
// The interpolated stripe intensity I in [0,1] at normal n, given the table.
double metal_intensity(const MetalParams& p, const std::vector<double>& table, const Vec3& n, const Vec3& l);

Color metal(const MetalParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
