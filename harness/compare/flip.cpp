// LDR-FLIP, Andersson et al., HPG 2020: the colour pipeline, the feature
// pipeline, their combination and the weighted pooling, with the paper's
// constants. See flip.h for the contract. (Comments name the paper's
// pipeline stages rather than section numbers.)
#include "harness/compare/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <glm/glm.hpp>
#include <vector>

#include "harness/core/parallel_for.h"

namespace gooch::compare {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The CSFs as sums of Gaussians, A(f) = a1 exp(-b1 f^2) + a2 exp(-b2 f^2),
// whose spatial kernels are S(x) = sum a_k sqrt(pi/b_k) exp(-pi^2 x^2 / b_k),
// x in degrees, with the paper's constants for each opponent channel.
struct Csf {
  double a1, b1, a2, b2;
};
constexpr Csf kCsfAchromatic{1.0, 0.0047, 0.0, 1.0e-5};   // Yy
constexpr Csf kCsfRedGreen{1.0, 0.0053, 0.0, 1.0e-5};     // Cx
constexpr Csf kCsfBlueYellow{34.1, 0.04, 13.5, 0.025};    // Cz
constexpr double kCsfMaxB = 0.04;                          // largest b_k: sets the kernel radius

// Colour-difference remapping and the feature pipeline (the same constants
// as NVIDIA's reference code).
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95;
constexpr double kQf = 0.5;
constexpr double kFeatureWidthDegrees = 0.082;  // w: sigma = 0.5 w ppd

// Linear sRGB (Rec. 709 primaries, D65) <-> CIE XYZ, row-major. The
// reference white is the XYZ of RGB (1,1,1): NVIDIA's reference code
// normalises YyCxCz and L*a*b* by its D65 white, which is exactly that.
struct ColourSpace {
  std::array<float, 9> to_xyz{}, to_rgb{};
  std::array<float, 3> white{};
  std::array<float, 3> hunt_lab_green{}, hunt_lab_blue{};
  float cmax = 0;  // HyAB(green, blue)^qc: the largest colour difference, for normalising
};

struct Plane {
  int width = 0, height = 0;
  PixelVector<float> values;  // huge pages for megapixel planes (harness/image/image.h)
  Plane() = default;
  Plane(int w, int h) : width(w), height(h), values(std::size_t(w) * std::size_t(h), 0.0f) {}
  float* row(int y) { return values.data() + std::size_t(y) * std::size_t(width); }
  const float* row(int y) const { return values.data() + std::size_t(y) * std::size_t(width); }
};

inline std::array<float, 3> mul(const std::array<float, 9>& m, float a, float b, float c) {
  return {m[0] * a + m[1] * b + m[2] * c, m[3] * a + m[4] * b + m[5] * c, m[6] * a + m[7] * b + m[8] * c};
}

inline float srgb_to_linear(float v) {
  v = v == v ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// srgb_to_linear through a table for the values an 8-bit file decodes to
// (k/255, as harness/image/image.h converts them), else computed: the same
// floats either way, without three powf a pixel for PNG inputs.
struct SrgbTable {
  std::array<float, 256> code{}, linear{};
  SrgbTable() {
    for (int k = 0; k < 256; ++k) {
      code[std::size_t(k)] = float(k) / 255.0f;
      linear[std::size_t(k)] = srgb_to_linear(code[std::size_t(k)]);
    }
  }
  float operator()(float v) const {
    const float scaled = v * 255.0f;
    if (scaled >= 0.0f && scaled <= 255.0f) {
      const std::size_t k = std::size_t(std::lround(scaled));
      if (code[k] == v) return linear[k];
    }
    return srgb_to_linear(v);
  }
};

inline float lab_f(float t) {
  constexpr float delta = 6.0f / 29.0f;
  return t > delta * delta * delta ? std::cbrt(t) : t / (3.0f * delta * delta) + 4.0f / 29.0f;
}

// Linear RGB -> Hunt-adjusted L*a*b*: a and b scaled by 0.01 L (the Hunt effect:
// chroma looks weaker at low luminance).
std::array<float, 3> hunt_lab(const ColourSpace& cs, float r, float g, float b) {
  const auto xyz = mul(cs.to_xyz, r, g, b);
  const float fx = lab_f(xyz[0] / cs.white[0]), fy = lab_f(xyz[1] / cs.white[1]), fz = lab_f(xyz[2] / cs.white[2]);
  const float l = 116.0f * fy - 16.0f;
  return {l, 0.01f * l * 500.0f * (fx - fy), 0.01f * l * 200.0f * (fy - fz)};
}

inline float hyab(const std::array<float, 3>& p, const std::array<float, 3>& q) {
  return std::fabs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

const ColourSpace& colour_space() {
  static const ColourSpace cs = [] {
    // sRGB to XYZ, derived from the primaries' and D65's chromaticities:
    // columns are the primaries' XYZ scaled so that RGB (1,1,1) maps to the
    // white point with Y = 1. D65 is taken at CIE 15's five-digit
    // (0.31271, 0.32902), not sRGB's rounded (0.3127, 0.3290): that is the
    // white NVIDIA's reference FLIP code uses (its XYZ matrix and white,
    // 0.9504285 / 1.0889004, are these primaries with this white exactly),
    // and the rounded one moves matrix entries by up to 1.6e-4.
    auto xyz_of = [](double x, double y) { return glm::dvec3(x / y, 1.0, (1.0 - x - y) / y); };
    const glm::dmat3 primaries(xyz_of(0.64, 0.33), xyz_of(0.30, 0.60), xyz_of(0.15, 0.06));
    const glm::dvec3 scale = glm::inverse(primaries) * xyz_of(0.31271, 0.32902);
    const glm::dmat3 to_xyz(primaries[0] * scale.x, primaries[1] * scale.y, primaries[2] * scale.z);
    const glm::dmat3 to_rgb = glm::inverse(to_xyz);
    ColourSpace out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        out.to_xyz[std::size_t(r * 3 + c)] = float(to_xyz[c][r]);
        out.to_rgb[std::size_t(r * 3 + c)] = float(to_rgb[c][r]);
      }
    }
    const glm::dvec3 white = to_xyz * glm::dvec3(1.0);
    out.white = {float(white.x), float(white.y), float(white.z)};
    out.hunt_lab_green = hunt_lab(out, 0, 1, 0);
    out.hunt_lab_blue = hunt_lab(out, 0, 0, 1);
    out.cmax = float(std::pow(double(hyab(out.hunt_lab_green, out.hunt_lab_blue)), kQc));
    return out;
  }();
  return cs;
}

// Separable 1-D kernels: taps[i] for offsets i - radius.
struct Kernel {
  int radius = 0;
  std::vector<float> taps;
};

// Rows convolved with `k`, clamping at the borders (the edge pixels repeat
// outwards): out(x,y) = sum_j k_j in(clamp(x + j - r), y).
void convolve_rows(const Plane& in, const Kernel& k, Plane& out) {
  const int w = in.width;
  parallel_bands(in.height, worker_count(in.values.size() * k.taps.size()), [&](int, int y0, int y1) {
    std::vector<float> padded(std::size_t(w + 2 * k.radius));
    for (int y = y0; y < y1; ++y) {
      const float* src = in.row(y);
      for (int i = 0; i < w + 2 * k.radius; ++i) padded[std::size_t(i)] = src[std::clamp(i - k.radius, 0, w - 1)];
      float* dst = out.row(y);
      std::fill(dst, dst + w, 0.0f);
      for (std::size_t j = 0; j < k.taps.size(); ++j) {
        const float t = k.taps[j];
        const float* p = padded.data() + j;
        for (int x = 0; x < w; ++x) dst[x] += t * p[x];
      }
    }
  });
}

// One output row of a column convolution: dst(x) = sum_j k_j in(x, clamp(y + j - r)).
inline void convolve_column_row(const Plane& in, const Kernel& k, int y, float* dst) {
  std::fill(dst, dst + in.width, 0.0f);
  for (std::size_t j = 0; j < k.taps.size(); ++j) {
    const float t = k.taps[j];
    const float* p = in.row(std::clamp(y + int(j) - k.radius, 0, in.height - 1));
    for (int x = 0; x < in.width; ++x) dst[x] += t * p[x];
  }
}

// Planes reused across the filtering of both images: each fresh 4 MB plane
// of a megapixel image costs page faults that used to dominate the run time.
struct Scratch {
  Plane rows, rows2, rows3;
  explicit Scratch(int w, int h) : rows(w, h), rows2(w, h), rows3(w, h) {}
};

// One CSF as a sum of separable Gaussian terms: weight_k (g_k x g_k), with
// the weights normalising the whole 2-D kernel to sum 1 (so a constant colour
// is left unchanged, as the paper requires of its filters). The weight is
// folded into the column kernel.
struct CsfFilter {
  std::vector<std::pair<Kernel, Kernel>> terms;  // {row kernel, weighted column kernel}
};

CsfFilter csf_filter(const Csf& csf, double ppd) {
  const int radius = flip_detail::csf_radius(ppd);
  std::vector<std::pair<double, std::vector<double>>> raw;
  double total = 0;
  for (const auto& [a, b] : {std::pair{csf.a1, csf.b1}, std::pair{csf.a2, csf.b2}}) {
    if (a == 0) continue;
    std::vector<double> g;
    double sum = 0;
    for (int i = -radius; i <= radius; ++i) {
      const double x = double(i) / ppd;  // degrees
      g.push_back(std::exp(-kPi * kPi * x * x / b));
      sum += g.back();
    }
    const double amplitude = a * std::sqrt(kPi / b);
    total += amplitude * sum * sum;
    raw.emplace_back(amplitude, std::move(g));
  }
  CsfFilter f;
  for (auto& [amplitude, g] : raw) {
    Kernel row{radius, {}}, column{radius, {}};
    for (double v : g) {
      row.taps.push_back(float(v));
      column.taps.push_back(float(v * amplitude / total));
    }
    f.terms.emplace_back(std::move(row), std::move(column));
  }
  return f;
}

// Filters `plane` in place with the CSF.
void apply_csf(Plane& plane, const CsfFilter& f, Scratch& scratch) {
  // Every term reads the unfiltered plane, so all row passes come first
  // (the CSFs have one or two terms).
  convolve_rows(plane, f.terms[0].first, scratch.rows);
  if (f.terms.size() > 1) convolve_rows(plane, f.terms[1].first, scratch.rows2);
  const std::size_t work = plane.values.size() * 2 * f.terms.front().first.taps.size();
  parallel_bands(plane.height, worker_count(work), [&](int, int y0, int y1) {
    std::vector<float> term(std::size_t(plane.width));
    for (int y = y0; y < y1; ++y) {
      float* dst = plane.row(y);
      convolve_column_row(scratch.rows, f.terms[0].second, y, dst);
      if (f.terms.size() > 1) {
        convolve_column_row(scratch.rows2, f.terms[1].second, y, term.data());
        for (int x = 0; x < plane.width; ++x) dst[x] += term[std::size_t(x)];
      }
    }
  });
}

// The feature detectors of the feature pipeline: first and second derivatives of a
// Gaussian of standard deviation sigma, each normalised so its positive
// weights sum to 1 and its negative weights to -1 (a constant gives 0 and a
// unit step at most 1). Both are separable: derivative along one axis times
// the normalised Gaussian along the other.
struct FeatureKernels {
  Kernel gauss, first, second;
};

FeatureKernels feature_kernels(double ppd) {
  const double sigma = flip_detail::feature_sigma(ppd);
  const int radius = int(std::ceil(3.0 * sigma));
  std::vector<double> g, d1, d2;
  for (int i = -radius; i <= radius; ++i) {
    const double x = double(i);
    const double gi = std::exp(-x * x / (2.0 * sigma * sigma));
    g.push_back(gi);
    d1.push_back(-x * gi);
    d2.push_back((x * x / (sigma * sigma) - 1.0) * gi);
  }
  auto normalise = [radius](const std::vector<double>& v) {
    double pos = 0, neg = 0;
    for (double t : v) (t > 0 ? pos : neg) += t;
    Kernel k{radius, {}};
    for (double t : v) k.taps.push_back(float(t > 0 ? t / pos : (neg < 0 ? t / -neg : 0.0)));
    return k;
  };
  return {normalise(g), normalise(d1), normalise(d2)};
}

struct Prepared {
  Plane yy, cx, cz;    // CSF-filtered YyCxCz
  Plane edge, point;   // feature magnitudes on luminance
};

Prepared prepare(const ImageF& image, double ppd, Scratch& scratch) {
  const ColourSpace& cs = colour_space();
  const int w = image.width, h = image.height;
  Prepared out;
  out.yy = Plane(w, h), out.cx = Plane(w, h), out.cz = Plane(w, h);
  out.edge = Plane(w, h);  // holds the luminance until the feature pass
  const int channels = image.channels;
  static const SrgbTable to_linear;
  parallel_bands(h, worker_count(std::size_t(w) * std::size_t(h) * 16), [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < w; ++x) {
        const float* p = &image.pixels[image.index(x, y)];
        const float r = to_linear(p[0]);
        const float g = to_linear(channels >= 3 ? p[1] : p[0]);
        const float b = to_linear(channels >= 3 ? p[2] : p[0]);
        const auto xyz = mul(cs.to_xyz, r, g, b);
        const float xn = xyz[0] / cs.white[0], yn = xyz[1] / cs.white[1], zn = xyz[2] / cs.white[2];
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        out.yy.values[i] = 116.0f * yn - 16.0f;
        out.cx.values[i] = 500.0f * (xn - yn);
        out.cz.values[i] = 200.0f * (yn - zn);
        out.edge.values[i] = yn;  // (Yy + 16) / 116: the achromatic channel in [0,1], for the features
      }
    }
  });

  // Features first, while out.edge still holds the unfiltered luminance:
  // rows through G, G' and G'', then each output row takes the four column
  // passes (x and y derivatives of both detectors) and keeps the magnitudes.
  const FeatureKernels fk = feature_kernels(ppd);
  convolve_rows(out.edge, fk.gauss, scratch.rows);
  convolve_rows(out.edge, fk.first, scratch.rows2);
  convolve_rows(out.edge, fk.second, scratch.rows3);
  out.point = Plane(w, h);
  parallel_bands(h, worker_count(std::size_t(w) * std::size_t(h) * 4 * fk.gauss.taps.size()), [&](int, int y0, int y1) {
    const std::size_t n = std::size_t(w);
    std::vector<float> ex(n), ey(n), px(n), py(n);
    for (int y = y0; y < y1; ++y) {
      convolve_column_row(scratch.rows2, fk.gauss, y, ex.data());
      convolve_column_row(scratch.rows, fk.first, y, ey.data());
      convolve_column_row(scratch.rows3, fk.gauss, y, px.data());
      convolve_column_row(scratch.rows, fk.second, y, py.data());
      float* edge = out.edge.row(y);
      float* point = out.point.row(y);
      for (std::size_t x = 0; x < std::size_t(w); ++x) {
        edge[x] = std::sqrt(ex[x] * ex[x] + ey[x] * ey[x]);
        point[x] = std::sqrt(px[x] * px[x] + py[x] * py[x]);
      }
    }
  });
  // Rows of a plane are all read before the column pass writes any of it, so
  // the CSF filters work in place.
  apply_csf(out.yy, csf_filter(kCsfAchromatic, ppd), scratch);
  apply_csf(out.cx, csf_filter(kCsfRedGreen, ppd), scratch);
  apply_csf(out.cz, csf_filter(kCsfBlueYellow, ppd), scratch);
  return out;
}

