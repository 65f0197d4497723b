#pragma once
// Edge lines as coverage, to compare line methods with each other (ITI's
// real-time silhouettes against exact edges; harness/bench, the line-method
// tests): how much of each pixel the lines cover, recovered from an image
// with its lines and the same image without them, and how two coverages
// differ, in amount and in place. Misuse (images of different sizes) throws
// std::invalid_argument.

#include "harness/image/image.h"

namespace gooch::compare {

// Per pixel, the fraction alpha in [0,1] of it that lines cover, as a
// ONE-channel image: an antialiased line composites as
// I = alpha * line + (1 - alpha) * S over the surface S (the image without
// lines), so alpha = (S - I).(S - line) / |S - line|^2 over RGB (least
// squares), clamped to [0,1]. Where |S - line| < min_contrast (a line drawn
// over its own colour) the line cannot be told from the surface: 0.
ImageF line_coverage(const ImageF& with_lines, const ImageF& without_lines, const float line_color[3],
                     double min_contrast = 0.05);

// How a test coverage differs from a reference coverage, each over the
// reference's total coverage (its pixels' worth of line): `missed` sums
// max(0, reference - test), `extra` max(0, test - reference). error() is
// their sum, the L1 difference; 0 for identical coverage, 1 for a method
// that draws nothing (or as much again, elsewhere). A reference with no
// coverage gives missed = 0 and extra = the test's coverage in pixels.
struct CoverageError {
  double reference_pixels = 0;  // the reference's summed coverage
  double missed = 0, extra = 0;
  double error() const { return missed + extra; }
};
CoverageError coverage_error(const ImageF& test, const ImageF& reference);

// The fraction of `from`'s line pixels (coverage >= threshold) that have a
// line pixel of `to` within `radius` pixels (Euclidean distance between
// pixel centres); 1 when `from` has none. lines_within(exact, method, r) is
// how much of the exact lines a method finds within r; the other way round,
// how much of what it draws lies near an exact line.
double lines_within(const ImageF& from, const ImageF& to, double radius, double threshold = 0.5);

}  // namespace gooch::compare
