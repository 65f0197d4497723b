// gooch compare end to end, as a user runs it: files written here with known
// pixels, the command run as a process, its exit code, text and JSON read
// back. Expected metrics are derived from the pixels put in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "harness/compare/flip.h"
#include "harness/compare/image_compare.h"
#include "harness/image_io/image_io.h"
#include "tests/reliability/gooch_process.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
using testing::GoochRun;
using testing::run_gooch;

// A 64x48 picture with hard edges: a dark background, a bright rectangle, a
// gradient band; opaque.
ImageF picture(int dx = 0) {
  ImageF image(64, 48, 4, 1.0f);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const bool box = x - dx >= 20 && x - dx < 40 && y >= 10 && y < 30;
      image.at(x, y, 0) = box ? 0.9f : 0.1f;
      image.at(x, y, 1) = box ? 0.8f : float(y) / 255.0f;
      image.at(x, y, 2) = box ? 0.2f : 0.3f;
    }
  }
  return image;
}

class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("gooch-compare-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string file(const std::string& name, const ImageF& image, const WriteOptions& w = {}) const {
    const std::string path = (dir / name).string();
    write_image(path, image, w);
    return path;
  }
  static nlohmann::json json_of(const GoochRun& r) {
    try {
      return nlohmann::json::parse(r.out);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out << r.err;
      return {};
    }
  }
  fs::path dir;
};

TEST_F(CompareCommand, IdenticalImagesPass) {
  const std::string a = file("a.png", picture()), b = file("b.png", picture());
  const GoochRun r = run_gooch({"compare", a, b});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("verdict    PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PSNR       inf (identical)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("64x48, png 8-bit RGBA"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("channels   RGB: both images are opaque"), std::string::npos) << r.out;
}

TEST_F(CompareCommand, OnePixelShiftPassesWithShiftRadiusOneOnly) {
  const std::string a = file("a.png", picture()), b = file("b.png", picture(1));
  const GoochRun strict = run_gooch({"compare", a, b, "--json"});
  EXPECT_EQ(strict.code, 2) << strict.out << strict.err;
  // The box's left and right columns moved: 2 columns of 20 pixels.
  EXPECT_EQ(json_of(strict)["metrics"]["count_over"], 40);
  EXPECT_EQ(json_of(strict)["metrics"]["count_fail"], 40);
  const GoochRun shifted = run_gooch({"compare", a, b, "--shift-radius", "1", "--json"});
  EXPECT_EQ(shifted.code, 0) << shifted.out << shifted.err;
  EXPECT_EQ(json_of(shifted)["metrics"]["count_over"], 40);
  EXPECT_EQ(json_of(shifted)["metrics"]["count_fail"], 0);
  // The suite's spelling of the option means the same.
  EXPECT_EQ(run_gooch({"compare", a, b, "--shift_radius", "1"}).code, 0);
}

// picture() on the 8-bit grid, as a PNG holds it.
ImageF picture8(int dx = 0) { return to_float(to_8bit(picture(dx))); }

TEST_F(CompareCommand, NoiseMetricsAreTheOnesOfThePixels) {
  const ImageF ref = picture8();
  ImageF test = ref;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> step(-4, 4);
  double sum = 0, sum2 = 0;
  std::size_t over = 0;
  for (int y = 0; y < ref.height; ++y) {
    for (int x = 0; x < ref.width; ++x) {
      bool differs = false;
      for (int c = 0; c < 3; ++c) {
        // Stay on the 8-bit grid, so the file holds exactly this value.
        const int code = std::clamp(int(std::lround(ref.at(x, y, c) * 255.0f)) + step(rng), 0, 255);
        test.at(x, y, c) = float(code) / 255.0f;
        const double d = std::fabs(double(test.at(x, y, c)) - double(ref.at(x, y, c)));
        sum += d;
        sum2 += d * d;
        differs = differs || d > 2.0 / 255 + 1e-9;
      }
      over += differs;
    }
  }
  const double values = double(ref.width * ref.height * 3);
  const std::string a = file("a.png", ref), b = file("b.png", test);
  const GoochRun r = run_gooch({"compare", a, b, "--json"});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  const nlohmann::json j = json_of(r);
  EXPECT_EQ(j["channels"], "RGB");
  EXPECT_NEAR(j["metrics"]["mean_abs"].get<double>(), sum / values, 1e-7);
  EXPECT_NEAR(j["metrics"]["rms"].get<double>(), std::sqrt(sum2 / values), 1e-7);
  EXPECT_NEAR(j["metrics"]["psnr"].get<double>(), 10 * std::log10(values / sum2), 1e-5);
  EXPECT_NEAR(j["metrics"]["max_error"].get<double>(), 4.0 / 255, 1e-7);
  EXPECT_EQ(j["metrics"]["count_over"].get<std::size_t>(), over);
  EXPECT_EQ(j["verdict"], "fail");
  // A threshold above the noise passes; one fraction above the count passes too.
  EXPECT_EQ(run_gooch({"compare", a, b, "--threshold", "0.016"}).code, 0);
  const std::string fraction = std::to_string(double(over) / double(ref.width * ref.height) + 1e-6);
  EXPECT_EQ(run_gooch({"compare", a, b, "--max-fraction", fraction}).code, 0);
  // ... and warns when warn_fraction is below it (exit 1).
  const GoochRun warn = run_gooch({"compare", a, b, "--max-fraction", fraction, "--warn-fraction", "0"});
  EXPECT_EQ(warn.code, 1) << warn.out;
  EXPECT_NE(warn.out.find("verdict    WARN"), std::string::npos) << warn.out;
  // hard_max below the noise's largest step fails what max_fraction allowed.
  EXPECT_EQ(run_gooch({"compare", a, b, "--max-fraction", fraction, "--hard-max", "0.0125"}).code, 2);
}

TEST_F(CompareCommand, TextNamesTheLargestDifferenceAndItsChannel) {
  ImageF test = picture();
  test.at(5, 7, 2) = 1.0f;  // B was 0.3 (76.5 -> code 77)
  const std::string a = file("a.png", picture()), b = file("b.png", test);
  const GoochRun r = run_gooch({"compare", a, b});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("at (5, 7) in B"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 pixels (0.03255%) differ by more than 2/255"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict    FAIL"), std::string::npos) << r.out;
}

