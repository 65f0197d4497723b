#pragma once
// The colour science a figure is judged by on a display: the sRGB transfer
// function (IEC 61966-2-1), Rec. 709 / sRGB relative luminance and CIE 1976
// lightness L*. Shading values are display values unless a case sets
// srgb_output (then they are linear light, encoded by surface.frag's
// encode_output, the GLSL twin of srgb_encode). The Rec. 709 weights applied
// to display values give luma, not luminance: SIG98 Fig. 6's constant
// luminance holds on a display only when it is solved and blended in linear
// light (see lighting/tone.h).
//
// Written here rather than taken from a library: five formulas of the
// standards, in double, where Little CMS (Debian's colour library) would
// adapt to D50 and return PCS Lab, not the D65-relative L* of the display.

#include <algorithm>
#include <cmath>

#include "lighting/vectors.h"

namespace gooch::lighting {

// ITU-R BT.709 (= sRGB primaries, D65) luminance of linear RGB.
inline constexpr double kRec709Red = 0.2126;
inline constexpr double kRec709Green = 0.7152;
inline constexpr double kRec709Blue = 0.0722;

// Linear light to the sRGB encoding, clamped to [0,1].
inline double srgb_encode(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

// An sRGB-encoded value as a display shows it, in linear light, clamped to [0,1].
inline double srgb_decode(double encoded) {
  const double v = std::clamp(encoded, 0.0, 1.0);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// Relative luminance Y of linear RGB (white = 1); of display values, luma.
inline double rec709_luminance(const Color& c) { return kRec709Red * c.x + kRec709Green * c.y + kRec709Blue * c.z; }

// CIE 1976 L* of relative luminance Y (white Yn = 1): 0 black, 100 white.
inline double cie_lightness(double y) {
  constexpr double delta = 6.0 / 29.0;
  const double f = y > delta * delta * delta ? std::cbrt(y) : y / (3.0 * delta * delta) + 4.0 / 29.0;
  return 116.0 * f - 16.0;
}

// L* of a display value (sRGB-encoded RGB) as an sRGB display shows it.
inline double display_lightness(const Color& display) {
  return cie_lightness(rec709_luminance(Color(srgb_decode(display.x), srgb_decode(display.y), srgb_decode(display.z))));
}

}  // namespace gooch::lighting
