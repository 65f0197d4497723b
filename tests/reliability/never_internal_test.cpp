// No user input exits 10 ("internal"): inputs that once reached an exception
// gooch did not expect, end to end. The suite reader's side (every key with
// every kind of wrong value) is tests/harness/suite/suite_file_test.cpp's
// HostileValuesOfEveryKey...; this file holds what only the commands reach.
// - A suite folder whose name is not UTF-8 (Linux names are bytes): the
//   suite's name comes from it, and results.json and bench.json could not
//   be written (nlohmann's strict dump threw type_error 316: exit 10). Now
//   the bytes print as U+FFFD in JSON and the run ends as a run does.
// - `gooch compare --json` on files whose names are not UTF-8: the same.
// - symbolic link loops as a mesh or an image compare reads (exit 6).
// - a damaged ground-truth cache entry: traced again, not the case's error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/image/image.h"
#include "harness/image_io/image_io.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

class GlNeverInternal : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    work = fs::temp_directory_path() / ("gooch-never-internal-" + std::to_string(getpid()));
    fs::remove_all(work);
    fs::create_directories(work);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(work, ec);
    testing::GlTest::TearDown();
  }
  fs::path work;
};

const std::string kNotUtf8 = "bad\xff\xfe" "dir";      // two bytes that begin no UTF-8 sequence
const std::string kReplaced = "bad\xef\xbf\xbd\xef\xbf\xbd" "dir";  // each as U+FFFD

TEST_F(GlNeverInternal, ASuiteFolderWhoseNameIsNotUtf8RunsAndItsJsonSaysU_FFFD) {
  const fs::path suite = work / kNotUtf8;
  fs::create_directories(suite);
  std::ofstream(suite / "suite.toml") << "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nresolution = 8\nsamples = 1\n"
                                         "lighting = { model = \"gooch\" }\n";
  const fs::path out = work / "check";
  testing::GoochRun r = testing::run_gooch({"check", suite.string(), "--out", out.string()});
  EXPECT_EQ(r.code, 3) << r.err << r.out;  // missing reference, as for any new suite
  nlohmann::json results = nlohmann::json::parse(testing::slurp(out / "results.json"));
  EXPECT_EQ(results["suite"], kReplaced);
  EXPECT_EQ(results["cases"][0]["status"], "missing-reference");

  r = testing::run_gooch({"bless", suite.string()});
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_TRUE(fs::exists(suite / "c.provenance.json"));
  r = testing::run_gooch({"check", suite.string(), "--out", out.string()});
  EXPECT_EQ(r.code, 0) << r.err << r.out;

  const fs::path bench = work / "bench";
  r = testing::run_gooch({"bench", suite.string(), "--quick", "--knobs", "format", "--repeat", "5", "--truth-spp", "1",
                          "--out", bench.string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(testing::slurp(bench / "bench.json"))["suite"], kReplaced);
}

TEST(NeverInternal, CompareJsonOnFileNamesThatAreNotUtf8) {
  const fs::path dir = fs::temp_directory_path() / ("gooch-never-internal-compare-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path a = dir / (kNotUtf8 + ".png");
  write_image(a.string(), ImageF(4, 4, 4, 0.5f));
  const testing::GoochRun r = testing::run_gooch({"compare", a.string(), a.string(), "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["reference"]["path"], (dir / (kReplaced + ".png")).string());
  EXPECT_EQ(j["verdict"], "pass");
  fs::remove_all(dir);
}

// A ground-truth cache entry cut short (a killed run, a full disk before the
// atomic writer) or replaced by another image was the case's error (exit 4)
// on every later run: it is traced again and rewritten.
TEST_F(GlNeverInternal, ADamagedTruthCacheEntryIsTracedAgain) {
  const fs::path suite = work / "suite";
  fs::create_directories(suite);
  std::ofstream(suite / "suite.toml") << "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nresolution = 8\nsamples = 1\n"
                                         "lighting = { model = \"lambert\" }\n";
  testing::GoochOptions in_work;
  in_work.cwd = work;
  const std::vector<std::string> check = {"check", suite.string(), "--against", "truth", "--spp", "1",
                                          "--out", (work / "check").string()};
  testing::GoochRun r = testing::run_gooch(check, in_work);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(work / "out" / "truth-cache")) entries.push_back(e.path());
  ASSERT_EQ(entries.size(), 1u);
  const std::string good = testing::slurp(entries[0]);
  for (const std::string& damage : {good.substr(0, good.size() / 2), std::string("not an image")}) {
    std::ofstream(entries[0], std::ios::binary | std::ios::trunc) << damage;
    r = testing::run_gooch(check, in_work);
    EXPECT_EQ(r.code, 0) << r.err << r.out;
    EXPECT_EQ(read_image(entries[0].string()).width, 8);
  }
  write_image(entries[0].string(), ImageF(5, 3, 4, 0.0f));  // readable, of another size
  r = testing::run_gooch(check, in_work);
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_EQ(read_image(entries[0].string()).width, 8);
}

// Before: exit 10, "filesystem error: status: Too many levels of symbolic
// links", for a loop as the suite, a mesh or a reference. The suite's and
// the reference's are tests/reliability/hostile_reads_test.cpp's; the mesh's,
// with and without --read-outside-suite, and compare's inputs are here.
TEST(NeverInternal, ASymbolicLinkLoopAsAMeshOrACompareInputIsAnInputError) {
  const fs::path dir = fs::temp_directory_path() / ("gooch-never-internal-loop-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("m2.obj", dir / "m1.obj");
  fs::create_symlink("m1.obj", dir / "m2.obj");
  std::ofstream(dir / "suite.toml") << "[[case]]\nname = \"a\"\nmodel = { file = \"m1.obj\" }\n"
                                       "lighting = { model = \"gooch\" }\n";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", dir.string(), "--out", (dir.parent_path() / "never-internal-out").string()},
        {"truth", dir.string(), "--read-outside-suite", "--out", (dir.parent_path() / "never-internal-out").string()},
        {"bless", dir.string()}}) {
    const testing::GoochRun r = testing::run_gooch(args);
    EXPECT_EQ(r.code, 6) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("suite.toml:3:18: case 'a': model: file: " + (dir / "m1.obj").string()), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("Too many levels of symbolic links"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.parent_path() / "never-internal-out"));
  const testing::GoochRun r = testing::run_gooch({"compare", (dir / "m1.obj").string(), (dir / "m2.obj").string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find((dir / "m1.obj").string() + ": cannot read the image: Too many levels of symbolic links"),
            std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gooch
