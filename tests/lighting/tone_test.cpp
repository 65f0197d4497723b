// Blue-to-yellow tone (SIG98 eq. 2, Fig. 6): orientation, values, constant
// luminance.
#include "lighting/tone.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lighting/colour.h"
#include "tests/lighting/shading_cases.h"

namespace gooch::lighting {
namespace {

using namespace testing;

double luminance(const Color& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// What an 8-bit PNG stores of a display value: round(255 v) / 255.
Color quantized(const Color& display) {
  const auto q = [](double v) { return std::round(std::clamp(v, 0.0, 1.0) * 255.0) / 255.0; };
  return {q(display.x), q(display.y), q(display.z)};
}

// The range of CIE L* over every normal, as an sRGB display shows the
// 8-bit image of the tone: `linear` shades in linear light and encodes
// (srgb_output), otherwise the shading values are the display values.
struct Range {
  double lo = 1e9, hi = -1e9;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};
Range lightness_over_normals(const ToneParams& p, bool linear) {
  Range r;
  for (const Vec3& n : sphere_directions(2000)) {
    const Color c = tone(p, n, kLight, kSideView);
    const Color display = linear ? Color(srgb_encode(c.x), srgb_encode(c.y), srgb_encode(c.z)) : c;
    r.add(display_lightness(quantized(display)));
  }
  return r;
}

TEST(Tone, WarmOnTheLitSideCoolOnTheUnlitSide) {
  const ToneParams p{0.8, 0.6, tone_as_given};
  EXPECT_TRUE(color_near(tone(p, kLit, kLight, kSideView), Color(0.6, 0.6, 0.0), 1e-12));
  EXPECT_TRUE(color_near(tone(p, kUnlit, kLight, kSideView), Color(0.0, 0.0, 0.8), 1e-12));
  // t = 1/2 at the terminator.
  EXPECT_TRUE(color_near(tone(p, kTerminator, kLight, kSideView), Color(0.3, 0.3, 0.4), 1e-12));
  const double t = 0.5 * (1.0 + kHalfX);
  EXPECT_TRUE(color_near(tone(p, kHalfNormal, kLight, kMirrorView), Color(0.6 * t, 0.6 * t, 0.8 * (1.0 - t)), 1e-12));
}

TEST(Tone, ConstantLuminanceEndsSatisfyTheRec709Balance) {
  const ToneEnds from_b = tone_ends({0.9, 0.5, tone_y_from_b});
  EXPECT_DOUBLE_EQ(from_b.b, 0.9);
  EXPECT_NEAR(0.0722 * from_b.b, 0.9278 * from_b.y, 1e-15);
  const ToneEnds from_y = tone_ends({0.5, 0.07, tone_b_from_y});
  EXPECT_DOUBLE_EQ(from_y.y, 0.07);
  EXPECT_NEAR(0.0722 * from_y.b, 0.9278 * from_y.y, 1e-15);
}

TEST(Tone, ConstantLuminanceGivesTheSameLuminanceForEveryNormal) {
  for (const ToneParams& p : {ToneParams{0.9, 0.0, tone_y_from_b}, ToneParams{0.0, 0.05, tone_b_from_y}}) {
    const double expected = luminance(tone(p, kLit, kLight, kSideView));
    EXPECT_GT(expected, 0.0);
    for (const Vec3& n : sphere_directions(500)) {
      EXPECT_NEAR(luminance(tone(p, n, kLight, kSideView)), expected, 1e-12);
    }
  }
}

TEST(Tone, WithoutTheOptionLuminanceChanges) {
  const ToneParams p{0.4, 0.4, tone_as_given};
  EXPECT_GT(luminance(tone(p, kLit, kLight, kSideView)) - luminance(tone(p, kUnlit, kLight, kSideView)), 0.3);
}

// SIG98 Fig. 6 on a display. The figure's tone in linear light (the paper
// suite's sphere-tone-linear: b = 1, y from b, srgb_output): luminance is the
// same for every normal, so after encoding, 8-bit rounding and decoding as an
// sRGB display does, L* stays within 2 (the bound; rounding alone
// moves it by under 0.5 here, measured).
TEST(Tone, InLinearLightLightnessOnAnSrgbDisplayIsFlat) {
  const ToneParams p{1.0, 0.0, tone_y_from_b};
  const Range r = lightness_over_normals(p, true);
  EXPECT_LE(r.hi - r.lo, 2.0) << "L* " << r.lo << " to " << r.hi;
  std::printf("linear-light tone: L* %.3f to %.3f\n", r.lo, r.hi);
  // One lightness: that of blue (0,0,1), Y = 0.0722, L* = 32.3.
  EXPECT_NEAR(0.5 * (r.lo + r.hi), cie_lightness(kRec709Blue), 1.0);
}

// The paper's way, in display values (sphere-tone: y = 0.07, b from y, no
// srgb_output): luma of the display values is constant to rounding, but on
// an sRGB display the unlit side is far lighter than the lit side.
TEST(Tone, InDisplayValuesLumaIsFlatButLightnessIsARamp) {
  const ToneParams p{0.0, 0.07, tone_b_from_y};
  const double luma = kRec709YellowLuminance * 0.07;
  for (const Vec3& n : sphere_directions(500)) {
    EXPECT_NEAR(rec709_luminance(tone(p, n, kLight, kSideView)), luma, 1e-12);
    // An 8-bit image moves each channel by at most half a step, and the weights sum to 1.
    EXPECT_NEAR(rec709_luminance(quantized(tone(p, n, kLight, kSideView))), luma, 0.5 / 255.0 + 1e-12);
  }
  const Range r = lightness_over_normals(p, false);
  // The ends, as a display shows them: yellow (0.07, 0.07, 0) and blue (0, 0, 0.8995).
  EXPECT_NEAR(r.lo, display_lightness(quantized(Color(0.07, 0.07, 0.0))), 0.5);
  EXPECT_NEAR(r.hi, display_lightness(quantized(Color(0.0, 0.0, 0.07 * kRec709YellowLuminance / kRec709Blue))), 0.5);
  EXPECT_GT(r.hi - r.lo, 2.0) << "L* " << r.lo << " to " << r.hi;
  std::printf("display-value tone: L* %.3f to %.3f\n", r.lo, r.hi);
}

TEST(Colour, TransferFunctionAndLightnessAtTheirKnownPoints) {
  // The standard's two segments meet at 0.04045 / 0.0031308 to 3e-8, not exactly.
  for (double v : {0.0, 0.002, 0.04045, 0.2, 0.5, 1.0}) EXPECT_NEAR(srgb_encode(srgb_decode(v)), v, 1e-7);
  EXPECT_NEAR(srgb_decode(0.5), 0.21404, 1e-5);  // IEC 61966-2-1 at mid-grey
  EXPECT_DOUBLE_EQ(cie_lightness(1.0), 100.0);
  EXPECT_DOUBLE_EQ(cie_lightness(0.0), 0.0);
  EXPECT_NEAR(cie_lightness(0.18), 49.496, 1e-3);  // 18% grey
  // Continuous at the linear segment's end, (6/29)^3.
  const double knee = std::pow(6.0 / 29.0, 3.0);
  EXPECT_NEAR(cie_lightness(knee * (1 - 1e-9)), cie_lightness(knee * (1 + 1e-9)), 1e-6);
  EXPECT_DOUBLE_EQ(rec709_luminance(Color(1.0)), 1.0);
}

}  // namespace
}  // namespace gooch::lighting
