#pragma once
// Image comparison: free functions over two images of the same size returning
// plain structs, in the manner of OpenImageIO's ImageBufAlgo::compare and
// dEQP's tcuImageCompare. Every channel (alpha included) is compared.
//
// A library of its own (gooch_compare): it depends on in-memory images
// (harness/image/image.h) and, inside, core's parallel loop
// (harness/core/parallel_for.h); nothing else of gooch, so that it knows no GL,
// no image files, no runner status and no exit codes. Its verdict is Verdict
// below; misuse (images of different sizes where one size is required)
// throws std::invalid_argument.
//
// THE PASS RULE (judge): for every pixel, d_c = |actual_c - reference_c| per
// channel; a NaN in either image makes d_c = +infinity (maximal difference).
//   1. A pixel "differs" when some d_c > threshold (count_over).
//   2. With shift_radius r > 0 a differing pixel is forgiven when BOTH
//      directions find a match within r (Chebyshev distance): some pixel of the
//      reference within r of (x,y) equals actual(x,y) within threshold in every
//      channel, and some pixel of the actual within r equals reference(x,y).
//      Pixels still differing after this are count_fail (with r = 0 it is
//      count_over). This absorbs rasterisation shifts of an edge by a pixel
//      between GL implementations (dEQP's position-deviation compare,
//      Filament's shiftRadius) without loosening the colour threshold.
//   3. The case fails when the sizes differ, when fraction_failing =
//      count_fail / pixels exceeds max_fraction, when a pixel in count_fail has
//      some d_c > hard_max, or when a FLIP bound in the tolerance is exceeded
//      (or FLIP was asked for but not computed).
//   4. A case that passes is `warn` when warn_fraction >= 0 and fraction_failing
//      > warn_fraction; otherwise `pass`.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "harness/image/image.h"

namespace gooch::compare {

// The outcome of the pass rule, ordered by severity (a worse verdict compares greater).
enum class Verdict { pass = 0, warn = 1, fail = 2 };
const char* to_string(Verdict v);  // "pass" | "warn" | "fail"

struct Tolerance {
  double threshold = 2.0 / 255;  // per-channel absolute difference above which a pixel differs
  double max_fraction = 0.0;     // allowed fraction of differing pixels (after the shift test)
  double hard_max = 1.0;         // a channel difference above this fails regardless of fraction (after the shift test)
  int shift_radius = 0;          // position deviation in pixels (Chebyshev), both directions
  double warn_fraction = -1;     // >= 0: fraction of differing pixels above which a pass is `warn`
  std::optional<double> flip_mean;                          // mean FLIP must be <= this
  std::optional<std::pair<double, double>> flip_percentile;  // {p in (0,100), max}: weighted p-th percentile <= max

  bool wants_flip() const { return flip_mean.has_value() || flip_percentile.has_value(); }
  bool operator==(const Tolerance&) const = default;
  // Every field, once (hashes of a case go through it: harness/core/fields.h).
  template <typename F>
  void visit(F&& f) const {
    f("threshold", threshold);
    f("max_fraction", max_fraction);
    f("hard_max", hard_max);
    f("shift_radius", shift_radius);
    f("warn_fraction", warn_fraction);
    f("flip_mean", flip_mean);
    f("flip_percentile", flip_percentile);
  }
};

struct CompareResults {
  int width = 0, height = 0;  // of the actual image
  bool size_mismatch = false;
  std::string message;  // set when size_mismatch: "actual 512x512 vs reference 256x256"

  double mean_abs = 0;  // mean of d_c over all pixels and channels
  double rms = 0;       // sqrt of the mean of d_c^2
  double psnr = 0;      // 10 log10(1 / mean d_c^2), peak 1; +infinity when identical
  double max_error = 0;  // largest d_c, at (max_x, max_y) in channel max_channel (first in row-major order)
  int max_x = 0, max_y = 0, max_channel = 0;
  double max_fail_error = 0;    // largest d_c among the pixels in count_fail (what hard_max checks)
  std::size_t count_over = 0;   // pixels differing before the shift test
  std::size_t count_fail = 0;   // pixels differing after the shift test
  double fraction_failing = 0;  // count_fail / pixels (after the shift test; the pass rule reads it)

  // FLIP (harness/compare/flip.h), when the tolerance asked for it or a map was requested.
  std::optional<double> flip_mean, flip_p95, flip_max;
  std::optional<std::pair<double, double>> flip_percentile;  // {p, value} for the tolerance's p

  bool operator==(const CompareResults&) const = default;
};

// Compares `actual` with `reference` under `tolerance` (which only decides the
// threshold, the shift radius and whether FLIP is computed; judge applies the
// rest). When `flip_map` is not null FLIP is computed and its map stored
// there. Sizes or channel counts that differ give size_mismatch, not a throw.
CompareResults compare_images(const ImageF& actual, const ImageF& reference, const Tolerance& tolerance,
                              ImageF* flip_map = nullptr);

// The pass rule above. When `why` is not null it receives the first reason
// for a fail or warn ("" for pass).
Verdict judge(const CompareResults& results, const Tolerance& tolerance, std::string* why = nullptr);

// |a - b| * amplify per colour channel, clamped to [0,1] (NaN shows as 1),
// alpha 1. Throws std::invalid_argument naming both sizes when they differ.
ImageF difference_image(const ImageF& a, const ImageF& b, double amplify = 10.0);

// Where the pass rule bites: red where a pixel fails after the shift test,
// grey where it differed but a shift matched it, black elsewhere; alpha 1.
// Throws std::invalid_argument naming both sizes when they differ.
ImageF error_mask(const ImageF& a, const ImageF& b, const Tolerance& tolerance);

}  // namespace gooch::compare
