// The PNG path without OpenImageIO (harness/image_io/png_codec.h): exact for
// every colour type and depth, straight alpha, colour chunks reported and not
// applied, damage and lying headers refused, and agreeing code for code with
// OpenImageIO (libpng) where both read the same file.
#include "harness/image_io/png_codec.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/image_io/image_backend.h"
#include "harness/image_io/image_io.h"
#include "tests/harness/image_io/png_builder.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
namespace tp = testing_png;

constexpr std::uint64_t kCap = kMaxImagePixels;

std::vector<std::uint32_t> ramp(std::size_t n, std::uint32_t max, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i <= max ? std::uint32_t(i) : std::uint32_t(rng() % (max + 1));
  return v;
}

// The float gooch must give for sample v of a `depth`-bit channel: 16 bits
// v/65535; 8 bits and below through the 8-bit code PNG scaling gives
// (v * 255 / (2^depth - 1), exact for depths 1, 2, 4, 8) over 255, as to_float.
float expected_value(std::uint32_t v, int depth) {
  if (depth == 16) return float(v) / 65535.0f;
  const std::uint32_t code = v * 255u / ((1u << depth) - 1u);
  return float(code) / 255.0f;
}

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("gooch-png-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(PngDecode, GreyAndColourAtEveryDepthExactly) {
  struct Case {
    int color_type, channels;
    std::vector<int> depths;
  } cases[] = {{0, 1, {1, 2, 4, 8, 16}}, {4, 2, {8, 16}}, {2, 3, {8, 16}}, {6, 4, {8, 16}}};
  const int w = 37, h = 11;  // odd width: sub-byte rows end mid-byte
  for (const Case& c : cases) {
    for (int depth : c.depths) {
      const std::uint32_t max = (1u << depth) - 1u;
      const std::vector<std::uint32_t> s = ramp(std::size_t(w * h * c.channels), max, std::uint32_t(depth));
      const std::string bytes = tp::png(w, h, depth, c.color_type, c.channels, s);
      png::PngInfo info;
      const ImageF img = png::decode("t.png", bytes, kCap, &info);
      ASSERT_EQ(img.width, w);
      ASSERT_EQ(img.height, h);
      ASSERT_EQ(img.channels, 4);
      EXPECT_EQ(info.bit_depth, depth);
      EXPECT_EQ(info.channels, c.channels);
      EXPECT_EQ(info.has_alpha, c.channels == 2 || c.channels == 4);
      int wrong = 0;
      for (int p = 0; p < w * h; ++p) {
        const std::uint32_t* px = &s[std::size_t(p * c.channels)];
        float want[4];
        if (c.channels <= 2) {
          want[0] = want[1] = want[2] = expected_value(px[0], depth);
          want[3] = c.channels == 2 ? expected_value(px[1], depth) : 1.0f;
        } else {
          for (int k = 0; k < 3; ++k) want[k] = expected_value(px[k], depth);
          want[3] = c.channels == 4 ? expected_value(px[3], depth) : 1.0f;
        }
        for (int k = 0; k < 4; ++k) wrong += img.pixels[std::size_t(p * 4 + k)] != want[k];
      }
      EXPECT_EQ(wrong, 0) << "colour type " << c.color_type << ", " << depth << " bits";
    }
  }
}

