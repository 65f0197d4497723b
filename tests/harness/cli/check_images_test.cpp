// Images in, images out, through the gooch command: `check --images DIR`
// judging images another program rendered, bless then check exact for every
// background and colour format, render writing float targets as EXR bit for
// bit, 16-bit PNG references read at 16 bits, and `truth --analytic-sphere`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/image_io/image_io.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
using testing::GoochRun;
using testing::run_gooch;

fs::path fresh_dir(const std::string& what) {
  const fs::path dir = fs::temp_directory_path() /
                       ("gooch-" + what + "-" + std::to_string(getpid()) + "-" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir / "suite");
  return dir;
}

// results.json of a check: case name -> its object.
std::map<std::string, nlohmann::json> cases_of(const fs::path& out) {
  std::map<std::string, nlohmann::json> m;
  const nlohmann::json j = nlohmann::json::parse(testing::slurp(out / "results.json"));
  for (const nlohmann::json& c : j["cases"]) m[c["name"].get<std::string>()] = c;
  return m;
}

// Three small cases, one of them a float target; threshold 0: any change fails.
const char* kSuite = R"([defaults]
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
edges = { silhouettes = true }
[[case]]
name = "sphere-float"
model = { procedural = "sphere", tessellation = 2 }
color_format = "rgba32f"
)";

class GlCheckImages : public testing::GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    dir = fresh_dir("check-images");
    std::ofstream(dir / "suite" / "suite.toml") << kSuite;
    suite = (dir / "suite").string();
  }
  void TearDown() override {
    fs::remove_all(dir);
    GlTest::TearDown();
  }
  GoochRun check_images(const std::string& out, std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"check", suite, "--images", (dir / "render").string(), "--out",
                                     (dir / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_gooch(args);
  }
  fs::path dir;
  std::string suite;
};

TEST_F(GlCheckImages, RenderedFolderPassesAnAlteredImageFailsItsCaseAMissingOneIsItsError) {
  ASSERT_EQ(run_gooch({"bless", suite}).code, 0);
  const GoochRun render = run_gooch({"render", suite, "--out", (dir / "render").string()});
  ASSERT_EQ(render.code, 0) << render.err;
  // rgba8 targets as PNG, the float target as EXR.
  EXPECT_TRUE(fs::exists(dir / "render" / "sphere.png"));
  EXPECT_TRUE(fs::exists(dir / "render" / "sphere-float.exr"));
  EXPECT_FALSE(fs::exists(dir / "render" / "sphere-float.png"));

  const GoochRun all = check_images("all");
  EXPECT_EQ(all.code, 0) << all.out << all.err;
  for (const auto& [name, c] : cases_of(dir / "all")) {
    EXPECT_EQ(c["status"], "pass") << name << ": " << c["message"];
    EXPECT_EQ(c["metrics"]["max_error"], 0.0) << name;
  }

  ImageF cube = read_image((dir / "render" / "cube.png").string());
  for (int x = 0; x < 8; ++x) cube.at(x, 3, 0) = 1.0f - cube.at(x, 3, 0);
  write_image((dir / "render" / "cube.png").string(), cube);
  const GoochRun altered = check_images("altered");
  EXPECT_EQ(altered.code, 2) << altered.out << altered.err;
  std::map<std::string, nlohmann::json> c = cases_of(dir / "altered");
  EXPECT_EQ(c["cube"]["status"], "fail");
  EXPECT_EQ(c["cube"]["metrics"]["count_over"], 8);
  EXPECT_EQ(c["sphere"]["status"], "pass");
  EXPECT_EQ(c["sphere-float"]["status"], "pass");

  fs::remove(dir / "render" / "sphere.png");
  const GoochRun missing = check_images("missing");
  EXPECT_EQ(missing.code, 4) << missing.out << missing.err;  // worst: a case's error
  c = cases_of(dir / "missing");
  EXPECT_EQ(c["sphere"]["status"], "error");
  EXPECT_NE(c["sphere"]["message"].get<std::string>().find("sphere.png"), std::string::npos) << c["sphere"];
  EXPECT_EQ(c["cube"]["status"], "fail");
  EXPECT_EQ(c["sphere-float"]["status"], "pass");

  // Both a PNG and an EXR for one case: which to judge is not guessed.
  write_image((dir / "render" / "sphere-float.png").string(), cube);
  const GoochRun both = check_images("both");
  EXPECT_EQ(cases_of(dir / "both")["sphere-float"]["status"], "error") << both.out;
}

