#include "harness/compare/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "harness/compare/flip.h"
#include "harness/core/parallel_for.h"

namespace gooch::compare {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// NaN compares false with everything, so `d == d` keeps the loop branch-free
// (a blend the compiler vectorises) while mapping NaN to +infinity.
inline float channel_difference(float a, float b) {
  const float d = std::fabs(a - b);
  return d == d ? d : kInf;
}

std::string size_text(const ImageF& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

bool same_shape(const ImageF& a, const ImageF& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels;
}

std::string shape_mismatch(const ImageF& actual, const ImageF& reference) {
  if (actual.width != reference.width || actual.height != reference.height) {
    return "actual " + size_text(actual) + " vs reference " + size_text(reference);
  }
  return "actual has " + std::to_string(actual.channels) + " channels vs reference " +
         std::to_string(reference.channels);
}

// Does pixel (x,y) of `from` match some pixel of `to` within `radius` in
// every channel (no NaN ever matches)?
bool matches_nearby(const ImageF& from, const ImageF& to, int x, int y, int radius, float threshold) {
  const int c = from.channels;
  const float* p = &from.pixels[from.index(x, y)];
  for (int yy = std::max(0, y - radius); yy <= std::min(to.height - 1, y + radius); ++yy) {
    for (int xx = std::max(0, x - radius); xx <= std::min(to.width - 1, x + radius); ++xx) {
      const float* q = &to.pixels[to.index(xx, yy)];
      bool all = true;
      for (int k = 0; k < c && all; ++k) all = channel_difference(p[k], q[k]) <= threshold;
      if (all) return true;
    }
  }
  return false;
}

enum class PixelVerdict : std::uint8_t { same, shifted, fails };

PixelVerdict classify_pixel(const ImageF& a, const ImageF& b, int x, int y, const Tolerance& t, float* max_d) {
  const float threshold = float(t.threshold);
  const float* p = &a.pixels[a.index(x, y)];
  const float* q = &b.pixels[b.index(x, y)];
  float m = 0;
  for (int k = 0; k < a.channels; ++k) m = std::max(m, channel_difference(p[k], q[k]));
  *max_d = m;
  if (m <= threshold) return PixelVerdict::same;
  if (t.shift_radius > 0 && matches_nearby(a, b, x, y, t.shift_radius, threshold) &&
      matches_nearby(b, a, x, y, t.shift_radius, threshold)) {
    return PixelVerdict::shifted;
  }
  return PixelVerdict::fails;
}

struct RowTotals {
  float sum = 0, sum_sq = 0, max = 0;
  int over = 0;
};

// The hot loop: one pass over a row's values, kept free of branches so that
// it vectorises; `max` uses a comparison that skips NaN. Row sums in float
// are exact enough: a row holds at most some 10^5 values, and rows are summed
// in double. Cloned for AVX2, chosen at load time where the CPU has it.
__attribute__((target_clones("avx2", "default"))) RowTotals row_totals(const float* a, const float* b, std::size_t n,
                                                                        float threshold) {
  float sum = 0, sum_sq = 0, max = 0;
  int over = 0;
#pragma omp simd reduction(+ : sum, sum_sq, over) reduction(max : max)
  for (std::size_t i = 0; i < n; ++i) {
    const float d = std::fabs(a[i] - b[i]);
    sum += d;
    sum_sq += d * d;
    max = d > max ? d : max;
    over += d > threshold ? 1 : 0;
  }
  return {sum, sum_sq, max, over};
}

__attribute__((target_clones("avx2", "default"))) bool has_nan(const float* a, std::size_t n) {
  int nan = 0;
#pragma omp simd reduction(+ : nan)
  for (std::size_t i = 0; i < n; ++i) nan += a[i] != a[i] ? 1 : 0;
  return nan != 0;
}

RowTotals row_totals_with_nan(const float* a, const float* b, std::size_t n, float threshold) {
  RowTotals t;
  for (std::size_t i = 0; i < n; ++i) {
    const float d = channel_difference(a[i], b[i]);
    t.sum += d;
    t.sum_sq += d * d;
    t.max = std::max(t.max, d);
    t.over += d > threshold ? 1 : 0;
  }
  return t;
}

struct BandTotals {
  double sum = 0, sum_sq = 0;
  float max = -1;
  std::size_t max_index = 0;  // flat value index of the first maximum
  float max_fail = 0;
  std::size_t over = 0, fail = 0;
};

void compare_band(const ImageF& a, const ImageF& b, const Tolerance& t, int y0, int y1, BandTotals& out) {
  const std::size_t row_values = std::size_t(a.width) * std::size_t(a.channels);
  const float threshold = float(t.threshold);
  for (int y = y0; y < y1; ++y) {
    const std::size_t base = std::size_t(y) * row_values;
    const float* pa = a.pixels.data() + base;
    const float* pb = b.pixels.data() + base;
    // Byte-identical rows (most rows of a rerun on the same driver) cost one
    // memcmp and no arithmetic; the row then stays in cache for the NaN scan,
    // since a NaN must fail even where both images hold it.
    if (std::memcmp(pa, pb, row_values * sizeof(float)) == 0 && !has_nan(pa, row_values)) {
      if (out.max < 0) out.max = 0, out.max_index = base;
      continue;
    }
    RowTotals row = row_totals(pa, pb, row_values, threshold);
    // NaN makes the sums NaN (and is skipped by the max and the count): such
    // rows, rare and always failing, are redone with NaN read as +infinity.
    if (row.sum != row.sum) row = row_totals_with_nan(pa, pb, row_values, threshold);
    const float sum = row.sum, sum_sq = row.sum_sq, max = row.max;
    const int over_values = row.over;
    out.sum += double(sum);
    out.sum_sq += double(sum_sq);
    if (max > out.max) {
      std::size_t i = 0;
      while (i + 1 < row_values && channel_difference(pa[i], pb[i]) != max) ++i;
      out.max = max;
      out.max_index = base + i;
    }
    if (over_values == 0) continue;  // the common case: nothing on this row differs
    for (int x = 0; x < a.width; ++x) {
      float d = 0;
      const PixelVerdict v = classify_pixel(a, b, x, y, t, &d);
      if (v == PixelVerdict::same) continue;
      ++out.over;
      if (v == PixelVerdict::fails) {
        ++out.fail;
        out.max_fail = std::max(out.max_fail, d);
      }
    }
  }
}

void require_same_shape(const ImageF& a, const ImageF& b, const char* what) {
  if (!same_shape(a, b)) throw std::invalid_argument(std::string(what) + ": " + shape_mismatch(a, b));
}

}  // namespace

CompareResults compare_images(const ImageF& actual, const ImageF& reference, const Tolerance& tolerance,
                              ImageF* flip_map) {
  CompareResults r;
  r.width = actual.width;
  r.height = actual.height;
  if (!same_shape(actual, reference)) {
    r.size_mismatch = true;
    r.message = shape_mismatch(actual, reference);
    return r;
  }
  const std::size_t pixels = std::size_t(actual.width) * std::size_t(actual.height);
  const std::size_t values = actual.pixels.size();
  if (values == 0) {
    r.psnr = std::numeric_limits<double>::infinity();  // two empty images are identical
    return r;
  }

  {
    std::vector<BandTotals> bands(std::size_t(worker_count(values)));
    parallel_bands(actual.height, worker_count(values), [&](int band, int y0, int y1) {
      compare_band(actual, reference, tolerance, y0, y1, bands[std::size_t(band)]);
    });
    BandTotals total;
    for (const BandTotals& b : bands) {
      total.sum += b.sum;
      total.sum_sq += b.sum_sq;
      // Bands are in row order, so the first strictly larger maximum keeps
      // the row-major first location.
      if (b.max > total.max) {
        total.max = b.max;
        total.max_index = b.max_index;
      }
      total.max_fail = std::max(total.max_fail, b.max_fail);
      total.over += b.over;
      total.fail += b.fail;
    }
    const double n = double(values);
    r.mean_abs = total.sum / n;
    const double mse = total.sum_sq / n;
    r.rms = std::sqrt(mse);
    r.psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
    r.max_error = double(std::max(total.max, 0.0f));
    const std::size_t pixel = total.max_index / std::size_t(actual.channels);
    r.max_channel = int(total.max_index % std::size_t(actual.channels));
    r.max_x = int(pixel % std::size_t(actual.width));
    r.max_y = int(pixel / std::size_t(actual.width));
    r.max_fail_error = double(total.max_fail);
    r.count_over = total.over;
    r.count_fail = total.fail;
    r.fraction_failing = double(total.fail) / double(pixels);
  }

  if (tolerance.wants_flip() || flip_map) {
    ImageF map = flip_error_map(actual, reference);
    r.flip_mean = flip_mean(map);
    r.flip_max = double(*std::max_element(map.pixels.begin(), map.pixels.end()));
    // p95 and the tolerance's percentile from one sort of the map.
    std::vector<double> ps = {95.0};
    if (tolerance.flip_percentile) ps.push_back(tolerance.flip_percentile->first);
    const std::vector<double> at = flip_weighted_percentiles(map, ps);
    r.flip_p95 = at[0];
    if (tolerance.flip_percentile) r.flip_percentile = std::pair{ps[1], at[1]};
    if (flip_map) *flip_map = std::move(map);
  }
  return r;
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::pass: return "pass";
    case Verdict::warn: return "warn";
    case Verdict::fail: return "fail";
  }
  return "?";
}

