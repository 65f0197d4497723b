// From a red run to new baselines, end to end through the gooch binary: a
// check's manifest in results.json, `bless --from RUN` accepting the run's
// own images as keyed baselines (and the next check passing on them), its
// refusals (an image the run did not produce, a case or suite changed since
// the run), and `check --images` judging by keyed baselines through
// --renderer-key or the provenance `render` writes beside each image.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/accept/manifest.h"
#include "harness/image_io/image_io.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
using testing::GoochRun;
using testing::run_gooch;
using testing::slurp;

const char* kSuite = R"(name = "accept"
[defaults]
resolution = 32
samples = 1
lighting = { model = "gooch" }
tolerance = { threshold = 0.0 }
[[case]]
name = "sphere"
model = { procedural = "sphere", tessellation = 2 }
[[case]]
name = "cube"
model = { procedural = "cube" }
[[case]]
name = "sphere-float"
model = { procedural = "sphere", tessellation = 2 }
color_format = "rgba32f"
)";

// Every file under `dir` with its bytes: what a refused command must leave as it was.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).string()] = slurp(e.path());
  }
  return files;
}

class GlBlessFrom : public testing::GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    dir = fs::temp_directory_path() / ("gooch-bless-from-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "suite");
    std::ofstream(dir / "suite" / "suite.toml") << kSuite;
    suite = (dir / "suite").string();
    const GoochRun blessed = run_gooch({"bless", suite});
    ASSERT_EQ(blessed.code, 0) << blessed.out << blessed.err;
  }
  void TearDown() override {
    fs::remove_all(dir);
    GlTest::TearDown();
  }
  // The stored default reference of `name` altered, so that a check fails it.
  void alter_reference(const std::string& name, const std::string& extension = ".png") const {
    const std::string path = (dir / "suite" / (name + extension)).string();
    ImageF image = read_image(path);
    for (int x = 0; x < 6; ++x) image.at(x, 2, 1) = 1.0f - image.at(x, 2, 1);
    write_image(path, image);
  }
  GoochRun check(const std::string& out, std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"check", suite, "--out", (dir / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_gooch(args);
  }
  nlohmann::json results(const std::string& out) const {
    return nlohmann::json::parse(slurp(dir / out / "results.json"));
  }
  nlohmann::json case_of(const std::string& out, const std::string& name) const {
    const nlohmann::json all = results(out);
    for (const nlohmann::json& c : all["cases"]) {
      if (c["name"] == name) return c;
    }
    ADD_FAILURE() << "no case " << name << " in " << out;
    return {};
  }
  fs::path dir;
  std::string suite;
};

TEST_F(GlBlessFrom, AFailingCheckIsAManifestAndBlessFromWritesTheKeyedBaselineTheNextCheckPasses) {
  alter_reference("cube");
  const GoochRun red = check("red");
  ASSERT_EQ(red.code, 2) << red.out << red.err;
  const std::string key = results("red")["renderer_key"];
  ASSERT_FALSE(key.empty());
  const nlohmann::json cube = case_of("red", "cube");
  ASSERT_TRUE(cube.contains("manifest")) << cube.dump(2);
  const nlohmann::json& m = cube["manifest"];
  EXPECT_EQ(m["actual"], "images/cube.actual.png");
  EXPECT_EQ(m["actual_sha256"], accept::sha256_hex(slurp(dir / "red" / "images" / "cube.actual.png")));
  EXPECT_EQ(m["baseline"], "cube@" + key + ".png");
  EXPECT_EQ(m["renderer_key"], key);
  EXPECT_EQ(m["tool_version"], GOOCH_VERSION);
  EXPECT_EQ(m["spec_hash"].get<std::string>().size(), 64u);
  EXPECT_EQ(m["suite_hash"].get<std::string>().size(), 64u);
  // Passing cases are not in the manifest.
  EXPECT_FALSE(case_of("red", "sphere").contains("manifest"));

  const std::string default_before = slurp(dir / "suite" / "cube.png");
  const GoochRun accepted = run_gooch({"bless", suite, "--from", (dir / "red").string()});
  ASSERT_EQ(accepted.code, 0) << accepted.out << accepted.err;
  EXPECT_NE(accepted.out.find("accepted cube -> cube@" + key + ".png"), std::string::npos) << accepted.out;
  const fs::path keyed = dir / "suite" / ("cube@" + key + ".png");
  // The run's bytes, as produced; the default reference untouched.
  EXPECT_EQ(slurp(keyed), slurp(dir / "red" / "images" / "cube.actual.png"));
  EXPECT_EQ(slurp(dir / "suite" / "cube.png"), default_before);
  const nlohmann::json prov = nlohmann::json::parse(slurp(dir / "suite" / ("cube@" + key + ".provenance.json")));
  EXPECT_EQ(prov["accepted_from"]["run"], fs::absolute(dir / "red" / "results.json").string());
  EXPECT_EQ(prov["accepted_from"]["started_at"], results("red")["started_at"]);
  EXPECT_EQ(prov["accepted_from"]["renderer_key"], key);
  EXPECT_EQ(prov["for_renderer_key"], key);

  const GoochRun green = check("green");
  EXPECT_EQ(green.code, 0) << green.out << green.err;
  EXPECT_EQ(case_of("green", "cube")["baseline"]["renderer_key"], key);
  EXPECT_EQ(case_of("green", "cube")["status"], "pass");
}