TEST_F(GlCheckImages, AgainstTruthJudgesTheFilesAsCheckJudgesItsRenders) {
  ASSERT_EQ(run_gooch({"render", suite, "--out", (dir / "render").string()}).code, 0);
  const GoochRun rendered = run_gooch({"check", suite, "--against", "truth", "--out", (dir / "direct").string()});
  const GoochRun files = check_images("files", {"--against", "truth"});
  EXPECT_EQ(files.code, rendered.code) << files.out << rendered.out;
  const auto direct = cases_of(dir / "direct"), judged = cases_of(dir / "files");
  ASSERT_EQ(direct.size(), 3u);
  for (const auto& [name, c] : direct) {
    ASSERT_TRUE(judged.count(name)) << name;
    EXPECT_EQ(judged.at(name)["status"], c["status"]) << name;
    EXPECT_EQ(judged.at(name)["metrics"], c["metrics"]) << name;
  }
}

TEST_F(GlCheckImages, BadFolderAndIncrementalAreRefused) {
  const GoochRun none = run_gooch({"check", suite, "--images", (dir / "nowhere").string()});
  EXPECT_EQ(none.code, 6) << none.err;
  EXPECT_NE(none.err.find("nowhere"), std::string::npos) << none.err;
  fs::create_directories(dir / "render");
  EXPECT_EQ(run_gooch({"check", suite, "--images", (dir / "render").string(), "--incremental"}).code, 5);
}