// Filtered YyCxCz -> linear RGB clamped to [0,1] -> Hunt-adjusted L*a*b*.
std::array<float, 3> filtered_hunt_lab(const ColourSpace& cs, float yy, float cx, float cz) {
  const float yn = (yy + 16.0f) / 116.0f;
  const float xn = cx / 500.0f + yn, zn = yn - cz / 200.0f;
  const auto rgb = mul(cs.to_rgb, xn * cs.white[0], yn * cs.white[1], zn * cs.white[2]);
  return hunt_lab(cs, std::clamp(rgb[0], 0.0f, 1.0f), std::clamp(rgb[1], 0.0f, 1.0f), std::clamp(rgb[2], 0.0f, 1.0f));
}

// The colour remapping: HyAB^qc mapped piecewise-linearly so that pc*cmax lands on pt
// and cmax on 1: small differences are spread out, large ones compressed.
float remap_colour_difference(float hyab_distance, float cmax) {
  const float d = std::pow(hyab_distance, float(kQc));
  const float pc = float(kPc), pt = float(kPt);
  const float e = d < pc * cmax ? pt / (pc * cmax) * d : pt + (d - pc * cmax) / (cmax - pc * cmax) * (1.0f - pt);
  return std::min(e, 1.0f);
}

}  // namespace