TEST(PngDecode, PaletteWithTransparencyAndTrnsOnGreyAndRgb) {
  // A 4-bit palette of 16 entries, the first 5 with tRNS alpha.
  std::string plte, trns;
  for (int i = 0; i < 16; ++i) plte += {char(i * 16), char(255 - i * 16), char(i * 7)};
  for (int i = 0; i < 5; ++i) trns.push_back(char(i * 60));
  const int w = 9, h = 5;
  const std::vector<std::uint32_t> idx = ramp(std::size_t(w * h), 15);
  for (int depth : {4, 8}) {
    const std::string bytes =
        tp::png(w, h, depth, 3, 1, idx, tp::chunk("PLTE", plte) + tp::chunk("tRNS", trns));
    png::PngInfo info;
    const ImageF img = png::decode("p.png", bytes, kCap, &info);
    EXPECT_EQ(info.channels, 4);
    EXPECT_TRUE(info.has_alpha);
    for (int p = 0; p < w * h; ++p) {
      const int i = int(idx[std::size_t(p)]);
      EXPECT_EQ(img.pixels[std::size_t(p * 4 + 0)], float(i * 16) / 255.0f);
      EXPECT_EQ(img.pixels[std::size_t(p * 4 + 1)], float(255 - i * 16) / 255.0f);
      EXPECT_EQ(img.pixels[std::size_t(p * 4 + 2)], float(i * 7) / 255.0f);
      EXPECT_EQ(img.pixels[std::size_t(p * 4 + 3)], i < 5 ? float(i * 60) / 255.0f : 1.0f) << "index " << i;
    }
  }
  // Grey 8-bit with tRNS value 7: that grey is transparent, every other opaque.
  {
    std::string t;
    t += {char(0), char(7)};
    const std::vector<std::uint32_t> s = {7, 8, 7, 0};
    const ImageF img = png::decode("g.png", tp::png(4, 1, 8, 0, 1, s, tp::chunk("tRNS", t)), kCap);
    EXPECT_EQ(img.at(0, 0, 3), 0.0f);
    EXPECT_EQ(img.at(0, 0, 0), 7.0f / 255.0f);  // the colour stays: straight alpha
    EXPECT_EQ(img.at(1, 0, 3), 1.0f);
    EXPECT_EQ(img.at(2, 0, 3), 0.0f);
    EXPECT_EQ(img.at(3, 0, 3), 1.0f);
  }
  // RGB 16-bit with tRNS (1000, 2000, 3000).
  {
    std::string t;
    for (std::uint32_t v : {1000u, 2000u, 3000u}) t += {char(v >> 8), char(v & 0xFF)};
    const std::vector<std::uint32_t> s = {1000, 2000, 3000, 1000, 2000, 3001};
    const ImageF img = png::decode("c.png", tp::png(2, 1, 16, 2, 3, s, tp::chunk("tRNS", t)), kCap);
    EXPECT_EQ(img.at(0, 0, 3), 0.0f);
    EXPECT_EQ(img.at(0, 0, 2), 3000.0f / 65535.0f);
    EXPECT_EQ(img.at(1, 0, 3), 1.0f);
  }
}

TEST(PngDecode, Adam7InterlacedIsTheSameImage) {
  const int w = 13, h = 10;
  const std::vector<std::uint32_t> s = ramp(std::size_t(w * h * 3), 255, 7);
  png::PngInfo info;
  const ImageF a = png::decode("i.png", tp::png_adam7(w, h, 3, s), kCap, &info);
  const ImageF b = png::decode("n.png", tp::png(w, h, 8, 2, 3, s), kCap);
  EXPECT_TRUE(info.interlaced);
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST(PngDecode, ColourChunksAreReportedAndNotApplied) {
  const std::vector<std::uint32_t> s = {0, 64, 128, 255};
  std::string gama;
  tp::put32(gama, 45455);  // 1/2.2
  std::string chrm;
  for (int i = 0; i < 8; ++i) tp::put32(chrm, std::uint32_t(30000 + i));
  const std::string srgb(1, '\0');
  const std::string extra = tp::chunk("gAMA", gama) + tp::chunk("cHRM", chrm) + tp::chunk("sRGB", srgb);
  png::PngInfo info;
  const ImageF with = png::decode("g.png", tp::png(4, 1, 8, 0, 1, s, extra), kCap, &info);
  const ImageF without = png::decode("n.png", tp::png(4, 1, 8, 0, 1, s), kCap);
  EXPECT_EQ(with.pixels, without.pixels);
  EXPECT_EQ(info.colour_chunks, (std::vector<std::string>{"gAMA", "cHRM", "sRGB"}));
}

TEST(PngDecode, LyingHeadersAndDamageAreRefusedNamingTheFile) {
  const std::vector<std::uint32_t> s(16, 9);
  const std::string good = tp::png(4, 4, 8, 0, 1, s);
  const auto refused = [](const std::string& bytes, const std::string& want) {
    try {
      png::decode("bad.png", bytes, kCap);
      ADD_FAILURE() << "decoded: expected '" << want << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  // A header promising 60000 x 60000 pixels over a few bytes: refused from
  // the header, before 57 GB of floats could be allocated.
  refused(tp::signature() + tp::ihdr(60000, 60000, 8, 6) + tp::chunk("IDAT", tp::deflate(std::string(10, '\0'))) +
              tp::chunk("IEND", ""),
          "unsupported image size 60000x60000");
  refused(good.substr(0, good.size() - 20), "cannot decode");        // cut inside the image data
  refused(good.substr(0, 20), "header");                              // cut inside IHDR
  refused("", "the file is empty");
  refused("GIF89a not a png", "not a PNG");
  std::string bad_crc = tp::signature() + tp::chunk("IHDR", tp::ihdr(4, 4, 8, 0).substr(8, 13), true) +
                        good.substr(8 + 25);
  refused(bad_crc, "checksum");
  refused(tp::signature() + tp::ihdr(4, 4, 3, 0) + good.substr(8 + 25), "header");  // 3-bit grey does not exist
  // Rows that inflate to less than the header promises.
  refused(tp::signature() + tp::ihdr(4, 4, 8, 0) + tp::chunk("IDAT", tp::deflate(std::string(6, '\0'))) +
              tp::chunk("IEND", ""),
          "cannot decode");
  // Both caps: a smaller pixel cap refuses a good file too.
  try {
    png::decode("cap.png", good, 15);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("4x4 (at most 15 pixels)"), std::string::npos) << e.what();
  }
}

TEST(PngEncode, SixteenBitsRoundTripEveryCode) {
  // Every 16-bit code once, in a 256 x 256 grey image and in each channel of RGBA.
  ImageF grey(256, 256, 1);
  for (std::size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = float(i) / 65535.0f;
  WriteOptions o;
  o.depth = PixelDepth::u16;
  const std::vector<unsigned char> bytes = png::encode("g16.png", grey, o);
  const std::string_view view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  png::PngInfo info;
  const ImageF back = png::decode("g16.png", view, kCap, &info);
  EXPECT_EQ(info.bit_depth, 16);
  EXPECT_EQ(info.channels, 1);
  int wrong = 0;
  for (std::size_t i = 0; i < grey.pixels.size(); ++i) {
    for (int k = 0; k < 3; ++k) wrong += back.pixels[i * 4 + std::size_t(k)] != grey.pixels[i];
  }
  EXPECT_EQ(wrong, 0);
}

// Row filters off (WriteOptions::png_row_filters, for the FLIP map) is
// another encoding of the same pixels: both decode to every byte put in, and
// the option reaches the encoder (a gradient, which per-row filters compress
// differently, gives other bytes).
TEST(PngEncode, RowFiltersOffIsLosslessAndReachesTheEncoder) {
  Image8 img(64, 48, 3);
  std::mt19937 rng(7);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      img.at(x, y, 0) = std::uint8_t(4 * x);
      img.at(x, y, 1) = std::uint8_t(5 * y);
      img.at(x, y, 2) = std::uint8_t(rng() & 0x0F);
    }
  }
  WriteOptions filtered, unfiltered;
  unfiltered.png_row_filters = false;
  std::vector<std::vector<unsigned char>> encodings;
  for (const WriteOptions& o : {filtered, unfiltered}) {
    encodings.push_back(png::encode("f.png", img, o));
    const std::vector<unsigned char>& bytes = encodings.back();
    const ImageF back =
        png::decode("f.png", std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), kCap);
    int wrong = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        for (int k = 0; k < 3; ++k) wrong += std::lround(back.at(x, y, k) * 255.0f) != img.at(x, y, k);
      }
    }
    EXPECT_EQ(wrong, 0) << (o.png_row_filters ? "filtered" : "unfiltered");
  }
  EXPECT_NE(encodings[0], encodings[1]);
}

