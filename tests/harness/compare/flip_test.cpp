// Tests of harness/compare/flip: LDR-FLIP (Andersson et al., HPG 2020) on
// synthetic images, with the expected values derived here from the paper's
// formulas (independently of flip.cpp, in double precision).
#include "harness/compare/flip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>


namespace gooch::compare {
namespace {

using Vec = std::array<double, 3>;

ImageF filled(int w, int h, float r, float g, float b) {
  ImageF image(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) image.at(x, y, 0) = r, image.at(x, y, 1) = g, image.at(x, y, 2) = b;
  }
  return image;
}

// --- the paper's colour pipeline for one constant colour, written out ---
double decode_srgb(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

using Mat = std::array<Vec, 3>;  // rows

Vec mul(const Mat& m, const Vec& c) {
  return {m[0][0] * c[0] + m[0][1] * c[1] + m[0][2] * c[2], m[1][0] * c[0] + m[1][1] * c[1] + m[1][2] * c[2],
          m[2][0] * c[0] + m[2][1] * c[1] + m[2][2] * c[2]};
}

double det(const Mat& a) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

Mat inverse(const Mat& a) {
  const double d = det(a);
  Mat out{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // inverse(i,j) = cofactor(j,i) / det
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      out[std::size_t(i)][std::size_t(j)] =
          (a[std::size_t(r0)][std::size_t(c0)] * a[std::size_t(r1)][std::size_t(c1)] -
           a[std::size_t(r0)][std::size_t(c1)] * a[std::size_t(r1)][std::size_t(c0)]) /
          d;
    }
  }
  return out;
}

// Linear sRGB -> XYZ from the Rec. 709 primaries and D65 at (0.31271,
// 0.32902), the white of NVIDIA's reference FLIP code, solved by Cramer's rule.
const Mat& rgb_to_xyz() {
  static const Mat m = [] {
    auto xyz_of = [](double x, double y) { return Vec{x / y, 1.0, (1 - x - y) / y}; };
    const Vec p[3] = {xyz_of(0.64, 0.33), xyz_of(0.30, 0.60), xyz_of(0.15, 0.06)};
    const Vec w = xyz_of(0.31271, 0.32902);
    Mat prim{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) prim[std::size_t(i)][std::size_t(j)] = p[j][std::size_t(i)];
    }
    Mat out{};
    for (int k = 0; k < 3; ++k) {
      Mat a = prim;
      for (int i = 0; i < 3; ++i) a[std::size_t(i)][std::size_t(k)] = w[std::size_t(i)];
      const double scale = det(a) / det(prim);
      for (int i = 0; i < 3; ++i) out[std::size_t(i)][std::size_t(k)] = prim[std::size_t(i)][std::size_t(k)] * scale;
    }
    return out;
  }();
  return m;
}

Vec linear_to_xyz(const Vec& c) { return mul(rgb_to_xyz(), c); }

Vec hunt_lab(const Vec& linear_rgb) {
  const Vec white = linear_to_xyz({1, 1, 1});
  const Vec xyz = linear_to_xyz(linear_rgb);
  auto f = [](double t) {
    const double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(xyz[0] / white[0]), fy = f(xyz[1] / white[1]), fz = f(xyz[2] / white[2]);
  const double l = 116 * fy - 16;
  return {l, 0.01 * l * 500 * (fx - fy), 0.01 * l * 200 * (fy - fz)};
}

double hyab(const Vec& p, const Vec& q) { return std::fabs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]); }

