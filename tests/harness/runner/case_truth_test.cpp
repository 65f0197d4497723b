// What the truth knows per pixel (harness/runner/case_truth.h): the region
// map of a case, and where a failing render's pixels lie in it.
#include <gtest/gtest.h>

#include "harness/runner/case_truth.h"
#include "harness/suite/suite_file.h"
#include "models/procedural.h"

namespace gooch::runner {
namespace {

TEST(TruthRegions, FailingPixelsAreCountedAndWeighedByRegion) {
  // Four pixels in a row: lit, lit, dark, highlight; three fail.
  ImageF regions(4, 1, 4), mask(4, 1, 4), actual(4, 1, 4), expected(4, 1, 4);
  const TruthRegion r[4] = {TruthRegion::lit, TruthRegion::lit, TruthRegion::dark, TruthRegion::highlight};
  const bool fails[4] = {true, false, true, true};
  const float error[4] = {0.1f, 0.0f, 0.3f, 0.6f};
  for (int x = 0; x < 4; ++x) {
    regions.at(x, 0, 0) = float(int(r[x]));
    mask.at(x, 0, 0) = fails[x] ? 1.0f : 0.0f;
    actual.at(x, 0, 1) = error[x];
  }
  EXPECT_EQ(failing_regions(regions, mask, actual, expected),
            "fails on the highlight (ks (r.v)^p >= 1/255): 33% of failing pixels, 60% of their error; "
            "dark side (l.n <= 0) 33%, 30%; lit side (l.n > 0) 33%, 10%");
  // A differing pixel that a shift matched (grey in the mask) does not count.
  mask.at(3, 0, 0) = mask.at(3, 0, 1) = mask.at(3, 0, 2) = 0.5f;
  EXPECT_EQ(failing_regions(regions, mask, actual, expected).rfind("fails on the dark side (l.n <= 0): 50%", 0), 0u);
  ImageF none(4, 1, 4);
  EXPECT_EQ(failing_regions(regions, none, actual, expected), "");
}

TEST(TruthRegions, TheMapOfASphereHasEachRegionWhereTheModelPutsIt) {
  const suite::Suite s = suite::parse_suite(
      "[[case]]\nname = \"c\"\nresolution = 64\nsamples = 1\nmodel = { procedural = \"sphere\", tessellation = 6 }\n"
      "lighting = { model = \"gooch\" }\n",
      "/tmp/regions/suite.toml");
  const suite::CaseSpec& spec = s.cases[0];
  const models::Mesh mesh = models::make_procedural("sphere", suite::procedural_params(spec.model));
  TruthSettings settings;
  settings.spp = 1;
  const ImageF regions = render_case_regions(spec, mesh, nullptr, settings);
  std::array<int, kRegionCount> count{};
  for (int y = 0; y < regions.height; ++y) {
    for (int x = 0; x < regions.width; ++x) ++count[std::size_t(std::lround(regions.at(x, y, 0)))];
  }
  for (int i = 0; i < kRegionCount - 1; ++i) EXPECT_GT(count[std::size_t(i)], 0) << region_name(TruthRegion(i));
  EXPECT_EQ(count[std::size_t(TruthRegion::lines)], 0);
  // The paper's light is up and to the right: just above-right of the centre is lit (the highlight lies
  // further out), below-left dark.
  EXPECT_EQ(TruthRegion(std::lround(regions.at(34, 28, 0))), TruthRegion::lit);
  EXPECT_EQ(TruthRegion(std::lround(regions.at(20, 44, 0))), TruthRegion::dark);
  EXPECT_EQ(TruthRegion(std::lround(regions.at(0, 0, 0))), TruthRegion::background);
}

}  // namespace
}  // namespace gooch::runner