namespace flip_detail {
int csf_radius(double ppd) { return int(std::ceil(3.0 * std::sqrt(kCsfMaxB / (2.0 * kPi * kPi)) * ppd)); }
double feature_sigma(double ppd) { return 0.5 * kFeatureWidthDegrees * ppd; }
}  // namespace flip_detail

ImageF flip_error_map(const ImageF& test, const ImageF& reference, const FlipOptions& options) {
  if (test.width != reference.width || test.height != reference.height) {
    throw std::invalid_argument("FLIP: test " + std::to_string(test.width) + "x" + std::to_string(test.height) +
                                     " vs reference " + std::to_string(reference.width) + "x" +
                                     std::to_string(reference.height));
  }
  if (!(options.pixels_per_degree > 0)) {
    throw std::invalid_argument("FLIP: pixels_per_degree must be > 0, got " + std::to_string(options.pixels_per_degree));
  }
  ImageF map(test.width, test.height, 1, 0.0f);
  if (map.empty()) return map;
  Scratch scratch(test.width, test.height);
  const Prepared t = prepare(test, options.pixels_per_degree, scratch);
  const Prepared r = prepare(reference, options.pixels_per_degree, scratch);
  const ColourSpace& cs = colour_space();
  const float inv_sqrt2 = float(1.0 / std::sqrt(2.0));
  parallel_bands(test.height, worker_count(map.pixels.size() * 16), [&](int, int y0, int y1) {
    for (std::size_t i = std::size_t(y0) * std::size_t(test.width); i < std::size_t(y1) * std::size_t(test.width);
         ++i) {
      const auto lt = filtered_hunt_lab(cs, t.yy.values[i], t.cx.values[i], t.cz.values[i]);
      const auto lr = filtered_hunt_lab(cs, r.yy.values[i], r.cx.values[i], r.cz.values[i]);
      const float colour = remap_colour_difference(hyab(lt, lr), cs.cmax);
      const float feature_raw = std::max(std::fabs(t.edge.values[i] - r.edge.values[i]),
                                         std::fabs(t.point.values[i] - r.point.values[i]));
      const float feature = std::min(std::pow(inv_sqrt2 * feature_raw, float(kQf)), 1.0f);
      map.pixels[i] = std::pow(colour, 1.0f - feature);
    }
  });
  return map;
}