// check --images opens no GL context where nothing needs GL: with every GL
// backend made unavailable (GOOCH_NO_GL, harness/gl/context.h), the paper
// suite's own references, given as images rendered elsewhere, are judged
// against the references (all 42 exact) and against a truth of --spp N;
// the report's renderer says where the images came from. What does need GL
// says no-context (exit 8): a check that renders, and the truth at GL's own
// sample positions (--spp 0), whose message points at --spp N.
TEST(CheckImagesWithoutGl, JudgesImagesOnAMachineWithNoGlBackend) {
  const fs::path dir = fresh_dir("check-images-no-gl");
  const fs::path paper = fs::path(GOOCH_SOURCE_DIR) / "references" / "paper";
  const fs::path images = dir / "images";
  fs::create_directories(images);
  int copied = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(paper)) {
    if (e.path().extension() != ".png") continue;
    // <case>@<key>.png are keyed baselines (softpipe's), not the default references.
    if (e.path().filename().string().find('@') != std::string::npos) continue;
    fs::copy_file(e.path(), images / e.path().filename());
    ++copied;
  }
  ASSERT_EQ(copied, 42);
  // One image changed, so that passing proves the folder's files are what is
  // judged (a check of the references against themselves would pass too).
  const std::string altered_case = "sphere-gooch";
  ImageF altered = read_image((images / (altered_case + ".png")).string());
  for (std::size_t i = 0; i < altered.pixels.size(); ++i) {
    if (i % std::size_t(altered.channels) < 3) altered.pixels[i] = 1.0f - altered.pixels[i];  // colour, not alpha
  }
  write_image((images / (altered_case + ".png")).string(), altered);
  testing::GoochOptions no_gl;
  no_gl.env = {{"GOOCH_NO_GL", "1"}};

  const GoochRun judged =
      run_gooch({"check", paper.string(), "--images", images.string(), "--out", (dir / "refs").string()}, no_gl);
  EXPECT_EQ(judged.code, 2) << judged.out << judged.err;  // the altered case fails
  const std::map<std::string, nlohmann::json> cases = cases_of(dir / "refs");
  EXPECT_EQ(cases.size(), 42u);
  for (const auto& [name, c] : cases) {
    if (name == altered_case) {
      EXPECT_EQ(c["status"], "fail") << name << ": " << c["message"];
      EXPECT_GT(c["metrics"]["max_error"].get<double>(), 0.0) << name;
      continue;
    }
    EXPECT_EQ(c["status"], "pass") << name << ": " << c["message"];
    EXPECT_EQ(c["metrics"]["max_error"], 0.0) << name;
  }
  const nlohmann::json results = nlohmann::json::parse(testing::slurp(dir / "refs" / "results.json"));
  EXPECT_EQ(results["renderer"], "images read from " + images.string() + ", rendered elsewhere (no GL context)")
      << results["renderer"];

  // The truth at jittered samples needs no GL either (one small case: the truth is traced on the CPU).
  const GoochRun truth = run_gooch({"check", paper.string(), "--images", images.string(), "--case", "sphere-lambert",
                                    "--against", "truth", "--spp", "1", "--out", (dir / "truth").string()},
                                   no_gl);
  const std::map<std::string, nlohmann::json> truth_cases = cases_of(dir / "truth");
  ASSERT_EQ(truth_cases.size(), 1u);
  const nlohmann::json& traced = truth_cases.at("sphere-lambert");
  // One jittered sample a pixel leaves the edge pixels noisy, so the verdict
  // is not fixed here; the exit code must be the one its status gives
  // (exit codes, README) and the status a verdict, not an error.
  const std::map<std::string, int> code_of{{"pass", 0}, {"warn", 1}, {"fail", 2}};
  ASSERT_TRUE(code_of.count(traced["status"].get<std::string>())) << traced << truth.err;
  EXPECT_EQ(truth.code, code_of.at(traced["status"].get<std::string>())) << truth.out << truth.err;
  const double rms = traced["metrics"]["rms"].get<double>();
  EXPECT_GT(rms, 0.0);  // judged against a traced truth
  // The same image inverted is far from the truth: it fails with exit 2.
  ImageF inverted = read_image((images / "sphere-lambert.png").string());
  for (std::size_t i = 0; i < inverted.pixels.size(); ++i) {
    if (i % std::size_t(inverted.channels) < 3) inverted.pixels[i] = 1.0f - inverted.pixels[i];
  }
  write_image((images / "sphere-lambert.png").string(), inverted);
  const GoochRun wrong = run_gooch({"check", paper.string(), "--images", images.string(), "--case", "sphere-lambert",
                                    "--against", "truth", "--spp", "1", "--out", (dir / "truth-wrong").string()},
                                   no_gl);
  EXPECT_EQ(wrong.code, 2) << wrong.out << wrong.err;
  const std::map<std::string, nlohmann::json> wrong_cases = cases_of(dir / "truth-wrong");
  ASSERT_EQ(wrong_cases.count("sphere-lambert"), 1u);
  const nlohmann::json& far = wrong_cases.at("sphere-lambert");
  EXPECT_EQ(far["status"], "fail") << far;
  EXPECT_GT(far["metrics"]["rms"].get<double>(), 10.0 * rms) << far;

  // What needs GL says so.
  const GoochRun rendering =
      run_gooch({"check", paper.string(), "--case", "sphere-lambert", "--out", (dir / "render").string()}, no_gl);
  EXPECT_EQ(rendering.code, 8) << rendering.out << rendering.err;
  EXPECT_NE(rendering.err.find("GOOCH_NO_GL is set"), std::string::npos) << rendering.err;
  const GoochRun at_gl_samples = run_gooch({"check", paper.string(), "--images", images.string(), "--case",
                                            "sphere-lambert", "--against", "truth", "--out", (dir / "gl").string()},
                                           no_gl);
  EXPECT_EQ(at_gl_samples.code, 8) << at_gl_samples.out << at_gl_samples.err;
  EXPECT_NE(at_gl_samples.err.find("--spp N needs no GL"), std::string::npos) << at_gl_samples.err;
  fs::remove_all(dir);
}