// The colour error of two constant sRGB colours far from any edge: the CSF
// filters leave constants unchanged and the feature terms vanish, so FLIP
// reduces to the remapped HyAB distance of the paper's colour pipeline.
double expected_constant_flip(const Vec& srgb_a, const Vec& srgb_b, bool* below_knee) {
  const double qc = 0.7, pc = 0.4, pt = 0.95;
  const Vec la = hunt_lab({decode_srgb(srgb_a[0]), decode_srgb(srgb_a[1]), decode_srgb(srgb_a[2])});
  const Vec lb = hunt_lab({decode_srgb(srgb_b[0]), decode_srgb(srgb_b[1]), decode_srgb(srgb_b[2])});
  const double cmax = std::pow(hyab(hunt_lab({0, 1, 0}), hunt_lab({0, 0, 1})), qc);
  const double d = std::pow(hyab(la, lb), qc);
  *below_knee = d < pc * cmax;
  return *below_knee ? pt / (pc * cmax) * d : pt + (d - pc * cmax) / (cmax - pc * cmax) * (1 - pt);
}

TEST(Flip, IdenticalImagesGiveZero) {
  ImageF a = filled(40, 30, 0.3f, 0.6f, 0.9f);
  for (int x = 0; x < 40; ++x) a.at(x, 12, 0) = 1.0f;  // some structure
  const ImageF map = flip_error_map(a, a);
  EXPECT_EQ(map.channels, 1);
  EXPECT_EQ(map.width, 40);
  EXPECT_EQ(*std::max_element(map.pixels.begin(), map.pixels.end()), 0.0f);
  EXPECT_EQ(flip_mean(map), 0.0);
}

TEST(Flip, UniformColourPairIsTheRemappedHyabDistance) {
  struct Pair {
    Vec a, b;
  };
  bool saw_below = false, saw_above = false;
  for (const Pair& p : {Pair{{0.5, 0.5, 0.5}, {0.52, 0.5, 0.49}}, Pair{{0.8, 0.2, 0.3}, {0.3, 0.6, 0.5}},
                        Pair{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}}}) {
    bool below = false;
    const double expected = expected_constant_flip(p.a, p.b, &below);
    (below ? saw_below : saw_above) = true;
    const ImageF a = filled(24, 24, float(p.a[0]), float(p.a[1]), float(p.a[2]));
    const ImageF b = filled(24, 24, float(p.b[0]), float(p.b[1]), float(p.b[2]));
    const ImageF map = flip_error_map(a, b);
    for (int y : {0, 11, 23}) {
      for (int x : {0, 12, 23}) EXPECT_NEAR(map.at(x, y), expected, 2e-4) << "pixel " << x << "," << y;
    }
  }
  // Both branches of the piecewise remapping were exercised.
  EXPECT_TRUE(saw_below);
  EXPECT_TRUE(saw_above);
}

TEST(Flip, SharpLuminanceStepScoresHigherThanTheBlurredStep) {
  const int w = 64, h = 16;
  const ImageF reference = filled(w, h, 0.2f, 0.2f, 0.2f);
  ImageF sharp = reference, blurred = reference;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float s = x >= 32 ? 0.8f : 0.2f;
      const float ramp = 0.2f + 0.6f * std::clamp(float(x - 24) / 16.0f, 0.0f, 1.0f);  // the same step over 16 px
      for (int c = 0; c < 3; ++c) sharp.at(x, y, c) = s, blurred.at(x, y, c) = ramp;
    }
  }
  // The step's neighbourhood (columns 28..35): the sharp step carries more
  // edge and point energy, so its feature term raises the error there above
  // the blurred step's, and above its own far-field error (column 60, where
  // only the colour difference counts).
  const ImageF m_sharp = flip_error_map(sharp, reference), m_blur = flip_error_map(blurred, reference);
  float max_sharp = 0, max_blur = 0;
  for (int x = 28; x < 36; ++x) {
    max_sharp = std::max(max_sharp, m_sharp.at(x, 8));
    max_blur = std::max(max_blur, m_blur.at(x, 8));
  }
  EXPECT_GT(max_sharp, max_blur);
  EXPECT_GT(max_sharp, m_sharp.at(60, 8));
  EXPECT_NEAR(m_sharp.at(60, 8), m_blur.at(60, 8), 1e-6);  // far from both edges the two agree
}

