// SIG98 Fig. 6 as a display shows it, measured on images gooch writes: the
// paper suite's linear-light tone keeps CIE L* within 2 over the visible
// surface while its hue runs from blue to yellow; the display-value tone
// keeps its luma (Rec. 709 weights of the display values) instead, and its L*
// is a ramp. The masks and the L* measure are those of `gooch figures`.
#include "harness/runner/figure_measures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "harness/image_io/image_io.h"
#include "harness/suite/suite_file.h"
#include "lighting/colour.h"
#include "lighting/tone.h"
#include "tests/support/gl_test.h"

namespace gooch::runner {
namespace {

namespace fs = std::filesystem;

TEST(FigureMeasures, LightnessRangeOverAMask) {
  ImageF image(2, 2, 4, 1.0f);
  for (int c = 0; c < 3; ++c) image.at(1, 0, c) = 0.5f;  // sRGB mid-grey: L* 53.39
  image.at(0, 1, 0) = 0.0f;
  const LightnessRange r = lightness_range(image, {0, 1, 1, 0});
  EXPECT_EQ(r.pixels, 2u);
  EXPECT_NEAR(r.min, lighting::display_lightness({0.5, 0.5, 0.5}), 1e-9);
  EXPECT_NEAR(r.min, 53.39, 0.01);
  EXPECT_NEAR(r.max, lighting::display_lightness({0.0, 1.0, 1.0}), 1e-9);
  EXPECT_EQ(describe(lightness_range(image, {0, 0, 0, 0})), "L*: no surface pixels");
  EXPECT_EQ(describe(r), "L* 53.4 to 91.1");
}

class GlFigureMeasures : public testing::GlTest {
 protected:
  // The case rendered, written as the figures write it and read back, and
  // the mask of its surface pixels.
  struct Written {
    ImageF image;
    std::vector<std::uint8_t> mask;
    std::size_t surface = 0;
  };
  Written render_written(const std::string& case_name) {
    const suite::Suite paper = suite::load_suite(fs::path(GOOCH_SOURCE_DIR) / "references" / "paper");
    const suite::CaseSpec* c = paper.find(case_name);
    EXPECT_NE(c, nullptr) << case_name;
    if (!c) return {};
    GlCaseRenderer renderer(*context);
    const ImageF rendered = renderer.render(*c);
    const fs::path dir = fs::temp_directory_path() / ("gooch-figure-measures-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const std::string file = (dir / (case_name + ".png")).string();
    write_image(file, rendered);
    Written w{read_image(file), surface_pixels(renderer, *c, rendered), 0};
    fs::remove_all(dir);
    for (std::uint8_t m : w.mask) w.surface += m;
    return w;
  }
};

TEST_F(GlFigureMeasures, LinearLightToneHasFlatLightnessOnTheWrittenPng) {
  for (const char* name : {"sphere-tone-linear", "part-tone-linear"}) {
    const Written w = render_written(name);
    // The mask is most of the object: at 384x384 the sphere covers about
    // 60k pixels; lines and antialiased rims are out.
    EXPECT_GT(w.surface, 20000u) << name;
    const LightnessRange r = lightness_range(w.image, w.mask);
    EXPECT_LE(r.range(), 2.0) << name << ": " << describe(r);
    std::printf("%s: %s over %zu surface pixels\n", name, describe(r).c_str(), r.pixels);
  }
}

TEST_F(GlFigureMeasures, LinearLightToneRunsFromBlueToYellow) {
  // Blue (0,0,1) and the yellow of equal luminance, (0.078, 0.078, 0)
  // linear, encoded (0.31, 0.31, 0): mixed as light they pass through grey
  // where t * 0.078 = (1 - t), t = 0.93, so yellow hues hold a crescent at
  // the lit rim and the rest shades from blue towards grey.
  const Written w = render_written("sphere-tone-linear");
  double bluest = 0.0, yellowest = 0.0;
  std::size_t yellow = 0;
  for (int y = 0; y < w.image.height; ++y) {
    for (int x = 0; x < w.image.width; ++x) {
      if (!w.mask[std::size_t(y) * std::size_t(w.image.width) + std::size_t(x)]) continue;
      const double r = w.image.at(x, y, 0), g = w.image.at(x, y, 1), b = w.image.at(x, y, 2);
      EXPECT_LE(std::abs(r - g), 1.0 / 255.0 + 1e-6) << "the tone has no red-green difference";
      bluest = std::max(bluest, b - r);
      yellowest = std::max(yellowest, r - b);
      if (r > b) ++yellow;
    }
  }
  EXPECT_GT(bluest, 0.8);     // near (0, 0, 1) towards the unlit rim
  EXPECT_GT(yellowest, 0.08); // yellow hues (red = green > blue) towards the lit rim
  EXPECT_GT(yellow, 200u);
  std::printf("sphere-tone-linear: blue - red up to %.3f, red - blue up to %.3f, %zu yellow-hued pixels of %zu\n",
              bluest, yellowest, yellow, w.surface);
}

TEST_F(GlFigureMeasures, DisplayValueToneKeepsItsLumaAndShowsALightnessRamp) {
  const Written w = render_written("sphere-tone");
  EXPECT_GT(w.surface, 20000u);
  // y = 0.07 with b from y: luma 0.9278 * 0.07 everywhere, to 8-bit
  // rounding (half a step a channel; the weights sum to 1).
  const double luma = lighting::kRec709YellowLuminance * 0.07;
  double lo = 1.0, hi = 0.0;
  for (int y = 0; y < w.image.height; ++y) {
    for (int x = 0; x < w.image.width; ++x) {
      if (!w.mask[std::size_t(y) * std::size_t(w.image.width) + std::size_t(x)]) continue;
      const double l = lighting::rec709_luminance({w.image.at(x, y, 0), w.image.at(x, y, 1), w.image.at(x, y, 2)});
      lo = std::min(lo, l), hi = std::max(hi, l);
    }
  }
  EXPECT_GE(lo, luma - 0.5 / 255.0 - 1e-6);
  EXPECT_LE(hi, luma + 0.5 / 255.0 + 1e-6);
  const LightnessRange r = lightness_range(w.image, w.mask);
  EXPECT_GT(r.range(), 10.0) << describe(r);  // what issue 16 found: L* 6 to 24 on a display
  std::printf("sphere-tone: luma %.4f to %.4f, %s\n", lo, hi, describe(r).c_str());
}

}  // namespace
}  // namespace gooch::runner
