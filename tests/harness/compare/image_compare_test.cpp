// Tests of harness/compare/image_compare: the pass rule on synthetic images,
// with every metric derived here from its definition.
#include "harness/compare/image_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace gooch::compare {
namespace {

ImageF filled(int w, int h, float r, float g, float b, float a = 1.0f) {
  ImageF image(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = &image.at(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = a;
    }
  }
  return image;
}

// A white image with a one-pixel-wide black vertical line at column `x`.
ImageF black_line(int w, int h, int x) {
  ImageF image = filled(w, h, 1, 1, 1);
  for (int y = 0; y < h; ++y) image.at(x, y, 0) = image.at(x, y, 1) = image.at(x, y, 2) = 0.0f;
  return image;
}

TEST(ImageCompare, IdenticalImagesPass) {
  const ImageF a = black_line(16, 8, 5);
  const CompareResults r = compare_images(a, a, Tolerance{});
  EXPECT_FALSE(r.size_mismatch);
  EXPECT_EQ(r.mean_abs, 0.0);
  EXPECT_EQ(r.rms, 0.0);
  EXPECT_EQ(r.max_error, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr) && r.psnr > 0);
  EXPECT_EQ(r.count_over, 0u);
  EXPECT_EQ(judge(r, Tolerance{}), Verdict::pass);
}

TEST(ImageCompare, OnePixelShiftOfALinePassesWithRadiusOneOnly) {
  const ImageF a = black_line(16, 8, 5), b = black_line(16, 8, 6);
  Tolerance strict;
  const CompareResults r0 = compare_images(a, b, strict);
  // Columns 5 and 6 differ on every row: 2 * 8 pixels.
  EXPECT_EQ(r0.count_over, 16u);
  EXPECT_EQ(r0.count_fail, 16u);
  EXPECT_EQ(judge(r0, strict), Verdict::fail);

  Tolerance shifted;
  shifted.shift_radius = 1;
  const CompareResults r1 = compare_images(a, b, shifted);
  EXPECT_EQ(r1.count_over, 16u);  // still counted before the shift test
  EXPECT_EQ(r1.count_fail, 0u);
  EXPECT_EQ(r1.max_fail_error, 0.0);
  EXPECT_EQ(judge(r1, shifted), Verdict::pass);

  // A shift of two columns is out of reach of radius 1.
  const CompareResults r2 = compare_images(a, black_line(16, 8, 7), shifted);
  EXPECT_EQ(r2.count_fail, 16u);
  EXPECT_EQ(judge(r2, shifted), Verdict::fail);
}

TEST(ImageCompare, ShiftTestRunsInBothDirections) {
  // b drops the line entirely: every white pixel of b has a white neighbour in
  // a, but a's black pixels have no black pixel near them in b. The one-sided
  // test would pass column 5; the two-sided one must not.
  const ImageF a = black_line(16, 8, 5), b = filled(16, 8, 1, 1, 1);
  Tolerance t;
  t.shift_radius = 1;
  const CompareResults r = compare_images(a, b, t);
  EXPECT_EQ(r.count_fail, 8u);
  EXPECT_EQ(judge(r, t), Verdict::fail);
  // And the other way round: a line appearing in b.
  EXPECT_EQ(compare_images(b, a, t).count_fail, 8u);
}

TEST(ImageCompare, ChangedRegionLargerThanAllowedFractionFails) {
  const ImageF a = filled(10, 10, 0.5f, 0.5f, 0.5f);
  ImageF b = a;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) b.at(x, y, 1) = 0.7f;  // 12 of 100 pixels
  }
  Tolerance t;
  t.max_fraction = 0.10;
  const CompareResults r = compare_images(b, a, t);
  EXPECT_EQ(r.count_fail, 12u);
  EXPECT_DOUBLE_EQ(r.fraction_failing, 0.12);
  std::string why;
  EXPECT_EQ(judge(r, t, &why), Verdict::fail);
  EXPECT_NE(why.find("max_fraction"), std::string::npos) << why;
  t.max_fraction = 0.12;
  EXPECT_EQ(judge(r, t), Verdict::pass);
  t.warn_fraction = 0.05;
  EXPECT_EQ(judge(r, t), Verdict::warn);
}

