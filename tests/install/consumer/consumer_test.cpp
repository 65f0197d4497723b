// The installed package used as a consumer would: images made in memory,
// written with gooch::image_io, checked with EXPECT_IMAGE_MATCHES. The
// Matching* tests must pass; the Differing* ones must fail, printing the
// metrics and writing the images (tests/install/consumer_test.cmake runs
// each half and checks both).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "harness/compare/image_compare.h"
#include "harness/image_io/image_io.h"
#include "harness/testing/image_expectations.h"

namespace {

gooch::ImageF frame(int dx) {
  gooch::ImageF image(32, 24, 4, 1.0f);
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 32; ++x) {
      const bool box = x - dx >= 8 && x - dx < 20 && y >= 6 && y < 18;
      image.at(x, y, 0) = box ? 0.9f : 0.2f;
      image.at(x, y, 1) = box ? 0.5f : 0.2f;
      image.at(x, y, 2) = box ? 0.1f : 0.4f;
    }
  }
  return image;
}

std::string reference() {
  const char* dir = std::getenv("CONSUMER_WORK");
  const std::string path = std::string(dir ? dir : ".") + "/reference.png";
  gooch::write_image(path, frame(0));
  return path;
}

TEST(Matching, SameImagePasses) { EXPECT_IMAGE_MATCHES(frame(0), reference(), gooch::compare::Tolerance{}); }

TEST(Matching, OnePixelShiftPassesWithShiftRadiusOne) {
  gooch::compare::Tolerance tolerance;
  tolerance.shift_radius = 1;
  ASSERT_IMAGE_MATCHES(frame(1), reference(), tolerance);
}

TEST(Matching, FileAgainstFile) {
  const std::string actual = std::string(std::getenv("CONSUMER_WORK") ? std::getenv("CONSUMER_WORK") : ".") +
                             "/actual.png";
  gooch::write_image(actual, frame(0));
  EXPECT_IMAGE_FILE_MATCHES(actual, reference(), gooch::compare::Tolerance{});
}

// EXR goes through the installed OpenImageIO module, found where
// find_package(gooch) found the package (consumer_test.cmake runs this with
// the prefix moved and the build tree hidden, and once with the prefix's
// module gone, when it must fail).
TEST(Matching, ExrThroughTheInstalledModule) {
  const std::string exr = std::string(std::getenv("CONSUMER_WORK") ? std::getenv("CONSUMER_WORK") : ".") +
                          "/frame.exr";
  gooch::WriteOptions f32;
  f32.depth = gooch::PixelDepth::f32;
  gooch::write_image(exr, gooch::to_float(gooch::to_8bit(frame(0))), f32);
  EXPECT_IMAGE_FILE_MATCHES(exr, reference(), gooch::compare::Tolerance{});
}

TEST(Differing, OnePixelShiftFailsWithoutShiftRadius) {
  EXPECT_IMAGE_MATCHES(frame(1), reference(), gooch::compare::Tolerance{});
}

}  // namespace
