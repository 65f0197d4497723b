// libFuzzer target: PNG, the format of every reference and render, through
// the direct path (harness/image_io/png_codec.h behind decode_image):
// header, pixels and text chunks. In memory, as decode_image takes the
// bytes, so no file is written per input and OpenImageIO is never loaded
// (fuzz_image_read_oiio has the other formats). An input that does not
// start with the PNG signature gets it put in front, so that every input
// reaches the decoder rather than OpenImageIO.
// Rejections must be gooch::Error; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/core/error.h"
#include "harness/image_io/image_io.h"
#include "harness/image_io/png_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (!gooch::png::is_png(bytes)) bytes.insert(0, kSignature);
  const std::string path = "fuzz.png";
  // Pixels (and the text, read past them) only for images of at most
  // kFuzzPixels, by the IHDR chunk's
  // width and height (bytes 16-23, big-endian; IHDR must come first). A
  // header may declare up to gooch's cap (kMaxImagePixels), and decoding one
  // that big allocates and fills megabytes to gigabytes per input (libFuzzer's
  // rss limit, and a few inputs a second): the refusal over the cap is the
  // header's, which every input reaches, and the decoder's loops are the
  // same at any size.
  constexpr std::uint64_t kFuzzPixels = 1u << 12;
  std::uint64_t pixels = 0;
  if (bytes.size() >= 24) {
    const auto be32 = [&](std::size_t at) {
      std::uint64_t v = 0;
      for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
      return v;
    };
    pixels = be32(16) * be32(20);
  }
  try {
    (void)gooch::decode_image_info(path, bytes);
  } catch (const gooch::Error&) {
  }
  if (pixels > kFuzzPixels) return 0;
  try {
    gooch::ImageFileInfo info;
    (void)gooch::decode_image(path, bytes, &info);
  } catch (const gooch::Error&) {
  }
  try {
    (void)gooch::png::decode_text(path, bytes);  // decodes the pixels too: text may follow IDAT
  } catch (const gooch::Error&) {
  }
  return 0;
}