TEST(ImageCompare, SinglePixelOverHardMaximumFails) {
  const ImageF a = filled(20, 20, 0.2f, 0.2f, 0.2f);
  ImageF b = a;
  b.at(7, 3, 2) = 0.9f;
  Tolerance t;
  t.max_fraction = 0.5;  // the fraction alone would allow it
  t.hard_max = 0.5;
  const CompareResults r = compare_images(b, a, t);
  EXPECT_EQ(r.count_fail, 1u);
  EXPECT_NEAR(r.max_fail_error, 0.7, 1e-6);
  std::string why;
  EXPECT_EQ(judge(r, t, &why), Verdict::fail);
  EXPECT_NE(why.find("hard_max"), std::string::npos) << why;
  t.hard_max = 0.75;
  EXPECT_EQ(judge(r, t), Verdict::pass);
}

TEST(ImageCompare, DifferentSizesFailWithAClearMessage) {
  const CompareResults r = compare_images(filled(512, 512, 0, 0, 0), filled(256, 256, 0, 0, 0), Tolerance{});
  EXPECT_TRUE(r.size_mismatch);
  EXPECT_EQ(r.message, "actual 512x512 vs reference 256x256");
  std::string why;
  EXPECT_EQ(judge(r, Tolerance{}, &why), Verdict::fail);
  EXPECT_EQ(why, r.message);
}

TEST(ImageCompare, MetricsMatchTheirDefinitions) {
  // 4x2 RGBA, zero everywhere except three channel differences:
  // (1,0) R +0.1, (2,1) G -0.3, (3,1) A +0.2. 32 values in all.
  ImageF a(4, 2, 4, 0.0f), b(4, 2, 4, 0.0f);
  a.at(1, 0, 0) = 0.1f;
  b.at(2, 1, 1) = 0.3f;
  a.at(3, 1, 3) = 0.2f;
  const double d1 = double(0.1f), d2 = double(0.3f), d3 = double(0.2f);
  const double mean = (d1 + d2 + d3) / 32.0;
  const double mse = (d1 * d1 + d2 * d2 + d3 * d3) / 32.0;
  const CompareResults r = compare_images(a, b, Tolerance{});
  EXPECT_NEAR(r.mean_abs, mean, 1e-7);
  EXPECT_NEAR(r.rms, std::sqrt(mse), 1e-7);
  EXPECT_NEAR(r.psnr, 10.0 * std::log10(1.0 / mse), 1e-4);
  EXPECT_NEAR(r.max_error, d2, 1e-7);
  EXPECT_EQ(r.max_x, 2);
  EXPECT_EQ(r.max_y, 1);
  EXPECT_EQ(r.max_channel, 1);
  EXPECT_EQ(r.count_over, 3u);
  EXPECT_DOUBLE_EQ(r.fraction_failing, 3.0 / 8.0);
}

TEST(ImageCompare, MaximumLocationIsTheFirstInRowMajorOrder) {
  ImageF a(300, 300, 4, 0.0f), b(300, 300, 4, 0.0f);  // large enough for several threads
  a.at(17, 250, 2) = 0.5f;
  a.at(3, 290, 0) = 0.5f;
  a.at(200, 40, 1) = 0.25f;
  const CompareResults r = compare_images(a, b, Tolerance{});
  EXPECT_EQ(r.max_x, 17);
  EXPECT_EQ(r.max_y, 250);
  EXPECT_EQ(r.max_channel, 2);
  EXPECT_EQ(r.count_over, 3u);
}

TEST(ImageCompare, NanCountsAsMaximalDifference) {
  const ImageF a = filled(8, 8, 0.5f, 0.5f, 0.5f);
  ImageF b = a;
  b.at(2, 2, 0) = std::numeric_limits<float>::quiet_NaN();
  Tolerance t;
  t.max_fraction = 1.0;
  t.shift_radius = 2;  // a NaN is never matched by a neighbour
  const CompareResults r = compare_images(b, a, t);
  EXPECT_TRUE(std::isinf(r.max_error));
  EXPECT_EQ(r.count_fail, 1u);
  EXPECT_EQ(judge(r, t), Verdict::fail);
  // NaN in both images at the same place is still a failure.
  EXPECT_EQ(judge(compare_images(b, b, t), t), Verdict::fail);
}