Verdict judge(const CompareResults& r, const Tolerance& t, std::string* why) {
  auto fail = [&](std::string text) {
    if (why) *why = std::move(text);
    return Verdict::fail;
  };
  if (r.size_mismatch) return fail(r.message);
  if (r.max_fail_error > t.hard_max) {
    return fail("a channel differs by " + std::to_string(r.max_fail_error) + " > hard_max " +
                std::to_string(t.hard_max));
  }
  if (r.fraction_failing > t.max_fraction) {
    return fail(std::to_string(r.count_fail) + " pixels differ (fraction " + std::to_string(r.fraction_failing) +
                " > max_fraction " + std::to_string(t.max_fraction) + ")");
  }
  if (t.flip_mean) {
    if (!r.flip_mean) return fail("the tolerance bounds mean FLIP but FLIP was not computed");
    if (*r.flip_mean > *t.flip_mean) {
      return fail("mean FLIP " + std::to_string(*r.flip_mean) + " > " + std::to_string(*t.flip_mean));
    }
  }
  if (t.flip_percentile) {
    const auto [p, bound] = *t.flip_percentile;
    if (!r.flip_percentile || r.flip_percentile->first != p) {
      return fail("the tolerance bounds the FLIP " + std::to_string(p) + "th percentile but it was not computed");
    }
    if (r.flip_percentile->second > bound) {
      return fail("FLIP weighted " + std::to_string(p) + "th percentile " + std::to_string(r.flip_percentile->second) +
                  " > " + std::to_string(bound));
    }
  }
  if (t.warn_fraction >= 0 && r.fraction_failing > t.warn_fraction) {
    if (why) {
      *why = std::to_string(r.count_fail) + " pixels differ (fraction " + std::to_string(r.fraction_failing) +
             " > warn_fraction " + std::to_string(t.warn_fraction) + ")";
    }
    return Verdict::warn;
  }
  if (why) why->clear();
  return Verdict::pass;
}