TEST(PngEncode, StraightAlphaKeepsColourUnderAnyAlpha) {
  ImageF img(4, 1, 4);
  const float px[4][4] = {{1, 1, 1, 0}, {0.2f, 0.6f, 1.0f, 0.5f}, {1, 0, 0, 1.0f / 255}, {0, 0, 0, 0}};
  for (int x = 0; x < 4; ++x)
    for (int k = 0; k < 4; ++k) img.at(x, 0, k) = float(std::lround(px[x][k] * 255)) / 255.0f;
  for (PixelDepth depth : {PixelDepth::u8, PixelDepth::u16}) {
    WriteOptions o;
    o.depth = depth;
    const std::vector<unsigned char> bytes = png::encode("a.png", img, o);
    const ImageF back =
        png::decode("a.png", std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), kCap);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
      EXPECT_NEAR(back.pixels[i], img.pixels[i], depth == PixelDepth::u8 ? 0.0f : 0.5f / 65535.0f) << i;
    }
  }
}

// OpenImageIO (libpng) and the direct path read the same samples: for files
// gooch's encoder wrote, and for files OpenImageIO wrote. Codes compared, so
// the check is exact whatever each does in float.
TEST(PngDecode, AgreesWithOpenImageIoCodeForCode) {
  const fs::path dir = temp_dir();
  ImageF img(23, 7, 4);
  std::mt19937 rng(3);
  for (float& v : img.pixels) v = float(rng() % 256) / 255.0f;
  for (int x = 0; x < 23; ++x) img.at(x, 0, 3) = float(x) / 22.0f;  // alpha from 0 up: association would show
  for (PixelDepth depth : {PixelDepth::u8, PixelDepth::u16}) {
    WriteOptions o;
    o.depth = depth;
    const double scale = depth == PixelDepth::u8 ? 255.0 : 65535.0;
    const std::vector<unsigned char> ours = png::encode("x.png", img, o);
    const std::vector<unsigned char> theirs = image_backend().encode_float((dir / "x.png").string(), img, o);
    for (const auto* bytes : {&ours, &theirs}) {
      const std::string b(bytes->begin(), bytes->end());
      const ImageF a = png::decode("x.png", b, kCap);
      const ImageF c = image_backend().decode("x.png", b, kCap, nullptr);
      ASSERT_EQ(a.pixels.size(), c.pixels.size());
      int wrong = 0;
      for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        wrong += std::lround(double(a.pixels[i]) * scale) != std::lround(double(c.pixels[i]) * scale);
        wrong += std::lround(double(a.pixels[i]) * scale) != std::lround(double(img.pixels[i]) * scale);
      }
      EXPECT_EQ(wrong, 0) << (bytes == &ours ? "gooch's file" : "OpenImageIO's file") << ", "
                          << (depth == PixelDepth::u8 ? 8 : 16) << " bits";
    }
  }
  // Files built by hand, palettes and sub-byte grey included.
  std::string plte;
  for (int i = 0; i < 4; ++i) plte += {char(i * 80), char(10 + i), char(200 - i * 50)};
  const std::string trns = {char(0), char(128)};
  const std::vector<std::string> files = {
      tp::png(5, 3, 2, 3, 1, ramp(15, 3), tp::chunk("PLTE", plte) + tp::chunk("tRNS", trns)),
      tp::png(9, 2, 4, 0, 1, ramp(18, 15)), tp::png(9, 2, 1, 0, 1, ramp(18, 1)),
      tp::png(6, 2, 16, 4, 2, ramp(24, 65535)), tp::png_adam7(11, 9, 4, ramp(11 * 9 * 4, 255))};
  for (std::size_t f = 0; f < files.size(); ++f) {
    const ImageF a = png::decode("h.png", files[f], kCap);
    const ImageF c = image_backend().decode("h.png", files[f], kCap, nullptr);
    int wrong = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
      wrong += std::lround(double(a.pixels[i]) * 65535.0) != std::lround(double(c.pixels[i]) * 65535.0);
    }
    EXPECT_EQ(wrong, 0) << "file " << f;
  }
  fs::remove_all(dir);
}

