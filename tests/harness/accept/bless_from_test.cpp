// bless --from against hostile manifests, without GL: results.json written
// here by hand (its hashes made by the functions the check uses), and every
// way a manifest could lead gooch to read or write outside the run's and
// the suite's folders tried; each is refused naming the case, and nothing
// is written.
#include "harness/accept/bless_from.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "harness/accept/manifest.h"
#include "harness/image_io/image_io.h"
#include "harness/report/json_results.h"
#include "tests/support/slurp.h"

namespace gooch::accept {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).string()] = slurp(e.path());
  }
  return files;
}

ImageF grey(float v) {
  ImageF image(8, 8, 4);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = v;
      image.at(x, y, 3) = 1.0f;
    }
  }
  return image;
}

class BlessFromManifest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-accept-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "suite");
    fs::create_directories(dir / "run" / "images");
    std::ofstream(dir / "suite" / "suite.toml")
        << "name = \"s\"\n[defaults]\nresolution = 8\nlighting = { model = \"gooch\" }\n[[case]]\nname = \"one\"\nmodel = { procedural = \"sphere\" }\n"
        << "[[case]]\nname = \"two\"\nmodel = { procedural = \"cube\" }\n";
    suite = suite::load_suite(dir / "suite");
    write_image((dir / "suite" / "one.png").string(), grey(0.2f));
    write_image((dir / "run" / "images" / "one.actual.png").string(), grey(0.6f));
    write_image((dir / "run" / "images" / "two.actual.png").string(), grey(0.7f));
    write_image((dir / "outside.png").string(), grey(0.9f));
  }
  void TearDown() override { fs::remove_all(dir); }

  // A run of the suite in which both cases failed under `key`, as a check
  // would record it.
  report::RunResults run_results(const std::string& key = "llvmpipe-256") const {
    report::RunResults r;
    r.suite = "s";
    r.renderer_key = key;
    r.started_at = "2026-12-24T10:00:00Z";
    for (const suite::CaseSpec& spec : suite.cases) {
      report::CaseResult c;
      c.suite = "s";
      c.name = spec.name;
      c.status = Status::fail;
      c.manifest = case_manifest(suite, spec, key, false, suite_hash(suite));
      c.manifest->spec_hash = spec_hash(spec, suite.dir);
      c.manifest->actual = "images/" + spec.name + ".actual.png";
      c.manifest->actual_sha256 = sha256_hex(slurp(dir / "run" / c.manifest->actual));
      r.cases.push_back(c);
    }
    return r;
  }
  void write_run(const report::RunResults& r) const { report::write_results((dir / "run" / "results.json").string(), r); }
  // bless --from on the run as written; the error's text, or "" when it accepted.
  std::string bless_from(const BlessFromOptions& options = {}) const {
    try {
      accept::accept(suite, plan_acceptance(suite, read_run(dir / "run"), options));
      return "";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input) << e.what();
      return e.what();
    }
  }
  // The manifest's image of case `index` pointed at `actual` (with that file's hash when it has one).
  void point_image_at(report::RunResults& r, std::size_t index, const std::string& actual, const fs::path& file) const {
    r.cases[index].manifest->actual = actual;
    r.cases[index].manifest->actual_sha256 = sha256_hex(slurp(file));
  }
  // Refused naming `case_name`, and nothing in the suite (or beside the run) changed.
  void expect_refused(const report::RunResults& r, const std::string& case_name, const std::string& why) {
    write_run(r);
    const auto before = snapshot(dir);
    const std::string error = bless_from();
    EXPECT_NE(error.find("case '" + case_name + "'"), std::string::npos) << error;
    EXPECT_NE(error.find(why), std::string::npos) << error;
    EXPECT_EQ(snapshot(dir), before);
  }
  fs::path dir;
  suite::Suite suite;
};

TEST_F(BlessFromManifest, ASoundRunIsAcceptedAsKeyedBaselinesWithProvenance) {
  write_run(run_results());
  ASSERT_EQ(bless_from(), "");
  EXPECT_EQ(slurp(dir / "suite" / "one@llvmpipe-256.png"), slurp(dir / "run" / "images" / "one.actual.png"));
  EXPECT_EQ(slurp(dir / "suite" / "two@llvmpipe-256.png"), slurp(dir / "run" / "images" / "two.actual.png"));
  const nlohmann::json prov = nlohmann::json::parse(slurp(dir / "suite" / "one@llvmpipe-256.provenance.json"));
  EXPECT_EQ(prov["accepted_from"]["started_at"], "2026-12-24T10:00:00Z");
  EXPECT_EQ(prov["accepted_from"]["renderer_key"], "llvmpipe-256");
  EXPECT_EQ(prov["accepted_from"]["run"], (fs::canonical(dir / "run") / "results.json").string());
}

