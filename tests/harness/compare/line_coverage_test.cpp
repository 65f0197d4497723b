// Line coverage recovered from images with and without lines, and the
// differences of two coverages, on images built by hand.
#include "harness/compare/line_coverage.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gooch::compare {
namespace {

const float kBlack[3] = {0.0f, 0.0f, 0.0f};

ImageF filled(int w, int h, float r, float g, float b) {
  ImageF im(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) im.at(x, y, 0) = r, im.at(x, y, 1) = g, im.at(x, y, 2) = b;
  }
  return im;
}

TEST(LineCoverage, RecoversTheCompositedFraction) {
  const ImageF surface = filled(4, 1, 0.8f, 0.4f, 0.2f);
  ImageF lines = surface;
  const float alphas[4] = {0.0f, 0.25f, 0.5f, 1.0f};
  for (int x = 0; x < 4; ++x) {
    for (int c = 0; c < 3; ++c) lines.at(x, 0, c) = (1.0f - alphas[x]) * surface.at(x, 0, c);  // over black
  }
  const ImageF a = line_coverage(lines, surface, kBlack);
  ASSERT_EQ(a.channels, 1);
  for (int x = 0; x < 4; ++x) EXPECT_NEAR(a.at(x, 0), alphas[x], 1e-6) << x;
  // A black line on a black surface cannot be seen: no coverage, not a NaN.
  const ImageF dark = filled(1, 1, 0.0f, 0.0f, 0.01f);
  EXPECT_EQ(line_coverage(dark, dark, kBlack).at(0, 0), 0.0f);
  EXPECT_THROW(line_coverage(surface, dark, kBlack), std::invalid_argument);
}

ImageF coverage(const std::vector<float>& row) {
  ImageF im(int(row.size()), 1, 1, 0.0f);
  for (std::size_t i = 0; i < row.size(); ++i) im.at(int(i), 0) = row[i];
  return im;
}

TEST(LineCoverage, ErrorSplitsMissedAndExtraOverTheReferenceInk) {
  const ImageF ref = coverage({0, 1, 1, 0, 0});
  EXPECT_EQ(coverage_error(ref, ref).error(), 0.0);
  const CoverageError nothing = coverage_error(coverage({0, 0, 0, 0, 0}), ref);
  EXPECT_DOUBLE_EQ(nothing.missed, 1.0);
  EXPECT_DOUBLE_EQ(nothing.extra, 0.0);
  // Shifted by one pixel: half missed, half extra.
  const CoverageError shifted = coverage_error(coverage({0, 0, 1, 1, 0}), ref);
  EXPECT_DOUBLE_EQ(shifted.missed, 0.5);
  EXPECT_DOUBLE_EQ(shifted.extra, 0.5);
  EXPECT_DOUBLE_EQ(shifted.reference_pixels, 2.0);
}

TEST(LineCoverage, LinesWithinADistance) {
  const ImageF exact = coverage({0, 1, 0, 0, 0, 0, 1});
  const ImageF method = coverage({0, 0, 0, 1, 0, 0, 0});
  EXPECT_DOUBLE_EQ(lines_within(exact, method, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(lines_within(exact, method, 2.0), 0.5);  // the line at 1 is 2 from 3; the one at 6 is 3 away
  EXPECT_DOUBLE_EQ(lines_within(exact, method, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(lines_within(method, exact, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(lines_within(coverage({0, 0}), coverage({1, 0}), 1.0), 1.0);  // nothing to find
}

}  // namespace
}  // namespace gooch::compare
