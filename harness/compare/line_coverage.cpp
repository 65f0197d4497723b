#include "harness/compare/line_coverage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gooch::compare {

namespace {

void require_same_size(const ImageF& a, const ImageF& b, const char* what) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument(std::string(what) + ": images of different sizes (" + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
  }
}

float channel(const ImageF& image, int x, int y, int c) { return image.at(x, y, std::min(c, image.channels - 1)); }

}  // namespace

ImageF line_coverage(const ImageF& with_lines, const ImageF& without_lines, const float line_color[3],
                     double min_contrast) {
  require_same_size(with_lines, without_lines, "line_coverage");
  ImageF out(with_lines.width, with_lines.height, 1, 0.0f);
  const double min2 = min_contrast * min_contrast;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      double num = 0.0, den = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double s = channel(without_lines, x, y, c);
        const double d = s - double(line_color[c]);
        num += (s - double(channel(with_lines, x, y, c))) * d;
        den += d * d;
      }
      if (den < min2 || !std::isfinite(num)) continue;
      out.at(x, y) = float(std::clamp(num / den, 0.0, 1.0));
    }
  }
  return out;
}

CoverageError coverage_error(const ImageF& test, const ImageF& reference) {
  require_same_size(test, reference, "coverage_error");
  CoverageError e;
  double missed = 0.0, extra = 0.0;
  for (int y = 0; y < test.height; ++y) {
    for (int x = 0; x < test.width; ++x) {
      const double t = double(test.at(x, y)), r = double(reference.at(x, y));
      e.reference_pixels += r;
      missed += std::max(0.0, r - t);
      extra += std::max(0.0, t - r);
    }
  }
  if (e.reference_pixels > 0.0) {
    e.missed = missed / e.reference_pixels;
    e.extra = extra / e.reference_pixels;
  } else {
    e.extra = extra;
  }
  return e;
}

double lines_within(const ImageF& from, const ImageF& to, double radius, double threshold) {
  require_same_size(from, to, "lines_within");
  const int r = int(std::floor(radius));
  const double r2 = radius * radius;
  std::size_t lines = 0, found = 0;
  for (int y = 0; y < from.height; ++y) {
    for (int x = 0; x < from.width; ++x) {
      if (double(from.at(x, y)) < threshold) continue;
      ++lines;
      bool near = false;
      for (int dy = -r; dy <= r && !near; ++dy) {
        for (int dx = -r; dx <= r && !near; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= to.width || yy >= to.height || double(dx * dx + dy * dy) > r2) continue;
          near = double(to.at(xx, yy)) >= threshold;
        }
      }
      found += near ? 1 : 0;
    }
  }
  return lines ? double(found) / double(lines) : 1.0;
}

}  // namespace gooch::compare