// write_image, read_image and read_image_metadata on a .png take libspng
// (png_codec.h), never OpenImageIO: each is told apart by something only the
// direct path produces.
TEST(PngFiles, ReadAndWriteGoThroughTheDirectPathWithTextChunks) {
  const fs::path dir = temp_dir();
  const std::string path = (dir / "m.png").string();
  ImageF img(3, 2, 4, 0.5f);
  WriteOptions o;
  o.metadata["gooch:case"] = "sphere";
  write_image(path, img, o);
  // Written: byte for byte what png::encode gives (OpenImageIO's libpng
  // writes other bytes for the same image).
  const std::string written = read_input_file(path, kMaxImageFileBytes, "image");
  const std::vector<unsigned char> direct = png::encode(path, img, o);
  const std::vector<unsigned char> oiio = image_backend().encode_float(path, img, o);
  ASSERT_NE(direct, oiio) << "the two encoders write the same bytes: this test cannot tell them apart";
  EXPECT_EQ(written, std::string(direct.begin(), direct.end()));

  ImageFileInfo info;
  const ImageF back = read_image(path, &info);
  EXPECT_EQ(info.format, "png");
  EXPECT_EQ(info.sample_type, "8-bit");
  EXPECT_EQ(info.channels, 4);
  EXPECT_EQ(back.width, 3);
  // Text: exactly the file's tEXt chunks, as libspng reads them (OpenImageIO
  // adds its own attributes).
  const auto meta = read_image_metadata(path);
  EXPECT_EQ(meta.at("gooch:case"), "sphere");
  EXPECT_EQ(meta.at("Software").rfind("gooch ", 0), 0u);
  const auto oiio_meta = image_backend().decode_metadata(path, written);
  ASSERT_NE(png::decode_text(path, written), oiio_meta) << "both readers give the same text";
  EXPECT_EQ(meta, png::decode_text(path, written));

  // Read: a palette file, which libspng's path reports as a palette and
  // OpenImageIO as the 8-bit RGB it expands it to.
  std::string plte;
  for (int i = 0; i < 4; ++i) plte += {char(i * 80), char(10 + i), char(200 - i * 50)};
  const std::string palette = tp::png(5, 3, 2, 3, 1, ramp(15, 3), tp::chunk("PLTE", plte));
  const std::string palette_path = (dir / "p.png").string();
  write_file_atomically(palette_path, palette);
  ImageFileInfo oiio_info;
  (void)image_backend().decode(palette_path, palette, kCap, &oiio_info);
  ImageFileInfo read_info;
  (void)read_image(palette_path, &read_info);
  EXPECT_EQ(read_info.sample_type, "2-bit palette");
  EXPECT_NE(oiio_info.sample_type, read_info.sample_type);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gooch