double flip_mean(const ImageF& map) {
  const std::size_t n = std::size_t(map.width) * std::size_t(map.height);
  if (n == 0) return 0;
  double sum = 0;
  for (std::size_t p = 0; p < n; ++p) sum += double(map.pixels[p * std::size_t(map.channels)]);
  return sum / double(n);
}

std::vector<double> flip_weighted_percentiles(const ImageF& map, const std::vector<double>& ps) {
  const std::size_t n = std::size_t(map.width) * std::size_t(map.height);
  PixelVector<float> v(n);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = map.pixels[i * std::size_t(map.channels)];
    total += double(v[i]);
  }
  std::vector<double> out(ps.size(), 0.0);
  if (n == 0 || !(total > 0)) return out;
  // Sorted in two halves on two threads, then merged: the sort is most of
  // the time of a megapixel map's percentiles, and it runs alone (the same
  // order, so the same answers, as one std::sort).
  const std::size_t half = n / 2;
  parallel_bands(2, worker_count(n), [&](int, int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      std::sort(b == 0 ? v.begin() : v.begin() + long(half), b == 0 ? v.begin() + long(half) : v.end());
    }
  });
  std::inplace_merge(v.begin(), v.begin() + long(half), v.end());
  // Each p's answer in one pass over the sorted values: the running sum
  // only grows, so the p are answered in increasing order.
  std::vector<std::size_t> order(ps.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&ps](std::size_t a, std::size_t b) { return ps[a] < ps[b]; });
  double acc = 0;
  std::size_t i = 0;
  for (std::size_t k : order) {
    const double target = std::clamp(ps[k], 0.0, 100.0) / 100.0 * total;
    while (i < n && acc < target) acc += double(v[i++]);
    out[k] = double(v[i == 0 ? 0 : i - 1]);
  }
  return out;
}