TEST(ImageCompare, DifferenceImageAndMask) {
  const ImageF a = black_line(8, 4, 2), b = black_line(8, 4, 3);
  const ImageF diff = difference_image(a, b, 0.5);
  EXPECT_FLOAT_EQ(diff.at(2, 0, 0), 0.5f);
  EXPECT_FLOAT_EQ(diff.at(0, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(diff.at(0, 0, 3), 1.0f);

  Tolerance t;
  t.shift_radius = 1;
  ImageF c = b;
  c.at(6, 1, 0) = 0.0f;  // a lone red change no shift explains
  const ImageF mask = error_mask(a, c, t);
  EXPECT_FLOAT_EQ(mask.at(2, 0, 0), 0.5f);  // differed, matched by shift: grey
  EXPECT_FLOAT_EQ(mask.at(2, 0, 1), 0.5f);
  EXPECT_FLOAT_EQ(mask.at(6, 1, 0), 1.0f);  // fails: red
  EXPECT_FLOAT_EQ(mask.at(6, 1, 1), 0.0f);
  EXPECT_FLOAT_EQ(mask.at(0, 0, 0), 0.0f);  // same: black
}

// The library's own errors: misuse is std::invalid_argument naming both sizes
// (no exit codes); a size mismatch in compare_images is a result, not a throw.
TEST(ImageCompare, SizeMismatchIsAResultOrAnInvalidArgumentNamingBothSizes) {
  const ImageF a = filled(4, 3, 0, 0, 0), b = filled(5, 3, 0, 0, 0);
  const CompareResults r = compare_images(a, b, Tolerance{});
  EXPECT_TRUE(r.size_mismatch);
  EXPECT_EQ(r.message, "actual 4x3 vs reference 5x3");
  std::string why;
  EXPECT_EQ(judge(r, Tolerance{}, &why), Verdict::fail);
  EXPECT_EQ(why, r.message);
  try {
    difference_image(a, b);
    ADD_FAILURE() << "difference_image of 4x3 and 5x3 did not throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4x3 vs reference 5x3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(error_mask(a, b, Tolerance{}), std::invalid_argument);
}

TEST(ImageCompare, VerdictsAreOrderedBySeverityAndNamed) {
  EXPECT_LT(Verdict::pass, Verdict::warn);
  EXPECT_LT(Verdict::warn, Verdict::fail);
  EXPECT_STREQ(to_string(Verdict::pass), "pass");
  EXPECT_STREQ(to_string(Verdict::warn), "warn");
  EXPECT_STREQ(to_string(Verdict::fail), "fail");
}

// Throughput of the numeric comparison, printed for the record (no timing
// assertion: CI machines vary). Also checks the result on a large image.
TEST(ImageCompare, LargeImageThroughput) {
  const int w = 2048, h = 1024;
  ImageF a = filled(w, h, 0.25f, 0.5f, 0.75f), b = a;
  b.at(1000, 700, 1) = 0.5f + 1.0f / 255;  // under the threshold
  b.at(5, 1000, 0) = 0.4f;
  // Best of a few runs: the first pays for page faults and thread start-up.
  double best = 1e9;
  CompareResults r;
  for (int i = 0; i < 5; ++i) {
    const auto start = std::chrono::steady_clock::now();
    r = compare_images(a, b, Tolerance{});
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  EXPECT_EQ(r.count_over, 1u);
  EXPECT_EQ(r.max_x, 5);
  EXPECT_EQ(r.max_y, 1000);
  std::printf("compare_images: %.2f Gpixel/s on %dx%d RGBA float\n", double(w) * h / best / 1e9, w, h);
}

}  // namespace
}  // namespace gooch::compare