TEST_F(CompareCommand, UnrelatedImagesFail) {
  ImageF other(64, 48, 4, 1.0f);
  for (std::size_t i = 0; i < other.pixels.size(); ++i) {
    if (i % 4 != 3) other.pixels[i] = float((i * 2654435761u) % 256) / 255.0f;
  }
  const GoochRun r = run_gooch({"compare", file("a.png", picture()), file("b.png", other), "--flip", "--json"});
  EXPECT_EQ(r.code, 2);
  const nlohmann::json j = json_of(r);
  EXPECT_GT(j["metrics"]["fraction_failing"].get<double>(), 0.9);
  EXPECT_GT(j["flip"]["mean"].get<double>(), 0.3);
}

TEST_F(CompareCommand, MismatchedSizesAreExitSixNamingBoth) {
  const std::string a = file("a.png", ImageF(5, 4, 4, 1.0f)), b = file("b.png", ImageF(4, 5, 4, 1.0f));
  const GoochRun r = run_gooch({"compare", a, b});
  EXPECT_EQ(r.code, 6);
  EXPECT_NE(r.err.find(a + " is 5x4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(b + " is 4x5"), std::string::npos) << r.err;
}

// The sizes come from the headers: a PNG declaring 16384x16384 whose
// pixel data is cut off (the reliability corpus's) is a size mismatch, told
// without decoding it, in a small peak memory.
TEST_F(CompareCommand, SizesThatDifferAreToldFromTheHeadersWithoutDecoding) {
  const std::string a = file("a.png", picture());
  const std::string big =
      (fs::path(GOOCH_SOURCE_DIR) / "tests/reliability/corpus/images/declares_16384x16384.png").string();
  for (const auto& [reference, test] : {std::pair{a, big}, {big, a}}) {
    const GoochRun r = run_gooch({"compare", reference, test});
    EXPECT_EQ(r.code, 6) << r.err;
    EXPECT_NE(r.err.find(big + " is 16384x16384"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(from their headers; not decoded)"), std::string::npos) << r.err;
    EXPECT_LT(r.max_rss_kb, 256L << 10) << "compare took " << r.max_rss_kb << " KB at its peak";
  }
}

// An output named like an input would replace the image being judged:
// refused (exit 5) before anything is read or written, through a symbolic
// link or a hard link too.
TEST_F(CompareCommand, AnOutputThatIsAnInputIsRefused) {
  const std::string a = file("a.png", picture()), b = file("b.png", picture(3));
  const std::string before = testing::slurp(a);
  fs::create_symlink(a, dir / "link.png");
  fs::create_hard_link(b, dir / "hard.png");
  const std::string link = (dir / "link.png").string(), hard = (dir / "hard.png").string();
  const std::string dotted = (dir / "." / "a.png").string();
  struct Slip {
    std::vector<std::string> outputs;
    std::string message;
  } slips[] = {{{"--diff", a}, "--diff " + a + " is the reference image " + a},
               {{"--mask", b}, "--mask " + b + " is the test image " + b},
               {{"--flip-map", dotted}, "--flip-map " + dotted + " is the reference image " + a},
               {{"--diff", link}, "--diff " + link + " is the reference image " + a},
               {{"--mask", hard}, "--mask " + hard + " is the test image " + b},
               {{"--diff", (dir / "d.png").string(), "--mask", (dir / "d.png").string()},
                "--mask " + (dir / "d.png").string() + " is the output of --diff"}};
  for (const Slip& slip : slips) {
    std::vector<std::string> args = {"compare", a, b};
    args.insert(args.end(), slip.outputs.begin(), slip.outputs.end());
    const GoochRun r = run_gooch(args);
    EXPECT_EQ(r.code, 5) << r.err;
    EXPECT_NE(r.err.find(slip.message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("compare never writes over its inputs"), std::string::npos) << r.err;
  }
  EXPECT_EQ(testing::slurp(a), before);
  EXPECT_FALSE(fs::exists(dir / "d.png"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
}

// An output in a format gooch does not write is refused before anything is
// read (exit 5 naming the option and the extensions gooch writes), not found
// after the comparison (it was exit 7): with inputs that do not exist and a
// suite that does not exist, the answer is still the option's.
TEST_F(CompareCommand, AnOutputGoochCannotWriteIsRefusedBeforeReading) {
  const std::string a = file("a.png", picture()), b = file("b.png", picture(3));
  const std::string missing = (dir / "missing.png").string();
  for (const char* option : {"--diff", "--mask", "--flip-map"}) {
    const std::string out = (dir / "x.xyz").string();
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"compare", a, b, option, out},
          std::vector<std::string>{"compare", missing, missing, option, out},
          std::vector<std::string>{"compare", a, b, "--tolerance-from", (dir / "none.toml").string(), "--case", "c",
                                   option, out}}) {
      const GoochRun r = run_gooch(args);
      EXPECT_EQ(r.code, 5) << r.err;
      EXPECT_NE(r.err.find(std::string(option) + " " + out), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(".png, .exr, .tif or .tiff"), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("missing.png"), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("none.toml"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(out));
  }
  // No extension at all is refused the same way.
  EXPECT_EQ(run_gooch({"compare", a, b, "--diff", (dir / "diff").string()}).code, 5);
  // Every extension the message names is written (any case), and read back
  // at the image's size.
  for (const char* name : {"d.png", "d.exr", "d.tif", "d.tiff", "D.PNG"}) {
    const std::string out = (dir / name).string();
    const GoochRun r = run_gooch({"compare", a, b, "--diff", out});
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    ASSERT_TRUE(fs::exists(out)) << name;
    EXPECT_EQ(read_image_info(out).width, 64) << name;
  }
}

TEST_F(CompareCommand, UnreadableFilesAreExitSixNamingTheFile) {
  const std::string a = file("a.png", picture());
  const std::string cut = (dir / "cut.png").string();
  {
    const std::string bytes = testing::slurp(a);
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const std::string missing = (dir / "missing.png").string();
  for (const std::string& bad : {cut, missing}) {
    const GoochRun r = run_gooch({"compare", a, bad});
    EXPECT_EQ(r.code, 6) << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_EQ(run_gooch({"compare", bad, a}).code, 6);
  }
  const std::string text = (dir / "notes.txt").string();
  std::ofstream(text) << "not an image\n";
  const GoochRun r = run_gooch({"compare", a, text});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
}

TEST_F(CompareCommand, SixteenBitPngKeepsItsSixteenBits) {
  ImageF ref(8, 8, 4, 1.0f), test(8, 8, 4, 1.0f);
  for (std::size_t i = 0; i < ref.pixels.size(); ++i) {
    if (i % 4 == 3) continue;
    ref.pixels[i] = float(1000 + 37 * i) / 65535.0f;
    test.pixels[i] = ref.pixels[i];
  }
  test.at(3, 2, 1) = float(1000 + 37 * (4 * (2 * 8 + 3) + 1) + 3) / 65535.0f;  // 3 codes of 65535 up
  WriteOptions w16;
  w16.depth = PixelDepth::u16;
  const std::string a = file("a.png", ref, w16), b = file("b.png", test, w16);
  const GoochRun r = run_gooch({"compare", a, b, "--threshold", "0", "--json"});
  EXPECT_EQ(r.code, 2) << r.err;
  const nlohmann::json j = json_of(r);
  EXPECT_EQ(j["test"]["sample_type"], "16-bit");
  EXPECT_NEAR(j["metrics"]["max_error"].get<double>(), 3.0 / 65535, 1e-9);  // below one 8-bit step
  EXPECT_EQ(j["metrics"]["max_x"], 3);
  EXPECT_EQ(j["metrics"]["max_y"], 2);
  EXPECT_EQ(j["metrics"]["count_over"], 1);
  EXPECT_EQ(run_gooch({"compare", a, b}).code, 0);  // within 2/255
}

TEST_F(CompareCommand, FloatExrInputsAreComparedAtFullPrecision) {
  ImageF ref(8, 8, 4, 1.0f), test(8, 8, 4, 1.0f);
  for (std::size_t i = 0; i < ref.pixels.size(); ++i) {
    if (i % 4 != 3) ref.pixels[i] = test.pixels[i] = 0.1f + 0.01f * float(i % 13);
  }
  test.at(6, 1, 0) = ref.at(6, 1, 0) + 1e-5f;
  WriteOptions f32;
  f32.depth = PixelDepth::f32;
  const std::string a = file("a.exr", ref, f32), b = file("b.exr", test, f32);
  const GoochRun r = run_gooch({"compare", a, b, "--threshold", "0", "--json"});
  EXPECT_EQ(r.code, 2) << r.err;
  const nlohmann::json j = json_of(r);
  EXPECT_EQ(j["test"]["format"], "openexr");
  EXPECT_EQ(j["test"]["sample_type"], "float");
  EXPECT_DOUBLE_EQ(j["metrics"]["max_error"].get<double>(), double(test.at(6, 1, 0)) - double(ref.at(6, 1, 0)));
  EXPECT_EQ(j["metrics"]["max_x"], 6);
  // TIFF (16-bit) and JPEG through OpenImageIO too.
  WriteOptions u16;
  u16.depth = PixelDepth::u16;
  const GoochRun tiff = run_gooch({"compare", file("t.png", picture8()), file("t.tif", picture8(), u16), "--json"});
  EXPECT_EQ(tiff.code, 0) << tiff.err;
  EXPECT_EQ(json_of(tiff)["test"]["format"], "tiff");
  EXPECT_LT(json_of(tiff)["metrics"]["max_error"].get<double>(), 1e-6);
  const GoochRun jpeg = run_gooch({"compare", file("j.png", picture8()), file("j.jpg", picture8()), "--json"});
  EXPECT_EQ(json_of(jpeg)["test"]["format"], "jpeg") << jpeg.err;
  EXPECT_GT(json_of(jpeg)["metrics"]["max_error"].get<double>(), 0.0);  // lossy
  // A PNG against an EXR of the same values: identical.
  EXPECT_EQ(run_gooch({"compare", file("p.png", picture8()), file("p.exr", picture8(), f32), "--threshold", "0"}).code,
            0);
}

TEST_F(CompareCommand, GreyReadsAsEqualRgb) {
  ImageF grey(16, 16, 1), rgb(16, 16, 3);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float v = float(x * 16 + y) / 255.0f;
      grey.at(x, y, 0) = v;
      for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = v;
    }
  }
  const std::string g = file("grey.png", grey), c = file("rgb.png", rgb);
  const GoochRun r = run_gooch({"compare", g, c, "--threshold", "0"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("png 8-bit grey"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("channels   RGB: neither image has alpha"), std::string::npos) << r.out;
  rgb.at(3, 3, 1) += 10.0f / 255.0f;
  const GoochRun changed = run_gooch({"compare", g, file("rgb2.png", rgb)});
  EXPECT_EQ(changed.code, 2);
  EXPECT_NE(changed.out.find("at (3, 3) in G"), std::string::npos) << changed.out;
}

TEST_F(CompareCommand, AlphaIsComparedUnlessChannelsRgb) {
  ImageF ref = picture(), test = picture();
  for (int x = 0; x < 64; ++x) test.at(x, 0, 3) = 0.5f;  // one row half transparent, colour unchanged
  const std::string a = file("a.png", ref), b = file("b.png", test);
  const GoochRun automatic = run_gooch({"compare", a, b});
  EXPECT_EQ(automatic.code, 2) << automatic.out;
  EXPECT_NE(automatic.out.find("channels   RGBA: the test's alpha is not 1 everywhere"), std::string::npos) << automatic.out;
  EXPECT_NE(automatic.out.find("in A"), std::string::npos) << automatic.out;
  EXPECT_EQ(run_gooch({"compare", a, b, "--channels", "rgba"}).code, 2);
  const GoochRun rgb = run_gooch({"compare", a, b, "--channels", "rgb", "--json"});
  EXPECT_EQ(rgb.code, 0) << rgb.out;
  EXPECT_EQ(json_of(rgb)["channels"], "RGB");
  // Straight alpha: the colour of the half-transparent row is read as stored.
  EXPECT_EQ(json_of(rgb)["metrics"]["max_error"], 0.0);
  EXPECT_EQ(run_gooch({"compare", a, b, "--channels", "bgr"}).code, 5);
}

TEST_F(CompareCommand, FlipMatchesTheInSuiteComparisonAndItsMapIsMagma) {
  ImageF ref = picture(), test = picture(1);
  for (int x = 0; x < 64; ++x) test.at(x, 40, 0) = 0.6f;
  const std::string a = file("a.png", ref), b = file("b.png", test);
  const std::string map = (dir / "flip.png").string(), diff = (dir / "diff.png").string(),
                    mask = (dir / "mask.png").string();
  const GoochRun r = run_gooch({"compare", a, b, "--flip-mean", "1", "--flip-percentile", "95", "1", "--json",
                                "--flip-map", map, "--diff", diff, "--mask", mask});
  EXPECT_EQ(r.code, 2) << r.err;  // the pixels still fail the default threshold
  const nlohmann::json j = json_of(r);
  // What check computes for the pair (the suite runner's call), on the
  // images as the files hold them, alpha left out as compare's RGB does.
  ImageF ref_read = read_image(a), test_read = read_image(b);
  compare::Tolerance t;
  t.flip_mean = 1.0;
  t.flip_percentile = std::pair(95.0, 1.0);
  ImageF flip_map;
  const compare::CompareResults in_suite = compare::compare_images(test_read, ref_read, t, &flip_map);
  ASSERT_TRUE(in_suite.flip_mean.has_value());
  EXPECT_GT(*in_suite.flip_mean, 0.001);
  EXPECT_NEAR(j["flip"]["mean"].get<double>(), *in_suite.flip_mean, 1e-6);
  EXPECT_NEAR(j["metrics"]["flip_mean"].get<double>(), *in_suite.flip_mean, 1e-6);
  EXPECT_NEAR(j["metrics"]["flip_percentile"][1].get<double>(), in_suite.flip_percentile->second, 1e-6);
  // The map file is the magma of that map, pixel for pixel (8-bit).
  const Image8 expected = to_8bit(compare::magma(flip_map));
  const Image8 written = to_8bit(read_image(map));
  ASSERT_EQ(written.width, 64);
  EXPECT_EQ(written.pixels, expected.pixels);
  const Image8 expected_mask = to_8bit(compare::error_mask(test_read, ref_read, compare::Tolerance{}));
  EXPECT_EQ(to_8bit(read_image(mask)).pixels, expected_mask.pixels);
  const Image8 expected_diff = to_8bit(compare::difference_image(test_read, ref_read, 10.0));
  EXPECT_EQ(to_8bit(read_image(diff)).pixels, expected_diff.pixels);
  // A FLIP bound that the pair exceeds fails on FLIP alone.
  const std::string bound = std::to_string(*in_suite.flip_mean * 0.5);
  const GoochRun tight = run_gooch({"compare", a, b, "--threshold", "1", "--flip-mean", bound});
  EXPECT_EQ(tight.code, 2) << tight.out;
  EXPECT_NE(tight.out.find("FLIP"), std::string::npos) << tight.out;
  EXPECT_EQ(run_gooch({"compare", a, b, "--threshold", "1", "--flip-mean", "1"}).code, 0);
}

TEST_F(CompareCommand, ToleranceFromASuiteCase) {
  ImageF test = picture();
  for (int x = 0; x < 64; ++x) test.at(x, 2, 1) += 0.03f;  // 7.65 codes: over 2/255, under 0.04
  const std::string a = file("a.png", picture()), b = file("b.png", test);
  fs::create_directories(dir / "suite");
  std::ofstream(dir / "suite" / "suite.toml") << R"([defaults]
resolution = 16
lighting = { model = "gooch" }
[[case]]
name = "loose"
model = { procedural = "sphere" }
tolerance = { threshold = 0.04 }
truth_tolerance = { threshold = 0.01 }
[[case]]
name = "strict"
model = { procedural = "sphere" }
)";
  const std::string suite = (dir / "suite").string();
  EXPECT_EQ(run_gooch({"compare", a, b}).code, 2);
  const GoochRun loose = run_gooch({"compare", a, b, "--tolerance-from", suite, "--case", "loose", "--json"});
  EXPECT_EQ(loose.code, 0) << loose.out << loose.err;
  EXPECT_NEAR(json_of(loose)["tolerance"]["threshold"].get<double>(), 0.04, 1e-12);
  EXPECT_EQ(run_gooch({"compare", a, b, "--tolerance-from", suite, "--case", "strict"}).code, 2);
  EXPECT_EQ(run_gooch({"compare", a, b, "--tolerance-from", suite, "--case", "loose", "--table", "truth_tolerance"}).code,
            2);
  // An option given beside it wins over the case's field.
  EXPECT_EQ(run_gooch({"compare", a, b, "--tolerance-from", suite, "--case", "loose", "--threshold", "0.01"}).code, 2);
  const GoochRun unknown = run_gooch({"compare", a, b, "--tolerance-from", suite, "--case", "nope"});
  EXPECT_EQ(unknown.code, 5);
  EXPECT_NE(unknown.err.find("no case 'nope'"), std::string::npos) << unknown.err;
  EXPECT_EQ(run_gooch({"compare", a, b, "--tolerance-from", suite}).code, 5);
  EXPECT_EQ(run_gooch({"compare", a, b, "--case", "loose"}).code, 5);
}

TEST_F(CompareCommand, OptionValuesOutsideTheSuiteRangesAreExitFive) {
  const std::string a = file("a.png", picture());
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--threshold", "1.5"}, {"--shift-radius", "9"}, {"--shift-radius", "0.5"},
        {"--max-fraction", "x"}, {"--flip-percentile", "0", "0.5"}, {"--flip-percentile", "50", "2"}}) {
    std::vector<std::string> args = {"compare", a, a};
    args.insert(args.end(), bad.begin(), bad.end());
    const GoochRun r = run_gooch(args);
    EXPECT_EQ(r.code, 5) << bad[0] << " " << bad[1] << ": " << r.err;
    EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace gooch