TEST(Flip, SymmetricInItsArguments) {
  // The colour pipeline compares through HyAB and the feature pipeline
  // through |magnitude_ref - magnitude_test|: both are symmetric, so the
  // whole metric is.
  const int w = 48, h = 40;
  ImageF a(w, h, 4, 1.0f), b(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        a.at(x, y, c) = float((x * 7 + y * 3 + c * 11) % 17) / 16.0f;
        b.at(x, y, c) = float((x * 5 + y * 13 + c * 3) % 19) / 18.0f;
      }
    }
  }
  const ImageF ab = flip_error_map(a, b), ba = flip_error_map(b, a);
  for (std::size_t i = 0; i < ab.pixels.size(); ++i) ASSERT_FLOAT_EQ(ab.pixels[i], ba.pixels[i]) << i;
  EXPECT_GT(flip_mean(ab), 0.0);
}

TEST(Flip, KernelSizesFollowThePaper) {
  // r = ceil(3 sqrt(b_max / (2 pi^2)) ppd) with b_max = 0.04 (the Cz CSF).
  const double pi = 3.14159265358979323846;
  EXPECT_EQ(flip_detail::csf_radius(67.0), int(std::ceil(3 * std::sqrt(0.04 / (2 * pi * pi)) * 67.0)));
  EXPECT_DOUBLE_EQ(flip_detail::feature_sigma(67.0), 0.5 * 0.082 * 67.0);
}

TEST(Flip, SizesThatDifferThrow) {
  EXPECT_THROW(flip_error_map(filled(4, 4, 0, 0, 0), filled(5, 4, 0, 0, 0)), std::invalid_argument);
}

TEST(Flip, WeightedPercentileWeighsValuesByTheirSize) {
  ImageF map(5, 1, 1, 0.0f);
  map.pixels = {1, 1, 6, 1, 1};  // total 10
  EXPECT_DOUBLE_EQ(flip_mean(map), 2.0);
  // Values <= 1 hold 4/10 of the error; the 50th weighted percentile is the 6
  // (the unweighted median would be 1).
  EXPECT_DOUBLE_EQ(flip_weighted_percentile(map, 40.0), 1.0);
  EXPECT_DOUBLE_EQ(flip_weighted_percentile(map, 50.0), 6.0);
  EXPECT_DOUBLE_EQ(flip_weighted_percentile(map, 100.0), 6.0);
  EXPECT_DOUBLE_EQ(flip_weighted_percentile(ImageF(3, 3, 1, 0.0f), 95.0), 0.0);
}

TEST(Flip, MagmaEndpointsAreMatplotlibs) {
  ImageF map(2, 1, 1, 0.0f);
  map.pixels = {0.0f, 1.0f};
  const ImageF rgb = magma(map);
  EXPECT_EQ(rgb.channels, 4);
  EXPECT_FLOAT_EQ(rgb.at(0, 0, 0), 0.001462f);
  EXPECT_FLOAT_EQ(rgb.at(0, 0, 2), 0.013866f);
  EXPECT_FLOAT_EQ(rgb.at(1, 0, 0), 0.987053f);
  EXPECT_FLOAT_EQ(rgb.at(1, 0, 1), 0.991438f);
  EXPECT_FLOAT_EQ(rgb.at(1, 0, 3), 1.0f);
}

TEST(Flip, ColourSpaceIsTheReferenceCodes) {
  // NVIDIA's reference code normalises by D65 = (0.950428545377181, 1,
  // 1.088900370798128), which is what the primaries above give for RGB (1,1,1).
  const Vec white = linear_to_xyz({1, 1, 1});
  EXPECT_NEAR(white[0], 0.950428545377181, 1e-12);
  EXPECT_NEAR(white[1], 1.0, 1e-12);
  EXPECT_NEAR(white[2], 1.088900370798128, 1e-12);
}

