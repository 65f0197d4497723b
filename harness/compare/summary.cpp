#include "harness/compare/summary.h"

#include <algorithm>
#include <cmath>

#include "harness/compare/flip.h"
#include "harness/core/printf_text.h"

namespace gooch::compare {
namespace {

std::string percent(std::size_t n, std::size_t total) {
  return printf_text("%.4g%%", total ? 100.0 * double(n) / double(total) : 0.0);
}

std::string line(const char* name, const std::string& value) {
  return printf_text("%-11s", name) + value + "\n";
}

std::string upper(const char* s) {
  std::string u(s);
  for (char& c : u) c = char(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  return u;
}

}  // namespace

FlipSummary summarize_flip(const ImageF& map, const std::vector<double>& percentiles) {
  FlipSummary s;
  s.mean = flip_mean(map);
  for (std::size_t i = 0; i < std::size_t(map.width) * std::size_t(map.height); ++i) {
    s.max = std::max(s.max, double(map.pixels[i * std::size_t(map.channels)]));
  }
  std::vector<double> ps = percentiles;
  std::sort(ps.begin(), ps.end());
  const std::vector<double> values = flip_weighted_percentiles(map, ps);
  for (std::size_t k = 0; k < ps.size(); ++k) s.weighted_percentiles.emplace_back(ps[k], values[k]);
  return s;
}

const char* channel_name(int k, int channels) {
  if (channels <= 2) return k == 0 ? "Y" : "A";
  static const char* const names[4] = {"R", "G", "B", "A"};
  return k >= 0 && k < 4 ? names[k] : "?";
}

std::string threshold_text(double threshold) {
  const double steps = threshold * 255.0;
  const double whole = std::round(steps * 2.0) / 2.0;  // halves too: 1.5/255
  if (threshold > 0 && std::fabs(steps - whole) < 1e-9 && whole <= 255) {
    return printf_text("%g/255", whole) + " (" + printf_text("%.6g", threshold) + ")";
  }
  return printf_text("%.6g", threshold);
}

std::string describe(const CompareResults& r, const Tolerance& t, int channels, Verdict verdict,
                     const std::string& why, const FlipSummary* flip) {
  std::string s;
  if (r.size_mismatch) {
    s += line("sizes", r.message);
  } else {
    const std::size_t pixels = std::size_t(r.width) * std::size_t(r.height);
    s += line("mean |d|", printf_text("%.6g", r.mean_abs));
    s += line("RMS", printf_text("%.6g", r.rms));
    s += line("PSNR", std::isinf(r.psnr) ? std::string("inf (identical)") : printf_text("%.2f dB", r.psnr));
    if (r.max_error > 0) {
      s += line("max |d|", printf_text("%.6g", r.max_error) + " at (" + std::to_string(r.max_x) + ", " +
                               std::to_string(r.max_y) + ") in " + channel_name(r.max_channel, channels));
    } else {
      s += line("max |d|", "0");
    }
    s += line("over", std::to_string(r.count_over) + " pixels (" + percent(r.count_over, pixels) +
                          ") differ by more than " + threshold_text(t.threshold) + " in some channel");
    s += line("after", std::to_string(r.count_fail) + " pixels (" + percent(r.count_fail, pixels) +
                           ") still differ after the shift test (radius " + std::to_string(t.shift_radius) +
                           "); largest difference among them " + printf_text("%.6g", r.max_fail_error));
    if (flip) {
      std::string f = printf_text("mean %.6f", flip->mean);
      for (const auto& [p, v] : flip->weighted_percentiles) f += printf_text(", p%g ", p) + printf_text("%.6f", v);
      f += printf_text(", max %.6f (weighted percentiles)", flip->max);
      s += line("FLIP", f);
    } else if (r.flip_mean) {
      s += line("FLIP", printf_text("mean %.6f", *r.flip_mean) +
                            (r.flip_p95 ? printf_text(", p95 %.6f", *r.flip_p95) : std::string()) +
                            (r.flip_max ? printf_text(", max %.6f", *r.flip_max) : std::string()));
    }
  }
  s += line("verdict", upper(to_string(verdict)) + (why.empty() ? std::string() : ": " + why));
  return s;
}

}  // namespace gooch::compare