double flip_weighted_percentile(const ImageF& map, double p) { return flip_weighted_percentiles(map, {p}).front(); }

namespace {

const float kMagma[256][3] = {
#include "harness/compare/magma_table.inc"
};

// The table entry of a FLIP value: truncated, not rounded, as the reference
// FLIP code indexes its table: entry k covers [k/255, (k+1)/255), and only 1
// itself reaches 255 (NaN reads as 1).
inline int magma_index(float v) {
  v = v == v ? std::clamp(v, 0.0f, 1.0f) : 1.0f;
  return int(v * 255.0f);
}

}  // namespace

ImageF magma(const ImageF& map) {
  ImageF out(map.width, map.height, 4, 1.0f);
  for (std::size_t p = 0; p < std::size_t(map.width) * std::size_t(map.height); ++p) {
    const float* c = kMagma[magma_index(map.pixels[p * std::size_t(map.channels)])];
    for (int k = 0; k < 3; ++k) out.pixels[p * 4 + std::size_t(k)] = c[k];
  }
  return out;
}

Image8 magma_8bit(const ImageF& map) {
  // The float table through to_8bit's rounding, once.
  static const auto table = [] {
    ImageF entries(256, 1, 3);
    for (int i = 0; i < 256; ++i) {
      for (int k = 0; k < 3; ++k) entries.pixels[std::size_t(i * 3 + k)] = kMagma[i][k];
    }
    return to_8bit(entries);
  }();
  Image8 out(map.width, map.height, 3);
  for (std::size_t p = 0; p < std::size_t(map.width) * std::size_t(map.height); ++p) {
    const std::uint8_t* c = &table.pixels[std::size_t(magma_index(map.pixels[p * std::size_t(map.channels)])) * 3];
    for (std::size_t k = 0; k < 3; ++k) out.pixels[p * 3 + k] = c[k];
  }
  return out;
}

}  // namespace gooch::compare
