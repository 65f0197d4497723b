#pragma once
// Blue-to-yellow tone, SIG98 section 4.2 (eq. 2 with k_cool = (0,0,b),
// k_warm = (y,y,0)) and Fig. 6, "constant luminance, changing hue":
// I = t*k_warm + (1-t)*k_cool with t = (1 + l.n)/2. Warm is on the lit side
// (t = 1 at l.n = 1): the printed eq. 2 read literally puts cool there, but
// the paper's own OpenGL approximation gives k_warm at l.n = 1.
// GLSL twin: lighting/tone.glsl.

#include <string>

#include "lighting/colour.h"
#include "lighting/field_range.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

// Rec. 709 luminance of blue (0,0,1) and of yellow (1,1,0) = 0.2126 + 0.7152:
// (0,0,b) and (y,y,0) have equal luminance when 0.0722*b = 0.9278*y. These
// are the definition of luminance (ITU-R BT.709, lighting/colour.h), not
// model constants.
//
// Luminance is linear in linear-light RGB, so the balance holds for the whole
// blend only where the shading values are linear light: with srgb_output
// (shade linearly, encode for the display) CIE L* on an sRGB display is the
// same for every normal, which is what Fig. 6's caption promises. Applied to
// display values (no srgb_output, as the paper shades) the same weights keep
// luma constant, not luminance: on the tone sphere L* then runs from about 5
// (lit) to 28 (unlit). Both are in the paper suite (sphere-tone-linear,
// sphere-tone) and tests/lighting/tone_test.cpp pins both properties.
inline constexpr double kRec709BlueLuminance = kRec709Blue;
inline constexpr double kRec709YellowLuminance = kRec709Red + kRec709Green;

enum ToneLuminance : int {
  tone_as_given = 0,     // b and y as given
  tone_y_from_b = 1,     // y = b*0.0722/0.9278 (y <= 0.0778)
  tone_b_from_y = 2,     // b = y*0.9278/0.0722 (needs y <= 0.0778 for b <= 1)
};

struct ToneParams {
  // Defaults: b = y = 0.4, the values most often quoted for SIG98
  // (unconfirmed, see docs); the paper gives none. constant_luminance is a
  // ToneLuminance value. Ranges: in visit(), and with tone_b_from_y
  // y <= 0.0722/0.9278 (cross_field_error), so that b stays <= 1.
  double b = 0.4;
  double y = 0.4;
  int constant_luminance = tone_as_given;

  template <typename F>
  void visit(F&& f) {
    field(f, "b", b, kUnitRange);
    field(f, "y", y, kUnitRange);
    field(f, "constant_luminance", constant_luminance, {0, 2});
  }

  // What the per-field ranges cannot say: the rule, and the first way the
  // fields break it (empty when they agree).
  static constexpr const char* cross_field_rule = "with constant_luminance = 2, y <= 0.0722/0.9278 (so that b <= 1)";
  std::string cross_field_error() const;
};

// The (b, y) pair the shading uses, after the constant-luminance option.
struct ToneEnds {
  double b, y;
};
ToneEnds tone_ends(const ToneParams& p);

Color tone(const ToneParams& p, const Vec3& n, const Vec3& l, const Vec3& v);

}  // namespace gooch::lighting