ImageF difference_image(const ImageF& a, const ImageF& b, double amplify) {
  require_same_shape(a, b, "difference_image");
  ImageF out(a.width, a.height, 4, 1.0f);
  const int colour = std::min(a.channels, 3);
  const float gain = float(amplify);
  for (std::size_t p = 0; p < std::size_t(a.width) * std::size_t(a.height); ++p) {
    for (int k = 0; k < 3; ++k) {
      const int src = std::min(k, colour - 1);  // grey images fill all three channels
      const float d = channel_difference(a.pixels[p * std::size_t(a.channels) + std::size_t(src)],
                                         b.pixels[p * std::size_t(b.channels) + std::size_t(src)]);
      out.pixels[p * 4 + std::size_t(k)] = std::min(d * gain, 1.0f);
    }
  }
  return out;
}

ImageF error_mask(const ImageF& a, const ImageF& b, const Tolerance& tolerance) {
  require_same_shape(a, b, "error_mask");
  ImageF out(a.width, a.height, 4, 0.0f);
  parallel_bands(a.height, worker_count(a.pixels.size()), [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < a.width; ++x) {
        float d = 0;
        const PixelVerdict v = classify_pixel(a, b, x, y, tolerance, &d);
        float* o = &out.at(x, y);
        if (v == PixelVerdict::fails) o[0] = 1.0f;
        if (v == PixelVerdict::shifted) o[0] = o[1] = o[2] = 0.5f;
        o[3] = 1.0f;
      }
    }
  });
  return out;
}

}  // namespace gooch::compare
