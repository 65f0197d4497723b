// Anisotropic metal (SIG98 section 5, Fig. 10; ITI's table): the tables
// from their formulas, the white stripe, stripe count, periodicity, poles,
// seeds, colour terms.
#include "lighting/metal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <thread>

#include "harness/core/error.h"
#include "lighting/gooch.h"
#include "tests/lighting/shading_cases.h"
#include "tests/support/field_perturbation.h"

namespace gooch::lighting {
namespace {

using namespace testing;

constexpr double kPi = std::numbers::pi;

// A unit direction at angle phi around the frame's axis, perpendicular to it.
Vec3 around(const MetalFrame& f, double phi) { return std::cos(phi) * f.b1 + std::sin(phi) * f.b2; }

double stripe_centre(int i, int count) { return 2.0 * kPi * (i + 0.5) / count; }

MetalParams plain() {
  MetalParams p;
  p.ks = 0.0;
  return p;
}

TEST(Metal, Sig98TableIsStripeMinPlusRangeTimesRawMt19937) {
  MetalParams p = plain();
  p.stripe_min = 0.1;
  p.stripe_max = 0.5;
  const auto table = metal_stripe_table(p);
  ASSERT_EQ(table.size(), 20u);
  std::mt19937 engine(1998);
  for (double e : table) {
    EXPECT_DOUBLE_EQ(e, 0.1 + 0.4 * (double(engine()) / 4294967296.0));
    EXPECT_GE(e, 0.1);
    EXPECT_LE(e, 0.5);
  }
}

TEST(Metal, ItiTableIsFilteredClampedAndPeriodic) {
  MetalParams p = plain();
  p.variant = metal_iti;
  p.stripe_count = 16;
  const auto table = metal_stripe_table(p);
  ASSERT_EQ(table.size(), 16u);
  std::mt19937 engine(1998);
  std::vector<double> raw(16);
  for (double& r : raw) r = -0.1 + 1.4 * (double(engine()) / 4294967296.0);
  for (size_t i = 0; i < 16; ++i) {
    const double f = (raw[(i + 15) % 16] + 5.0 * raw[i] + raw[(i + 1) % 16]) / 7.0;
    EXPECT_DOUBLE_EQ(table[i], std::clamp(f, 0.0, 1.0)) << i;
  }
}

TEST(Metal, SameSeedSameStripesOtherSeedOthers) {
  MetalParams a = plain(), b = plain();
  EXPECT_EQ(metal_stripe_table(a), metal_stripe_table(b));
  b.seed = 1999;
  EXPECT_NE(metal_stripe_table(a), metal_stripe_table(b));
  const Vec3 n = glm::normalize(Vec3(0.3, 0.2, 0.9));
  EXPECT_EQ(metal(a, n, kLight, n), metal(plain(), n, kLight, n));
}

// The CPU twin keeps each thread's last stripe table; its key is every field
// of the parameters. After shading with the defaults, shading with any one
// field changed gives what a thread with an empty cache gives.
TEST(Metal, TheStripeTableCacheFollowsEveryField) {
  const MetalParams base;
  const Vec3 n = glm::normalize(Vec3(0.8, 0.1, 0.5)), l = glm::normalize(Vec3(0.3, 0.4, 1.0)), v(0.0, 0.0, 1.0);
  const auto shade_or_error = [&](const MetalParams& p) -> std::optional<Color> {
    try {
      return metal(p, n, l, v);
    } catch (const Error&) {
      return std::nullopt;  // a changed field the table rejects (variant 2): it must be rejected alike
    }
  };
  int fields = 0;
  gooch::testing::for_each_field_change<MetalParams>(base, [&](const MetalParams& changed, const std::string& path) {
    metal(base, n, l, v);  // the cache now holds the defaults' table
    const std::optional<Color> cached = shade_or_error(changed);
    std::optional<Color> fresh;
    std::thread([&] { fresh = shade_or_error(changed); }).join();  // a new thread: an empty cache
    EXPECT_EQ(cached, fresh) << path;
    ++fields;
  });
  EXPECT_EQ(fields, 18);  // one change a field of visit() (axis and kd: their x)
}

TEST(Metal, TheStripeNearestTheLightIsWhite) {
  const MetalParams p = plain();
  const MetalFrame f = metal_frame(p.axis);
  for (int k = 0; k < p.stripe_count; ++k) {
    const Vec3 l = around(f, stripe_centre(k, p.stripe_count) + 0.9 * kPi / p.stripe_count);  // just short of halfway
    EXPECT_EQ(metal_white_stripe(p, f, l), k);
    const Vec3 n = around(f, stripe_centre(k, p.stripe_count));
    EXPECT_NEAR(metal_intensity(p, metal_stripe_table(p), n, l), 1.0, 1e-12);
  }
  MetalParams off = p;
  off.white_stripe = false;
  EXPECT_EQ(metal_white_stripe(off, f, kLight), -1);
}

TEST(Metal, HasTheStatedNumberOfStripesInterpolatedLinearly) {
  for (int count : {1, 7, 20, 64}) {
    MetalParams p = plain();
    p.stripe_count = count;
    p.white_stripe = false;
    const auto table = metal_stripe_table(p);
    ASSERT_EQ(int(table.size()), count);
    const MetalFrame f = metal_frame(p.axis);
    for (int i = 0; i < count; ++i) {
      const double c = stripe_centre(i, count);
      EXPECT_NEAR(metal_intensity(p, table, around(f, c), kLight), table[size_t(i)], 1e-12);
      const double mid = metal_intensity(p, table, around(f, c + kPi / count), kLight);
      EXPECT_NEAR(mid, 0.5 * (table[size_t(i)] + table[size_t((i + 1) % count)]), 1e-12);
    }
  }
}

TEST(Metal, IsPeriodicAroundTheAxis) {
  const MetalParams p = plain();
  const MetalFrame f = metal_frame(p.axis);
  const Vec3 l = around(f, 1.0);
  for (double phi = -3.0; phi < 3.0; phi += 0.37) {
    EXPECT_TRUE(color_near(metal(p, around(f, phi), l, kLight), metal(p, around(f, phi + 2.0 * kPi), l, kLight), 1e-12));
  }
  // Continuous across the atan2 seam at +-pi.
  const Color below = metal(p, around(f, kPi - 1e-9), l, kLight), above = metal(p, around(f, -kPi + 1e-9), l, kLight);
  EXPECT_TRUE(color_near(below, above, 1e-7));
}

TEST(Metal, ItiVariantIsMirroredAboutB1) {
  MetalParams p = plain();
  p.variant = metal_iti;
  const MetalFrame f = metal_frame(p.axis);
  for (double phi = 0.1; phi < 3.1; phi += 0.3) {
    EXPECT_TRUE(color_near(metal(p, around(f, phi), kLight, kLight), metal(p, around(f, -phi), kLight, kLight), 1e-12));
  }
}

TEST(Metal, PolesGiveNoNaN) {
  const MetalParams p;
  for (const Vec3& n : {p.axis, -p.axis, Vec3(0.0, 1.0, 1e-9)}) {
    const Color c = metal(p, glm::normalize(n), kLight, kLight);
    EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
    EXPECT_TRUE(in_display_range(c));
  }
  MetalParams zero_axis = p;
  zero_axis.axis = Vec3(0.0);
  EXPECT_TRUE(in_display_range(metal(zero_axis, kLit, kLight, kLight)));
}

TEST(Metal, ColourIsIntensityTimesKdAndTheShiftIsEq3) {
  MetalParams p = plain();
  p.white_stripe = false;
  p.kd = Color(0.9, 0.8, 0.7);
  const MetalFrame f = metal_frame(p.axis);
  const double intensity = metal_stripe_table(p)[3];
  const Vec3 n = around(f, stripe_centre(3, p.stripe_count));
  // Lights giving l.n = 1, 0, -1 at this normal.
  const Vec3 lights[3] = {n, p.axis, -n};
  const double ts[3] = {1.0, 0.5, 0.0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(color_near(metal(p, n, lights[i], n), intensity * p.kd, 1e-12));
    MetalParams shifted = p;
    shifted.cool_warm_shift = 1.0;
    const GoochParams g{intensity * p.kd, p.b, p.y, p.alpha, p.beta, 0.0, 0.0};
    EXPECT_TRUE(color_near(metal(shifted, n, lights[i], n),
                           ts[i] * gooch_warm(g) + (1.0 - ts[i]) * gooch_cool(g), 1e-12));
  }
  // Highlight: with r = v, h = 1 and the colour moves by ks towards white.
  MetalParams lit = p;
  lit.ks = 0.3;
  const Color base = intensity * p.kd;
  EXPECT_TRUE(color_near(metal(lit, n, n, n), base + 0.3 * (Color(1.0) - base), 1e-12));
}

TEST(Metal, RejectsStripeCountsOutsideTheUniformArray) {
  for (int count : {0, kMaxMetalStripes + 1}) {
    MetalParams p;
    p.stripe_count = count;
    try {
      metal_stripe_table(p);
      ADD_FAILURE() << "stripe_count " << count << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input);
      EXPECT_NE(std::string(e.what()).find("metal.stripe_count"), std::string::npos);
    }
  }
}

TEST(Metal, StaysInDisplayRange) {
  for (int variant : {0, 1}) {
    MetalParams p;
    p.variant = variant;
    p.cool_warm_shift = 0.5;
    p.ks = 1.0;
    p.kd = Color(1.0);
    const auto dirs = sphere_directions(100);
    for (const Vec3& n : dirs) {
      for (size_t i = 0; i < dirs.size(); i += 9) EXPECT_TRUE(in_display_range(metal(p, n, dirs[i], n)));
    }
  }
}

}  // namespace
}  // namespace gooch::lighting
