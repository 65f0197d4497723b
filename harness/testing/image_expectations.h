#pragma once
// gooch's comparison in other people's GoogleTest tests:
//
//   #include <harness/testing/image_expectations.h>   // find_package(gooch), link gooch::testing
//   gooch::compare::Tolerance tolerance;          // the suite's fields and defaults
//   tolerance.shift_radius = 1;
//   EXPECT_IMAGE_MATCHES(rendered, "golden/frame.png", tolerance);       // an in-memory gooch::ImageF
//   ASSERT_IMAGE_FILE_MATCHES("out/frame.png", "golden/frame.png", tolerance);  // a file
//
// The pass rule is check's (harness/compare/image_compare.h): every channel,
// alpha included; warn passes. On failure the message carries the metrics
// as `gooch compare` prints them (mean, RMS, PSNR, the largest difference
// with its pixel and channel, pixels over the threshold before and after the
// shift test, FLIP mean and weighted percentiles, the verdict and why), and
// the actual image, the reference, the amplified difference, the error mask
// and the FLIP map (magma) are written as PNGs into the output
// folder (image_output_folder()), named after the test, and listed in the
// message. A reference that is missing or unreadable fails the same way,
// with the actual image written so that it can become the reference.
//
// Images are read as gooch reads them (harness/image_io/image_io.h): PNG 8
// or 16 bit directly; EXR, TIFF, ... through OpenImageIO's module.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "harness/compare/image_compare.h"
#include "harness/image/image.h"

namespace gooch::testing {

// Where failures write their images: $GOOCH_TEST_IMAGE_DIR when set; else
// the folder of GoogleTest's --gtest_output=xml:PATH report when given;
// else <GoogleTest's TempDir()>/gooch-images.
std::filesystem::path image_output_folder();

// GoogleTest predicate-formatters (EXPECT_PRED_FORMAT3) behind the macros.
::testing::AssertionResult ImageMatches(const char* actual_text, const char* reference_text,
                                        const char* tolerance_text, const ImageF& actual,
                                        const std::string& reference_path, const compare::Tolerance& tolerance);
::testing::AssertionResult ImageFileMatches(const char* actual_text, const char* reference_text,
                                            const char* tolerance_text, const std::string& actual_path,
                                            const std::string& reference_path,
                                            const compare::Tolerance& tolerance);

}  // namespace gooch::testing

#define EXPECT_IMAGE_MATCHES(actual, reference_path, tolerance) \
  EXPECT_PRED_FORMAT3(::gooch::testing::ImageMatches, actual, reference_path, tolerance)
#define ASSERT_IMAGE_MATCHES(actual, reference_path, tolerance) \
  ASSERT_PRED_FORMAT3(::gooch::testing::ImageMatches, actual, reference_path, tolerance)
#define EXPECT_IMAGE_FILE_MATCHES(actual_path, reference_path, tolerance) \
  EXPECT_PRED_FORMAT3(::gooch::testing::ImageFileMatches, actual_path, reference_path, tolerance)
#define ASSERT_IMAGE_FILE_MATCHES(actual_path, reference_path, tolerance) \
  ASSERT_PRED_FORMAT3(::gooch::testing::ImageFileMatches, actual_path, reference_path, tolerance)
