#pragma once
// The full cool-to-warm model, SIG98 section 4.2, eq. 3 and Fig. 7:
// k_cool = (0,0,b) + alpha*kd, k_warm = (y,y,0) + beta*kd,
// I = t*k_warm + (1-t)*k_cool with t = (1 + l.n)/2 (warm on the lit side,
// see lighting/tone.h), plus optional white Phong highlights, blended
// towards white by default or added as engines add them (`highlight`,
// lighting/highlight.h). GLSL twin: lighting/gooch.glsl.
//
// Clamping: k_cool and k_warm are each clamped to [0,1] before the blend.
// Eq. 3 can leave [0,1] (b + alpha*kd > 1), and the paper's OpenGL
// approximation (lighting/two_light.h) is exact only for k_cool, k_warm in
// [0,1]; clamping the ends keeps the two identical for every parameter and
// keeps the blend a display value, at the price of flattening hue at the
// clamped end.

#include <span>
#include <string_view>

#include "lighting/field_range.h"
#include "lighting/highlight.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

// The four numbers that fix eq. 3's ends apart from kd, with a name a suite
// can give (`lighting = { model = "gooch", preset = "qt3d" }`) and where they
// come from. SIG98 does not print the values behind Fig. 7.
struct CoolWarmPreset {
  std::string_view name;
  double b, y, alpha, beta;
  std::string_view source;
};

// The defaults of every cool-to-warm model here (gooch, two_light, metal's
// shift): the "typical values" k_cool = (0,0,0.4) + 0.2 kd and
// k_warm = (0.4,0.4,0) + 0.6 kd of McReynolds and Blythe, "Advanced Graphics
// Programming Techniques Using OpenGL", SIGGRAPH 99 course notes, the Gooch
// shading section, written with the paper's authors' method in hand.
inline constexpr CoolWarmPreset kCoolWarmDefault{
    "mcreynolds-blythe", 0.4, 0.4, 0.2, 0.6,
    "McReynolds and Blythe, SIGGRAPH 99 course notes \"Advanced Graphics Programming Techniques Using OpenGL\", "
    "Gooch shading section"};
// Qt3D's QGoochMaterial defaults (alpha 0.25, beta 0.5), kept as a named preset.
inline constexpr CoolWarmPreset kCoolWarmQt3d{"qt3d", 0.4, 0.4, 0.25, 0.5, "Qt3D QGoochMaterial defaults"};

// Every named preset, the default first.
std::span<const CoolWarmPreset> cool_warm_presets();
// The preset of that name, or nullptr.
const CoolWarmPreset* find_cool_warm_preset(std::string_view name);

struct GoochParams {
  // Defaults: b, y, alpha, beta from kCoolWarmDefault (McReynolds and
  // Blythe, above); ks = 1, exponent 30 our choice (SIG98 gives no exponent).
  // Ranges: in visit() (the one place; the suite reader enforces them);
  // ks = 0 turns highlights off; highlight picks how the highlight meets
  // the tone (default SIG98's white blend).
  Color kd{0.75, 0.75, 0.75};
  double b = kCoolWarmDefault.b;
  double y = kCoolWarmDefault.y;
  double alpha = kCoolWarmDefault.alpha;
  double beta = kCoolWarmDefault.beta;
  double ks = 1.0;
  double exponent = 30.0;
  int highlight = highlight_white_blend;  // a HighlightBlend (lighting/highlight.h)

  template <typename F>
  void visit(F&& f) {
    field(f, "kd", kd, kUnitRange);
    field(f, "b", b, kUnitRange);
    field(f, "y", y, kUnitRange);
    field(f, "alpha", alpha, kUnitRange);
    field(f, "beta", beta, kUnitRange);
    field(f, "ks", ks, kUnitRange);
    field(f, "exponent", exponent, kExponentRange);
    field(f, "highlight", highlight, kHighlightBlendRange);
  }
};

// The blend's ends, clamped to [0,1] (see the file comment).
Color gooch_cool(const GoochParams& p);
Color gooch_warm(const GoochParams& p);

Color gooch(const GoochParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