TEST_F(GlBlessFrom, AFloatTargetIsAcceptedInItsReferencesFormatBitForBit) {
  alter_reference("sphere-float", ".exr");
  ASSERT_EQ(check("red").code, 2);
  const nlohmann::json m = case_of("red", "sphere-float")["manifest"];
  EXPECT_EQ(m["actual"], "images/sphere-float.actual.exr");
  ImageFileInfo info;
  read_image((dir / "red" / m["actual"].get<std::string>()).string(), &info);
  EXPECT_EQ(info.sample_type, "float");  // as bless writes an rgba32f target's EXR: bit for bit
  ASSERT_EQ(run_gooch({"bless", suite, "--from", (dir / "red" / "results.json").string()}).code, 0);
  EXPECT_EQ(check("green").code, 0);
}

TEST_F(GlBlessFrom, AMissingReferenceIsAcceptedAsTheDefaultOnlyWhenAsked) {
  fs::remove(dir / "suite" / "sphere.png");
  ASSERT_EQ(check("red").code, 3);
  EXPECT_EQ(case_of("red", "sphere")["status"], "missing-reference");
  const GoochRun both = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--default", "--for-renderer",
                                   "llvmpipe"});
  EXPECT_EQ(both.code, 5) << both.err;
  const GoochRun to_default = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--default"});
  ASSERT_EQ(to_default.code, 0) << to_default.err;
  EXPECT_TRUE(fs::exists(dir / "suite" / "sphere.png"));
  EXPECT_EQ(check("green").code, 0);
}

TEST_F(GlBlessFrom, FiltersSelectCasesAndAFilterThatSelectsNothingIsAnError) {
  alter_reference("cube");
  alter_reference("sphere");
  ASSERT_EQ(check("red").code, 2);
  const std::string key = results("red")["renderer_key"];
  const GoochRun one = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--case", "sph*"});
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "suite" / ("sphere@" + key + ".png")));
  EXPECT_FALSE(fs::exists(dir / "suite" / ("cube@" + key + ".png")));
  const GoochRun none = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--status", "missing-reference"});
  EXPECT_EQ(none.code, 6) << none.out;
  EXPECT_NE(none.err.find("no case of the manifest matches"), std::string::npos) << none.err;
  const GoochRun by_status = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--status", "fail"});
  ASSERT_EQ(by_status.code, 0) << by_status.err;
  EXPECT_TRUE(fs::exists(dir / "suite" / ("cube@" + key + ".png")));
}

TEST_F(GlBlessFrom, AForRendererKeyMustBeTheRunsOrItsFirstFields) {
  alter_reference("cube");
  ASSERT_EQ(check("red").code, 2);
  const std::string key = results("red")["renderer_key"];
  const std::string first = key.substr(0, key.find('-'));
  const GoochRun other = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--for-renderer", "softpipe9"});
  EXPECT_EQ(other.code, 6) << other.err;
  EXPECT_NE(other.err.find("case 'cube'"), std::string::npos) << other.err;
  const GoochRun prefix = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--for-renderer", first});
  ASSERT_EQ(prefix.code, 0) << prefix.err;
  EXPECT_TRUE(fs::exists(dir / "suite" / ("cube@" + first + ".png")));
  EXPECT_EQ(check("green").code, 0);
}

TEST_F(GlBlessFrom, AnImageTheRunDidNotProduceIsRefusedNamingTheCaseAndNothingIsWritten) {
  alter_reference("cube");
  alter_reference("sphere");
  ASSERT_EQ(check("red").code, 2);
  // The image altered after the run (a byte of its pixels: same size, same format).
  ImageF cube = read_image((dir / "red" / "images" / "cube.actual.png").string());
  cube.at(0, 0, 0) = 1.0f - cube.at(0, 0, 0);
  write_image((dir / "red" / "images" / "cube.actual.png").string(), cube);
  const auto before = snapshot(dir / "suite");
  const GoochRun r = run_gooch({"bless", suite, "--from", (dir / "red").string()});
  EXPECT_EQ(r.code, 6) << r.out << r.err;
  EXPECT_NE(r.err.find("case 'cube'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SHA-256"), std::string::npos) << r.err;
  // The sphere, listed first and sound, was not written either.
  EXPECT_EQ(snapshot(dir / "suite"), before);
}

