#include "lighting/metal.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "harness/core/error.h"
#include "harness/core/portable_random.h"
#include "lighting/gooch.h"
#include "lighting/highlight.h"

namespace gooch::lighting {

namespace {

// s in [0, n): the periodic wrap the GLSL twin does with floor().
double wrap(double s, int n) { return s - double(n) * std::floor(s / double(n)); }

}  // namespace

std::string MetalParams::cross_field_error() const {
  std::ostringstream s;
  if (stripe_min > stripe_max) {
    s << "stripe_min = " << stripe_min << " is above stripe_max = " << stripe_max;
    return s.str();
  }
  const double length = glm::length(axis);
  if (length != 0.0 && !(length >= kMinMetalAxisLength)) {
    s << "axis: length " << length << " is below " << kMinMetalAxisLength
      << " (give a longer axis, or [0, 0, 0] for y): float shading cannot normalise it";
    return s.str();
  }
  return "";
}

std::vector<double> metal_stripe_table(const MetalParams& p) {
  if (p.stripe_count < 1 || p.stripe_count > kMaxMetalStripes) {
    throw Error(ExitCode::input, "metal.stripe_count = " + std::to_string(p.stripe_count) + ": expected 1.." +
                                     std::to_string(kMaxMetalStripes));
  }
  if (p.variant != metal_sig98 && p.variant != metal_iti) {
    throw Error(ExitCode::input, "metal.variant = " + std::to_string(p.variant) +
                                     ": expected 0 (SIG98 stripes) or 1 (ITI table)");
  }
  const size_t n = size_t(p.stripe_count);
  std::mt19937 engine(static_cast<std::mt19937::result_type>(p.seed));
  std::vector<double> table(n);
  if (p.variant == metal_sig98) {
    for (double& e : table) e = p.stripe_min + (p.stripe_max - p.stripe_min) * unit_random(engine);
    return table;
  }
  std::vector<double> raw(n);
  for (double& e : raw) e = p.iti_bias + p.iti_scale * unit_random(engine);
  for (size_t i = 0; i < n; ++i) {
    const double filtered = (raw[(i + n - 1) % n] + 5.0 * raw[i] + raw[(i + 1) % n]) / 7.0;
    table[i] = std::clamp(filtered, 0.0, 1.0);
  }
  return table;
}

MetalFrame metal_frame(const Vec3& axis) {
  const Vec3 a = safe_normalize(axis, Vec3(0.0, 1.0, 0.0));
  const Vec3 helper = std::abs(a.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
  const Vec3 b1 = glm::normalize(glm::cross(a, helper));
  return {a, b1, glm::cross(a, b1)};
}

double metal_angle(const MetalFrame& frame, const Vec3& d) {
  const double x = glm::dot(d, frame.b1), y = glm::dot(d, frame.b2);
  if (x * x + y * y < 1e-12) return 0.0;  // a pole: atan2(0, 0) is undefined in GLSL
  return std::atan2(y, x);
}

double metal_stripe_position(const MetalParams& p, const MetalFrame& frame, const Vec3& n) {
  const double phi = metal_angle(frame, n);
  const double u = p.variant == metal_iti ? std::abs(phi) / std::numbers::pi : phi / (2.0 * std::numbers::pi);
  return wrap(u * double(p.stripe_count) - 0.5, p.stripe_count);
}

int metal_white_stripe(const MetalParams& p, const MetalFrame& frame, const Vec3& l) {
  if (p.variant != metal_sig98 || !p.white_stripe) return -1;
  const double s = wrap(metal_angle(frame, l) / (2.0 * std::numbers::pi) * double(p.stripe_count) - 0.5,
                        p.stripe_count);
  return int(std::floor(s + 0.5)) % p.stripe_count;
}

double metal_intensity(const MetalParams& p, const std::vector<double>& table, const Vec3& n, const Vec3& l) {
  const MetalFrame frame = metal_frame(p.axis);
  const int count = int(table.size());
  const double s = metal_stripe_position(p, frame, n);
  const int i0 = std::min(int(std::floor(s)), count - 1);
  const int i1 = (i0 + 1) % count;
  const double f = s - double(i0);
  const int white = metal_white_stripe(p, frame, l);
  const double v0 = i0 == white ? 1.0 : table[size_t(i0)];
  const double v1 = i1 == white ? 1.0 : table[size_t(i1)];
  return v0 + f * (v1 - v0);
}

Color metal(const MetalParams& p, const Vec3& n, const Vec3& l, const Vec3& v) {
  // Drawing the table per call would cost an mt19937 seeding per pixel, so
  // each thread keeps the last one, keyed by every field of the parameters
  // (MetalParams' defaulted ==): a field added to the struct cannot be
  // missing from the key. Within a render the parameters do not change.
  struct Cached {
    std::optional<MetalParams> params;
    std::vector<double> table;
  };
  thread_local Cached cache;
  if (!cache.params || !(*cache.params == p)) {
    cache.table = metal_stripe_table(p);
    cache.params = p;
  }
  const double intensity = metal_intensity(p, cache.table, n, l);
  const Color base = intensity * p.kd;
  const GoochParams g{base, p.b, p.y, p.alpha, p.beta, 0.0, 0.0};
  const double t = 0.5 * (1.0 + glm::dot(n, l));
  const Color shifted = t * gooch_warm(g) + (1.0 - t) * gooch_cool(g);
  const Color c = clamp_display(base + p.cool_warm_shift * (shifted - base));
  return clamp_display(
      apply_highlight(p.highlight, c, p.ks * phong_highlight(n, l, v, p.exponent), glm::dot(n, l)));
}

}  // namespace gooch::lighting