// Straight alpha and float targets end to end: bless writes what GL read
// back (PNG 8-bit for rgba8, EXR half or float for the float targets) and
// check reads it back unchanged, for backgrounds opaque, transparent white,
// transparent black and half-transparent coloured.
TEST_F(GlCheckImages, BlessThenCheckIsExactForEveryBackgroundAndColourFormat) {
  const std::vector<std::pair<std::string, std::string>> backgrounds = {
      {"opaque", "[1.0, 1.0, 1.0, 1.0]"},
      {"clear-white", "[1.0, 1.0, 1.0, 0.0]"},
      {"clear-black", "[0.0, 0.0, 0.0, 0.0]"},
      {"half-coloured", "[0.2, 0.5, 0.8, 0.5]"}};
  std::string text = "[defaults]\nresolution = 32\nsamples = 4\nlighting = { model = \"gooch\" }\n"
                     "tolerance = { threshold = 0.0 }\n";
  for (const char* format : {"rgba8", "rgba16f", "rgba32f"}) {
    for (const auto& [name, rgba] : backgrounds) {
      text += "[[case]]\nname = \"" + name + "-" + format + "\"\nmodel = { procedural = \"sphere\" }\n"
              "color_format = \"" + format + "\"\nbackground = " + rgba + "\n";
    }
  }
  std::ofstream(dir / "suite" / "suite.toml") << text;
  const GoochRun bless = run_gooch({"bless", suite});
  ASSERT_EQ(bless.code, 0) << bless.out << bless.err;
  EXPECT_TRUE(fs::exists(dir / "suite" / "half-coloured-rgba8.png"));
  EXPECT_TRUE(fs::exists(dir / "suite" / "half-coloured-rgba16f.exr"));
  const GoochRun check = run_gooch({"check", suite, "--out", (dir / "check").string()});
  EXPECT_EQ(check.code, 0) << check.out << check.err;
  const auto cases = cases_of(dir / "check");
  EXPECT_EQ(cases.size(), 12u);
  for (const auto& [name, c] : cases) {
    EXPECT_EQ(c["status"], "pass") << name << ": " << c["message"];
    EXPECT_EQ(c["metrics"]["max_error"], 0.0) << name;
  }
  // The background's alpha and colour are in the files as given (straight):
  // corner pixel (0, 0) is background.
  const ImageF half8 = read_image((dir / "suite" / "half-coloured-rgba8.png").string());
  EXPECT_FLOAT_EQ(half8.at(0, 0, 3), 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(half8.at(0, 0, 0), 51.0f / 255.0f);
  const ImageF clear32 = read_image((dir / "suite" / "clear-white-rgba32f.exr").string());
  EXPECT_EQ(clear32.at(0, 0, 3), 0.0f);
  EXPECT_EQ(clear32.at(0, 0, 0), 1.0f);
  // Float references hold more than 8 bits: some value off the 8-bit grid.
  const ImageF float32 = read_image((dir / "suite" / "opaque-rgba32f.exr").string());
  bool off_grid = false;
  for (float v : float32.pixels) off_grid = off_grid || std::fabs(v * 255.0f - std::round(v * 255.0f)) > 1e-2f;
  EXPECT_TRUE(off_grid);
  // render writes the same bits: its files judged against the references.
  ASSERT_EQ(run_gooch({"render", suite, "--out", (dir / "render").string()}).code, 0);
  const GoochRun files = check_images("files");
  EXPECT_EQ(files.code, 0) << files.out;
  for (const auto& [name, c] : cases_of(dir / "files")) EXPECT_EQ(c["metrics"]["max_error"], 0.0) << name;
  // ... and with --format png a float target is quantised, which threshold 0 sees.
  ASSERT_EQ(run_gooch({"render", suite, "--format", "png", "--out", (dir / "png").string(), "--case",
                       "opaque-rgba32f"}).code,
            0);
  EXPECT_TRUE(fs::exists(dir / "png" / "opaque-rgba32f.png"));
  EXPECT_EQ(run_gooch({"check", suite, "--images", (dir / "png").string(), "--case", "opaque-rgba32f", "--out",
                       (dir / "png-check").string()})
                .code,
            2);
}

// A 16-bit PNG reference is read at 16 bits: a difference of 3/65535 (under
// half an 8-bit step) is seen, and measured exactly.
TEST_F(GlCheckImages, SixteenBitPngReferencesKeepTheirSixteenBits) {
  std::ofstream(dir / "suite" / "suite.toml") << R"([defaults]
resolution = 32
samples = 1
lighting = { model = "gooch" }
[[case]]
name = "sphere"
model = { procedural = "sphere" }
reference = "sphere16.png"
tolerance = { threshold = 0.0 }
)";
  ASSERT_EQ(run_gooch({"render", suite, "--out", (dir / "render").string()}).code, 0);
  ImageF reference = read_image((dir / "render" / "sphere.png").string());
  reference.at(16, 16, 1) += 3.0f / 65535.0f;
  WriteOptions w16;
  w16.depth = PixelDepth::u16;
  write_image((dir / "suite" / "sphere16.png").string(), reference, w16);
  const GoochRun r = check_images("check");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  const nlohmann::json c = cases_of(dir / "check")["sphere"];
  EXPECT_NEAR(c["metrics"]["max_error"].get<double>(), 3.0 / 65535, 1e-8) << c;
  EXPECT_EQ(c["metrics"]["count_over"], 1);
  EXPECT_EQ(c["metrics"]["max_x"], 16);
}

