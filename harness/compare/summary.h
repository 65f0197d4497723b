#pragma once
// A comparison as text for people: the lines `gooch compare` prints and the
// GoogleTest helper (harness/testing/image_expectations.h) puts in a failure
// message. Formatting only: the numbers are compare_images', the verdict
// judge's.

#include <string>
#include <utility>
#include <vector>

#include "harness/compare/image_compare.h"

namespace gooch::compare {

// FLIP beyond what CompareResults carries: the weighted percentiles that
// NVIDIA's tool prints (quartiles) and the tails.
struct FlipSummary {
  double mean = 0, max = 0;
  std::vector<std::pair<double, double>> weighted_percentiles;  // {p, value}, p ascending
};
inline const std::vector<double>& default_flip_percentiles() {
  static const std::vector<double> ps = {25, 50, 75, 95, 99};
  return ps;
}
FlipSummary summarize_flip(const ImageF& map, const std::vector<double>& percentiles = default_flip_percentiles());

// "R", "G", "B", "A" for channel k of an image of `channels` channels
// ("Y" and "A" for grey and grey+alpha).
const char* channel_name(int k, int channels);

// "2/255 (0.00784)" for multiples of 1/255 up to 255/255, else "%.6g".
std::string threshold_text(double threshold);

// The metric lines, each "name  value" with the names padded to one column:
//   mean |d|   0.000123 ...
//   RMS, PSNR, max |d| with location and channel, pixels over the threshold
//   before and after the shift test, FLIP (when computed), and the verdict
//   line "verdict    FAIL: <why>". `channels` is the number compared.
std::string describe(const CompareResults& r, const Tolerance& t, int channels, Verdict verdict,
                     const std::string& why, const FlipSummary* flip = nullptr);

}  // namespace gooch::compare
