// The full cool-to-warm model (SIG98 eq. 3, Fig. 7): the orientation
// pitfall, hand-derived values, the clamp of the ends, highlights, range.
#include "lighting/gooch.h"

#include <gtest/gtest.h>

#include <random>

#include "lighting/metal.h"
#include "lighting/two_light.h"
#include "tests/lighting/shading_cases.h"

namespace gooch::lighting {
namespace {

using namespace testing;

const GoochParams kParams{Color(0.6, 0.2, 0.4), 0.4, 0.3, 0.2, 0.6, 0.0, 30.0};

TEST(Gooch, ExactlyWarmAtLDotNOneAndCoolAtMinusOne) {
  const Color cool = Color(0.0, 0.0, 0.4) + 0.2 * kParams.kd;
  const Color warm = Color(0.3, 0.3, 0.0) + 0.6 * kParams.kd;
  EXPECT_TRUE(color_near(gooch_cool(kParams), cool, 1e-15));
  EXPECT_TRUE(color_near(gooch_warm(kParams), warm, 1e-15));
  EXPECT_TRUE(color_near(gooch(kParams, kLit, kLight, kSideView), warm, 0.0));
  EXPECT_TRUE(color_near(gooch(kParams, kUnlit, kLight, kSideView), cool, 0.0));
  EXPECT_TRUE(color_near(gooch(kParams, kTerminator, kLight, kSideView), 0.5 * (cool + warm), 1e-15));
}

TEST(Gooch, DefaultsAreTheCourseNotesTypicalValues) {
  // McReynolds and Blythe, SIGGRAPH 99 course notes, Gooch shading section:
  // k_cool = (0,0,.4) + .2 kd, k_warm = (.4,.4,0) + .6 kd.
  GoochParams p;
  p.kd = Color(0.5, 0.25, 1.0);
  EXPECT_TRUE(color_near(gooch_cool(p), Color(0.0, 0.0, 0.4) + 0.2 * p.kd, 1e-15));
  EXPECT_TRUE(color_near(gooch_warm(p), Color(0.4, 0.4, 0.0) + 0.6 * p.kd, 1e-15));
  // Every cool-to-warm model starts from the same ends.
  const TwoLightParams t;
  const MetalParams m;
  EXPECT_EQ(t.alpha, p.alpha);
  EXPECT_EQ(t.beta, p.beta);
  EXPECT_EQ(m.alpha, p.alpha);
  EXPECT_EQ(m.beta, p.beta);
  EXPECT_EQ(cool_warm_presets().front().name, "mcreynolds-blythe");
  ASSERT_NE(find_cool_warm_preset("qt3d"), nullptr);
  EXPECT_EQ(find_cool_warm_preset("qt3d")->alpha, 0.25);
  EXPECT_EQ(find_cool_warm_preset("nope"), nullptr);
}

TEST(Gooch, HighlightBlendsTowardsWhite) {
  GoochParams p = kParams;
  p.ks = 0.5;
  p.exponent = 8.0;
  const double t = 0.5 * (1.0 + kHalfX);
  const Color base = t * gooch_warm(p) + (1.0 - t) * gooch_cool(p);
  EXPECT_TRUE(color_near(gooch(p, kHalfNormal, kLight, kMirrorView), base + 0.5 * (Color(1.0) - base), 1e-12));
  EXPECT_TRUE(color_near(gooch(p, kHalfNormal, kLight, kHalfView), base + (0.5 / 16.0) * (Color(1.0) - base), 1e-12));
}

TEST(Gooch, AdditiveHighlightIsAddedWhereLitThenClamped) {
  GoochParams p = kParams;
  p.ks = 0.5;
  p.exponent = 8.0;
  const double t = 0.5 * (1.0 + kHalfX);
  const Color base = t * gooch_warm(p) + (1.0 - t) * gooch_cool(p);
  GoochParams additive = p;
  additive.highlight = highlight_additive;
  EXPECT_TRUE(color_near(gooch(additive, kHalfNormal, kLight, kHalfView), base + Color(0.5 / 16.0), 1e-12));
  // At the mirror direction the sum leaves [0,1] in red; the model clamps it.
  const Color full = base + Color(0.5);
  ASSERT_GT(full.x, 1.0);
  EXPECT_TRUE(color_near(gooch(additive, kHalfNormal, kLight, kMirrorView), clamp_display(full), 1e-12));
  GoochParams white = p;
  white.highlight = highlight_white_blend;
  EXPECT_EQ(gooch(white, kHalfNormal, kLight, kMirrorView), gooch(p, kHalfNormal, kLight, kMirrorView));
}

TEST(Gooch, OnlyTheGatedAdditiveHighlightVanishesFacingAwayFromTheLight) {
  // n.l < 0 with the view along the mirror of l: r.v = 1, a full highlight
  // for every variant but the gated one.
  const Vec3 n(0.0, 0.0, 1.0);
  const Vec3 l = glm::normalize(Vec3(1.0, 0.0, -0.2));
  const Vec3 r = 2.0 * glm::dot(n, l) * n - l;
  const Vec3 v = glm::normalize(r);
  ASSERT_LT(glm::dot(n, l), 0.0);
  GoochParams p = kParams;
  p.ks = 0.25;
  const double t = 0.5 * (1.0 + glm::dot(n, l));
  const Color base = t * gooch_warm(p) + (1.0 - t) * gooch_cool(p);
  p.highlight = highlight_additive;
  EXPECT_TRUE(color_near(gooch(p, n, l, v), base, 1e-12));
  p.highlight = highlight_additive_ungated;
  EXPECT_TRUE(color_near(gooch(p, n, l, v), clamp_display(base + Color(0.25)), 1e-12));
  p.highlight = highlight_white_blend;
  EXPECT_TRUE(color_near(gooch(p, n, l, v), base + 0.25 * (Color(1.0) - base), 1e-12));
}

TEST(Gooch, EndsOutsideTheUnitRangeAreClamped) {
  // b + alpha*kd = 0.9 + 0.5 = 1.4 > 1 in blue; y + beta*kd = 0.8 + 0.5 in red/green.
  const GoochParams p{Color(1.0), 0.9, 0.8, 0.5, 0.5, 0.0, 30.0};
  EXPECT_TRUE(color_near(gooch(p, kUnlit, kLight, kSideView), Color(0.5, 0.5, 1.0), 1e-15));
  EXPECT_TRUE(color_near(gooch(p, kLit, kLight, kSideView), Color(1.0, 1.0, 0.5), 1e-15));
}

TEST(Gooch, StaysInDisplayRangeOverDocumentedParameters) {
  std::mt19937 rng(7);
  const auto unit = [&] { return double(rng()) / 4294967296.0; };
  const auto dirs = sphere_directions(40);
  for (int trial = 0; trial < 50; ++trial) {
    const GoochParams p{Color(unit(), unit(), unit()), unit(), unit(), unit(), unit(), unit(), 1e4 * unit()};
    for (const Vec3& n : dirs) EXPECT_TRUE(in_display_range(gooch(p, n, dirs[size_t(trial) % dirs.size()], n)));
  }
}

}  // namespace
}  // namespace gooch::lighting