// gooch truth --analytic-sphere traces the exact sphere: the image no longer
// depends on the tessellation, which the mesh's truth does. No GL.
TEST(TruthCommand, AnalyticSphereIgnoresTheTessellation) {
  const fs::path dir = fresh_dir("truth-analytic");
  std::ofstream(dir / "suite" / "suite.toml") << R"([defaults]
resolution = 48
lighting = { model = "gooch" }
[[case]]
name = "coarse"
model = { procedural = "sphere", tessellation = 2 }
[[case]]
name = "fine"
model = { procedural = "sphere", tessellation = 6 }
[[case]]
name = "cube"
model = { procedural = "cube" }
)";
  const std::string suite = (dir / "suite").string();
  const auto truth = [&](const std::string& out, bool analytic) {
    std::vector<std::string> args = {"truth", suite, "--spp", "4", "--case", "coarse,fine", "--out",
                                     (dir / out).string()};
    if (analytic) args.push_back("--analytic-sphere");
    const GoochRun r = run_gooch(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return std::pair(read_image((dir / out / "coarse.exr").string()), read_image((dir / out / "fine.exr").string()));
  };
  const auto [mesh_coarse, mesh_fine] = truth("mesh", false);
  const auto [exact_coarse, exact_fine] = truth("exact", true);
  EXPECT_NE(mesh_coarse.pixels, mesh_fine.pixels);
  EXPECT_EQ(exact_coarse.pixels, exact_fine.pixels);
  EXPECT_NE(exact_coarse.pixels, mesh_coarse.pixels);
  const GoochRun cube = run_gooch({"truth", suite, "--case", "cube", "--analytic-sphere", "--out",
                                   (dir / "cube").string()});
  EXPECT_EQ(cube.code, 5);
  EXPECT_NE(cube.err.find("cube"), std::string::npos) << cube.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gooch