TEST_F(BlessFromManifest, AnImagePathOutsideTheRunsFolderIsRefused) {
  report::RunResults r = run_results();
  point_image_at(r, 1, "../outside.png", dir / "outside.png");
  expect_refused(r, "two", "climbs out of the run's folder");
  r = run_results();
  point_image_at(r, 1, "images/../../outside.png", dir / "outside.png");
  expect_refused(r, "two", "climbs out");
  r = run_results();
  point_image_at(r, 1, (dir / "outside.png").string(), dir / "outside.png");
  expect_refused(r, "two", "is not relative to the run's folder");
  // A symbolic link inside the run's folder that leads out of it.
  fs::create_symlink(dir / "outside.png", dir / "run" / "images" / "link.png");
  r = run_results();
  point_image_at(r, 1, "images/link.png", dir / "outside.png");
  expect_refused(r, "two", "resolves outside the run's folder");
  fs::create_directory_symlink(dir, dir / "run" / "up");
  r = run_results();
  point_image_at(r, 1, "up/outside.png", dir / "outside.png");
  expect_refused(r, "two", "resolves outside the run's folder");
}

TEST_F(BlessFromManifest, AnImageThatIsNotARegularFileIsRefused) {
  report::RunResults r = run_results();
  ASSERT_EQ(mkfifo((dir / "run" / "images" / "fifo.png").c_str(), 0600), 0);
  r.cases[1].manifest->actual = "images/fifo.png";
  expect_refused(r, "two", "fifo.png");
  r.cases[1].manifest->actual = "images";
  expect_refused(r, "two", "images");
}

TEST_F(BlessFromManifest, TheBaselineItWritesComesFromTheSuiteNeverFromTheManifest) {
  report::RunResults r = run_results();
  r.cases[0].manifest->baseline = "../evil.png";
  write_run(r);
  ASSERT_EQ(bless_from(), "");
  EXPECT_FALSE(fs::exists(dir / "evil.png"));
  EXPECT_TRUE(fs::exists(dir / "suite" / "one@llvmpipe-256.png"));
}

TEST_F(BlessFromManifest, ACaseOrKeyTheSuiteCannotHoldIsRefused) {
  report::RunResults r = run_results();
  r.cases[1].name = "../../two";
  expect_refused(r, "s/../../two", "not a case of the suite");
  r = run_results();
  r.cases[1].suite = "another";
  expect_refused(r, "another/two", "not a case of the suite");
  r = run_results();
  r.cases[1].manifest->renderer_key = "../../x";
  expect_refused(r, "two", "is not a key");
}

TEST_F(BlessFromManifest, AnImageWhoseHashIsNotTheManifestsIsRefused) {
  report::RunResults r = run_results();
  r.cases[1].manifest->actual_sha256 = sha256_hex("another image");
  expect_refused(r, "two", "SHA-256 differs");
  // The right hash of an image of another size than the case's.
  ImageF small(4, 4, 4);
  write_image((dir / "run" / "images" / "small.png").string(), small);
  r = run_results();
  point_image_at(r, 1, "images/small.png", dir / "run" / "images" / "small.png");
  expect_refused(r, "two", "the case is 8x8");
}

TEST_F(BlessFromManifest, AnotherSuitesRunIsRefusedEvenForcedAChangedSpecUnlessForced) {
  report::RunResults r = run_results();
  r.cases[1].manifest->suite_hash = sha256_hex("another suite");
  write_run(r);
  BlessFromOptions forced;
  forced.force = true;
  const auto before = snapshot(dir);
  EXPECT_NE(bless_from(forced).find("the suite changed since the run"), std::string::npos);
  EXPECT_EQ(snapshot(dir), before);
  r = run_results();
  r.cases[1].manifest->spec_hash = sha256_hex("another spec");
  expect_refused(r, "two", "its spec changed since the run");
  ASSERT_EQ(bless_from(forced), "");
  EXPECT_TRUE(fs::exists(dir / "suite" / "two@llvmpipe-256.png"));
}

TEST_F(BlessFromManifest, UndoPutsBackWhatAnAcceptanceReplaced) {
  write_run(run_results(""));
  BlessFromOptions to_default;
  to_default.write_default = true;
  const auto before = snapshot(dir / "suite");
  const std::vector<Accepted> done = accept::accept(suite, plan_acceptance(suite, read_run(dir / "run"), to_default));
  ASSERT_EQ(done.size(), 2u);
  EXPECT_EQ(slurp(dir / "suite" / "one.png"), slurp(dir / "run" / "images" / "one.actual.png"));
  for (const Accepted& a : done) undo(suite, a);
  EXPECT_EQ(snapshot(dir / "suite"), before);  // one.png as it was, two.png and the provenance gone again
}

TEST_F(BlessFromManifest, ARunWithoutAKeyWritesOnlyAKeyNamedOrTheDefault) {
  write_run(run_results(""));
  const auto before = snapshot(dir);
  EXPECT_NE(bless_from().find("--for-renderer KEY"), std::string::npos);
  EXPECT_EQ(snapshot(dir), before);
  BlessFromOptions keyed;
  keyed.for_renderer = "softpipe";
  ASSERT_EQ(bless_from(keyed), "");
  EXPECT_TRUE(fs::exists(dir / "suite" / "one@softpipe.png"));
}

}  // namespace
}  // namespace gooch::accept