TEST_F(GlBlessFrom, ASpecChangedSinceTheRunIsRefusedUnlessForcedASuiteChangeAlways) {
  alter_reference("cube");
  ASSERT_EQ(check("red").code, 2);
  std::string text = slurp(dir / "suite" / "suite.toml");
  const std::string cube_model = "model = { procedural = \"cube\" }\n";
  text.replace(text.find(cube_model), cube_model.size(), cube_model + "background = [0.5, 0.5, 0.5, 1.0]\n");
  std::ofstream(dir / "suite" / "suite.toml") << text;
  const auto before = snapshot(dir / "suite");
  const GoochRun refused = run_gooch({"bless", suite, "--from", (dir / "red").string()});
  EXPECT_EQ(refused.code, 6) << refused.err;
  EXPECT_NE(refused.err.find("case 'cube': its spec changed since the run"), std::string::npos) << refused.err;
  EXPECT_EQ(snapshot(dir / "suite"), before);
  const GoochRun forced = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--force"});
  EXPECT_EQ(forced.code, 0) << forced.err;

  // A case added to the suite: the run is of another suite now, --force or not.
  std::ofstream(dir / "suite" / "suite.toml", std::ios::app)
      << "[[case]]\nname = \"added\"\nmodel = { procedural = \"sphere\", tessellation = 1 }\n";
  const auto before_added = snapshot(dir / "suite");
  const GoochRun added = run_gooch({"bless", suite, "--from", (dir / "red").string(), "--force"});
  EXPECT_EQ(added.code, 6) << added.err;
  EXPECT_NE(added.err.find("the suite changed since the run"), std::string::npos) << added.err;
  EXPECT_EQ(snapshot(dir / "suite"), before_added);
}

TEST_F(GlBlessFrom, ATolerancesChangeIsNoSpecChange) {
  alter_reference("cube");
  ASSERT_EQ(check("red").code, 2);
  std::string text = slurp(dir / "suite" / "suite.toml");
  text.replace(text.find("threshold = 0.0"), 15, "threshold = 0.001");
  std::ofstream(dir / "suite" / "suite.toml") << text;
  const GoochRun r = run_gooch({"bless", suite, "--from", (dir / "red").string()});
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(GlBlessFrom, CheckImagesJudgesByTheKeyedBaselinesOfTheImagesRenderer) {
  alter_reference("cube");
  ASSERT_EQ(check("red").code, 2);
  const std::string key = results("red")["renderer_key"];
  ASSERT_EQ(run_gooch({"bless", suite, "--from", (dir / "red").string()}).code, 0);
  ASSERT_EQ(run_gooch({"render", suite, "--out", (dir / "render").string()}).code, 0);
  const nlohmann::json prov = nlohmann::json::parse(slurp(dir / "render" / "cube.provenance.json"));
  EXPECT_EQ(prov["renderer_key"], key);
  const std::vector<std::string> images = {"--images", (dir / "render").string()};
  // From the provenance beside each image.
  std::vector<std::string> args = images;
  const GoochRun by_provenance = check("by-provenance", args);
  EXPECT_EQ(by_provenance.code, 0) << by_provenance.out;
  EXPECT_EQ(case_of("by-provenance", "cube")["baseline"]["renderer_key"], key);
  // Named on the command line, with the provenance gone.
  for (const char* c : {"cube", "sphere", "sphere-float"}) fs::remove(dir / "render" / (std::string(c) + ".provenance.json"));
  const GoochRun unkeyed = check("unkeyed", images);
  EXPECT_EQ(unkeyed.code, 2) << unkeyed.out;  // the default, altered, reference judges it
  args.push_back("--renderer-key");
  args.push_back(key);
  const GoochRun keyed = check("keyed", args);
  EXPECT_EQ(keyed.code, 0) << keyed.out << keyed.err;
  EXPECT_EQ(results("keyed")["renderer_key"], key);
  // An --images run without a key is accepted only for a key named, or as the default.
  const GoochRun no_key = run_gooch({"bless", suite, "--from", (dir / "unkeyed").string()});
  EXPECT_EQ(no_key.code, 6) << no_key.err;
  EXPECT_NE(no_key.err.find("--for-renderer KEY"), std::string::npos) << no_key.err;
  EXPECT_EQ(check("keyed-no-images", {"--renderer-key", key}).code, 5);  // only with --images
}

}  // namespace
}  // namespace gooch