TEST(Flip, DefaultObserverIsTheReferenceCodes) {
  // ppd = distance * (pixels / width) * pi / 180 for a 0.7 m wide, 3840 px
  // monitor at 0.7 m.
  const double pi = 3.14159265358979323846;
  EXPECT_DOUBLE_EQ(FlipOptions{}.pixels_per_degree, 0.7 * (3840.0 / 0.7) * pi / 180.0);
  EXPECT_EQ(flip_detail::csf_radius(FlipOptions{}.pixels_per_degree), 10);
  EXPECT_EQ(int(std::ceil(3 * flip_detail::feature_sigma(FlipOptions{}.pixels_per_degree))), 9);
}

// The whole pipeline on images that are constant down each column, computed
// here in double precision with the reference code's un-separated 2-D kernels
// (a column-constant image turns each 2-D convolution into a 1-D one whose
// taps are the kernel's column sums, with clamp-to-edge borders in x):
//   CSF: sum over k of a_k sqrt(pi/b_k) exp(-pi^2 (x^2+y^2) / b_k), x, y in
//        degrees, on a (2r+1)^2 grid, r = ceil(3 sqrt(b_max/(2 pi^2)) ppd),
//        normalised to sum 1 per channel; then YyCxCz -> XYZ -> linear RGB
//        clamped to [0,1] -> Hunt-adjusted L*a*b*, HyAB, remapped.
//   features: on (Yy + 16) / 116 of the unfiltered image, -x G and
//        (x^2/s^2 - 1) G (and their y versions) with G the 2-D Gaussian,
//        s = 0.5 * 0.082 * ppd, radius ceil(3 s), positive taps normalised to
//        sum 1 and negative ones to -1; dEf = (max(|edge diff|, |point
//        diff|) / sqrt 2)^0.5; dE = dEc^(1 - dEf).
TEST(Flip, ColumnImagesMatchTheReferencePipelineWrittenOut) {
  const double pi = 3.14159265358979323846;
  const double ppd = FlipOptions{}.pixels_per_degree;
  const int w = 56, h = 3;
  auto column_colour = [](int step, const Vec& left, const Vec& right) {
    return [=](int x) { return x < step ? left : right; };
  };
  const auto test_col = column_colour(27, {0.2, 0.3, 0.6}, {0.8, 0.7, 0.1});
  const auto ref_col = column_colour(30, {0.25, 0.3, 0.55}, {0.7, 0.75, 0.2});

  const Vec white = linear_to_xyz({1, 1, 1});
  const Mat to_rgb = inverse(rgb_to_xyz());
  auto clamp_x = [w](int x) { return std::clamp(x, 0, w - 1); };

  // Column sums of the normalised 2-D CSF kernels, per channel.
  const double a1[3] = {1, 1, 34.1}, b1[3] = {0.0047, 0.0053, 0.04}, a2[3] = {0, 0, 13.5}, b2[3] = {1e-5, 1e-5, 0.025};
  const int rc = int(std::ceil(3 * std::sqrt(0.04 / (2 * pi * pi)) * ppd));
  std::array<std::vector<double>, 3> csf;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> col(std::size_t(2 * rc + 1), 0.0);
    double total = 0;
    for (int i = -rc; i <= rc; ++i) {
      for (int j = -rc; j <= rc; ++j) {
        const double d2 = (double(i) * i + double(j) * j) / (ppd * ppd);
        const double v = a1[c] * std::sqrt(pi / b1[c]) * std::exp(-pi * pi * d2 / b1[c]) +
                         a2[c] * std::sqrt(pi / b2[c]) * std::exp(-pi * pi * d2 / b2[c]);
        col[std::size_t(i + rc)] += v;
        total += v;
      }
    }
    for (double& v : col) v /= total;
    csf[std::size_t(c)] = col;
  }

  // Column sums of the four normalised 2-D feature kernels: edge x, edge y,
  // point x, point y.
  const double s = 0.5 * 0.082 * ppd;
  const int rf = int(std::ceil(3 * s));
  std::array<std::vector<double>, 4> feat;
  for (int k = 0; k < 4; ++k) {
    std::vector<double> raw;
    double pos = 0, neg = 0;
    for (int j = -rf; j <= rf; ++j) {
      for (int i = -rf; i <= rf; ++i) {
        const double g = std::exp(-(double(i) * i + double(j) * j) / (2 * s * s));
        const double t = k == 0   ? -i * g
                         : k == 1 ? -j * g
                         : k == 2 ? (i * i / (s * s) - 1) * g
                                  : (j * j / (s * s) - 1) * g;
        raw.push_back(t);
        (t > 0 ? pos : neg) += t;
      }
    }
    std::vector<double> col(std::size_t(2 * rf + 1), 0.0);
    std::size_t n = 0;
    for (int j = -rf; j <= rf; ++j) {
      for (int i = -rf; i <= rf; ++i, ++n) col[std::size_t(i + rf)] += raw[n] > 0 ? raw[n] / pos : raw[n] / -neg;
    }
    feat[std::size_t(k)] = col;
  }

  struct Column {
    Vec lab;            // Hunt-adjusted L*a*b* after the CSF
    double edge, point; // feature magnitudes
  };
  auto pipeline = [&](const std::function<Vec(int)>& srgb_of) {
    std::vector<Vec> ycc(static_cast<std::size_t>(w));
    std::vector<double> lum(static_cast<std::size_t>(w));
    for (int x = 0; x < w; ++x) {
      const Vec srgb = srgb_of(x);
      const Vec xyz = linear_to_xyz({decode_srgb(srgb[0]), decode_srgb(srgb[1]), decode_srgb(srgb[2])});
      const double xn = xyz[0] / white[0], yn = xyz[1] / white[1], zn = xyz[2] / white[2];
      ycc[std::size_t(x)] = {116 * yn - 16, 500 * (xn - yn), 200 * (yn - zn)};
      lum[std::size_t(x)] = yn;
    }
    std::vector<Column> out(static_cast<std::size_t>(w));
    for (int x = 0; x < w; ++x) {
      Vec f{};
      for (int c = 0; c < 3; ++c) {
        for (int i = -rc; i <= rc; ++i) {
          const std::size_t src = std::size_t(clamp_x(x + i));
          f[std::size_t(c)] += csf[std::size_t(c)][std::size_t(i + rc)] * ycc[src][std::size_t(c)];
        }
      }
      const double yn = (f[0] + 16) / 116, xn = f[1] / 500 + yn, zn = yn - f[2] / 200;
      Vec rgb = mul(to_rgb, {xn * white[0], yn * white[1], zn * white[2]});
      for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
      std::array<double, 4> r{};
      for (int k = 0; k < 4; ++k) {
        for (int i = -rf; i <= rf; ++i) {
          r[std::size_t(k)] += feat[std::size_t(k)][std::size_t(i + rf)] * lum[std::size_t(clamp_x(x + i))];
        }
      }
      out[std::size_t(x)] = {hunt_lab(rgb), std::hypot(r[0], r[1]), std::hypot(r[2], r[3])};
    }
    return out;
  };
  const std::vector<Column> ct = pipeline(test_col), cr = pipeline(ref_col);

  ImageF test(w, h, 4, 1.0f), reference(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        test.at(x, y, c) = float(test_col(x)[std::size_t(c)]);
        reference.at(x, y, c) = float(ref_col(x)[std::size_t(c)]);
      }
    }
  }
  const ImageF map = flip_error_map(test, reference);

  const double qc = 0.7, pc = 0.4, pt = 0.95, qf = 0.5;
  const double cmax = std::pow(hyab(hunt_lab({0, 1, 0}), hunt_lab({0, 0, 1})), qc);
  double peak_feature = 0;
  for (int x = 0; x < w; ++x) {
    const Column &t = ct[std::size_t(x)], &r = cr[std::size_t(x)];
    const double d = std::pow(hyab(t.lab, r.lab), qc);
    const double colour = d < pc * cmax ? pt / (pc * cmax) * d : pt + (d - pc * cmax) / (cmax - pc * cmax) * (1 - pt);
    const double raw = std::max(std::fabs(t.edge - r.edge), std::fabs(t.point - r.point));
    const double feature = std::pow(raw / std::sqrt(2.0), qf);
    peak_feature = std::max(peak_feature, feature);
    const double expected = std::pow(colour, 1 - feature);
    for (int y = 0; y < h; ++y) EXPECT_NEAR(map.at(x, y), expected, 2e-4) << "pixel " << x << "," << y;
  }
  EXPECT_GT(peak_feature, 0.3);  // the steps do exercise the feature pipeline
}

