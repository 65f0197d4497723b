#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "harness/core/error.h"
#include "harness/image_io/image_io.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("gooch-image-io-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

ImageF gradient(int w, int h) {
  ImageF img(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      img.at(x, y, 0) = float(x) / float(w - 1);
      img.at(x, y, 1) = float(y) / float(h - 1);
      img.at(x, y, 2) = 0.25f;
    }
  return img;
}

TEST(ImageIo, RoundTripsEachFormatWithinItsQuantisation) {
  const ImageF img = gradient(17, 9);
  const fs::path dir = temp_dir();
  struct Case {
    const char* name;
    PixelDepth depth;
    float tolerance;  // half a step of the file's quantisation
  } cases[] = {{"a8.png", PixelDepth::u8, 0.5f / 255.0f},
               {"a16.png", PixelDepth::u16, 0.5f / 65535.0f},
               {"a.exr", PixelDepth::f32, 0.0f},
               {"h.exr", PixelDepth::f16, 1.0f / 2048.0f},
               {"a.tif", PixelDepth::f32, 0.0f}};
  for (const Case& c : cases) {
    const std::string path = (dir / c.name).string();
    WriteOptions o;
    o.depth = c.depth;
    o.metadata["gooch:test"] = "yes";
    write_image(path, img, o);
    const ImageF back = read_image(path);
    ASSERT_EQ(back.width, img.width) << c.name;
    ASSERT_EQ(back.height, img.height) << c.name;
    float worst = 0.0f;
    for (size_t i = 0; i < img.pixels.size(); ++i) worst = std::max(worst, std::abs(back.pixels[i] - img.pixels[i]));
    EXPECT_LE(worst, c.tolerance * 1.0001f) << c.name;
    EXPECT_EQ(read_image_metadata(path)["gooch:test"], "yes") << c.name;
  }
  fs::remove_all(dir);
}

TEST(ImageIo, ErrorsNameTheFileAndReason) {
  try {
    read_image("/nonexistent/dir/x.png");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
  try {
    write_image("/nonexistent/dir/x.png", gradient(2, 2));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::output);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos) << e.what();
  }
  const fs::path dir = temp_dir();
  const std::string garbage = (dir / "garbage.png").string();
  { std::FILE* f = std::fopen(garbage.c_str(), "wb"); std::fputs("not a png at all", f); std::fclose(f); }
  try {
    read_image(garbage);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("garbage.png"), std::string::npos);
  }
  fs::remove_all(dir);
}

// read_image_info reads the header only, through libspng (PNG) and through
// the module (TIFF, EXR). A PNG whose pixel data is cut off after its header
// still gives its declared size, and cannot be decoded.
TEST(ImageIo, InfoIsReadFromTheHeaderWithoutDecodingPixels) {
  const fs::path dir = temp_dir();
  for (const char* name : {"i.png", "i.tif", "i.exr"}) {
    const fs::path path = dir / name;
    WriteOptions o;
    o.depth = fs::path(name).extension() == ".png" ? PixelDepth::u8 : PixelDepth::f32;
    write_image(path.string(), gradient(37, 23), o);
    const ImageFileInfo info = read_image_info(path.string());
    EXPECT_EQ(info.width, 37) << name;
    EXPECT_EQ(info.height, 23) << name;
    EXPECT_EQ(info.channels, 4) << name;
  }
  const fs::path png = dir / "i.png";
  fs::resize_file(png, 33 + 12);  // signature, IHDR and the next chunk's length and type
  const ImageFileInfo cut = read_image_info(png.string());
  EXPECT_EQ(cut.width, 37);
  EXPECT_EQ(cut.height, 23);
  EXPECT_THROW(read_image(png.string()), Error);
  // No header at all: an input error naming the file.
  const fs::path garbage = dir / "garbage.tif";
  { std::FILE* f = std::fopen(garbage.c_str(), "wb"); std::fputs("not an image", f); std::fclose(f); }
  try {
    read_image_info(garbage.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("garbage.tif"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(ImageIo, WriteIsAtomicAndLeavesNoTemporaryFile) {
  const fs::path dir = temp_dir();
  const std::string path = (dir / "ref.png").string();
  write_image(path, gradient(4, 4));
  write_image(path, gradient(8, 8));
  EXPECT_EQ(read_image(path).width, 8);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gooch
