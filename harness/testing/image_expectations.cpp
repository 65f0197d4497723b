#include "harness/testing/image_expectations.h"

#include <cstdlib>
#include <optional>
#include <vector>

#include "harness/compare/flip.h"
#include "harness/compare/summary.h"
#include "harness/core/error.h"
#include "harness/core/paths.h"
#include "harness/image_io/image_io.h"

namespace gooch::testing {

namespace fs = std::filesystem;

namespace {

// "Suite.Name" of the running test, or "image" outside one.
std::string test_name() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "image";
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  return name;
}

// The files of one failure: <folder>/<Suite.Name>-<n>.<role>.png, n
// counting the comparisons of the test, so that two failing expectations in
// one test keep their images apart.
class FailureFiles {
 public:
  FailureFiles() {
    static std::string last_test;
    static int count = 0;
    const std::string name = test_name();
    count = name == last_test ? count + 1 : 1;
    last_test = name;
    folder_ = image_output_folder();
    stem_ = file_stem(name + "-" + std::to_string(count));
  }
  // Writes `image` as <role>.png; returns a line for the message (or why not).
  std::string write(const char* role, const ImageF& image) {
    const fs::path path = folder_ / (stem_ + "." + role + ".png");
    try {
      std::error_code ec;
      fs::create_directories(folder_, ec);
      WriteOptions w;
      w.png_compression = 1;
      write_image(path.string(), image, w);
      return std::string("  ") + role + ": " + path.string() + "\n";
    } catch (const std::exception& e) {
      return std::string("  ") + role + ": not written: " + e.what() + "\n";
    }
  }

 private:
  fs::path folder_;
  std::string stem_;
};

::testing::AssertionResult judge_images(const std::string& what, const ImageF& actual,
                                        const std::string& reference_path, const compare::Tolerance& tolerance) {
  ImageF reference;
  try {
    reference = read_image(reference_path);
  } catch (const std::exception& e) {
    FailureFiles files;
    return ::testing::AssertionFailure() << what << ": cannot read the reference: " << e.what() << "\n"
                                         << "the actual image, to become the reference once checked by eye:\n"
                                         << files.write("actual", actual);
  }
  ImageF flip_map;
  const bool want_flip = tolerance.wants_flip();
  const compare::CompareResults r =
      compare::compare_images(actual, reference, tolerance, want_flip ? &flip_map : nullptr);
  std::string why;
  const compare::Verdict verdict = compare::judge(r, tolerance, &why);
  if (verdict != compare::Verdict::fail) {
    std::optional<compare::FlipSummary> flip;
    if (want_flip && !flip_map.empty()) flip = compare::summarize_flip(flip_map);
    return ::testing::AssertionSuccess() << what << " matches " << reference_path << "\n"
                                         << compare::describe(r, tolerance, actual.channels, verdict, why,
                                                              flip ? &*flip : nullptr);
  }
  // A failure always shows FLIP (its summary and map), computed now when the
  // tolerance did not ask for it: the pass rule is unchanged by it.
  if (!r.size_mismatch && flip_map.empty()) flip_map = compare::flip_error_map(actual, reference);
  std::optional<compare::FlipSummary> flip;
  if (!flip_map.empty()) flip = compare::summarize_flip(flip_map);
  const std::string metrics =
      compare::describe(r, tolerance, actual.channels, verdict, why, flip ? &*flip : nullptr);
  FailureFiles files;
  std::string written = files.write("actual", actual) + files.write("reference", reference);
  if (!r.size_mismatch) {
    written += files.write("diff", compare::difference_image(actual, reference));
    written += files.write("mask", compare::error_mask(actual, reference, tolerance));
    written += files.write("flip", compare::magma(flip_map));
  }
  return ::testing::AssertionFailure() << what << " does not match " << reference_path << "\n"
                                       << metrics << "images:\n"
                                       << written;
}

}  // namespace

fs::path image_output_folder() {
  if (const char* env = std::getenv("GOOCH_TEST_IMAGE_DIR"); env && *env) return fs::path(env);
  const std::string output = ::testing::GTEST_FLAG(output);  // "xml:PATH" or "json:PATH"
  if (const std::size_t colon = output.find(':'); colon != std::string::npos && colon + 1 < output.size()) {
    fs::path p = output.substr(colon + 1);
    // A PATH ending in '/' is a folder; else the report's file.
    return output.back() == '/' ? p : p.parent_path().empty() ? fs::path(".") : p.parent_path();
  }
  return fs::path(::testing::TempDir()) / "gooch-images";
}

::testing::AssertionResult ImageMatches(const char* actual_text, const char* reference_text,
                                        const char* tolerance_text, const ImageF& actual,
                                        const std::string& reference_path, const compare::Tolerance& tolerance) {
  (void)reference_text;
  (void)tolerance_text;
  return judge_images(std::string("image ") + actual_text, actual, reference_path, tolerance);
}

::testing::AssertionResult ImageFileMatches(const char* actual_text, const char* reference_text,
                                            const char* tolerance_text, const std::string& actual_path,
                                            const std::string& reference_path,
                                            const compare::Tolerance& tolerance) {
  (void)actual_text;
  (void)reference_text;
  (void)tolerance_text;
  ImageF actual;
  try {
    actual = read_image(actual_path);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "cannot read the actual image: " << e.what();
  }
  return judge_images("image " + actual_path, actual, reference_path, tolerance);
}

}  // namespace gooch::testing