TEST(Flip, MagmaTruncatesToItsEntry) {
  // Entry floor(255 v): 127.5/255 and 127.2/255 share entry 127, 128.2/255
  // is entry 128 (rounding would put 127.5/255 with 128.2/255 instead).
  ImageF map(3, 1, 1, 0.0f);
  map.pixels = {127.5f / 255.0f, 127.2f / 255.0f, 128.2f / 255.0f};
  const ImageF rgb = magma(map);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(rgb.at(0, 0, c), rgb.at(1, 0, c));
  }
  EXPECT_NE(rgb.at(0, 0, 0), rgb.at(2, 0, 0));
}

// The map's PNG is 8-bit RGB made straight from the table: every entry,
// the clamped ends and NaN give what rounding the float map would.
TEST(Flip, MagmaEightBitIsTheFloatMapRounded) {
  ImageF map(256 + 4, 1, 1, 0.0f);
  for (int k = 0; k < 256; ++k) map.pixels[std::size_t(k)] = (float(k) + 0.5f) / 255.0f;
  map.pixels[256] = -0.25f;
  map.pixels[257] = 1.0f;
  map.pixels[258] = 7.0f;
  map.pixels[259] = std::numeric_limits<float>::quiet_NaN();
  const Image8 rgb = magma_8bit(map);
  const Image8 rounded = to_8bit(magma(map));
  ASSERT_EQ(rgb.channels, 3);
  ASSERT_EQ(rgb.width, map.width);
  std::set<int> colours;
  for (int x = 0; x < map.width; ++x) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(int(rgb.at(x, 0, c)), int(rounded.at(x, 0, c))) << "pixel " << x << " channel " << c;
    colours.insert(rgb.at(x, 0, 0) << 16 | rgb.at(x, 0, 1) << 8 | rgb.at(x, 0, 2));
  }
  EXPECT_GT(colours.size(), 240u);  // the entries differ: the table was read, not one colour
  EXPECT_EQ(int(rgb.at(259, 0, 0)), int(rgb.at(257, 0, 0)));  // NaN reads as 1
}

// Timing printed for the record; no wall-clock assertion.
TEST(Flip, Megapixel) {
  const int n = 1024;
  ImageF a(n, n, 4, 1.0f), b(n, n, 4, 1.0f);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      for (int c = 0; c < 3; ++c) {
        a.at(x, y, c) = float((x ^ y) & 255) / 255.0f;
        b.at(x, y, c) = float(((x + 1) ^ y) & 255) / 255.0f;
      }
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const ImageF map = flip_error_map(a, b);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double mean = flip_mean(map);
  EXPECT_GT(mean, 0.0);
  EXPECT_LE(*std::max_element(map.pixels.begin(), map.pixels.end()), 1.0f);
  std::printf("flip_error_map: %dx%d in %.3f s (mean %.4f)\n", n, n, s, mean);
}

}  // namespace
}  // namespace gooch::compare
