// libFuzzer target: the formats read through OpenImageIO (the module of
// harness/image_io/image_backend.h): EXR and TIFF, the first byte choosing
// which (OpenImageIO picks the reader by the name's extension). In memory,
// as decode_image takes the bytes. Slower per input than PNG (OpenImageIO's
// readers), so a target of its own beside fuzz_image_read.
// Rejections must be gooch::Error; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/core/error.h"
#include "harness/image_io/image_backend.h"
#include "harness/image_io/image_io.h"
#include "harness/image_io/png_codec.h"

// The OpenImageIO module is in the fuzz build's top folder.
extern "C" const char gooch_oiio_module_dir[] = GOOCH_BINARY_DIR;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string path = data[0] % 2 == 0 ? "fuzz.exr" : "fuzz.tif";
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if (gooch::png::is_png(bytes)) return 0;  // fuzz_image_read's
  // The header first; pixels only for images of at most kFuzzPixels. A
  // header may declare up to gooch's cap (kMaxImagePixels), and decoding
  // one that big allocates and fills gigabytes (libFuzzer's rss limit, and
  // a few inputs a second): the refusal over the cap is the header's, which
  // every input reaches, and the decoder's loops are the same at any size.
  constexpr std::uint64_t kFuzzPixels = 1u << 12;
  std::uint64_t pixels = kFuzzPixels + 1;  // a header that cannot be read: no pixels either
  try {
    const gooch::ImageFileInfo header = gooch::decode_image_info(path, bytes);
    pixels = std::uint64_t(header.width) * std::uint64_t(header.height);
  } catch (const gooch::Error&) {
  }
  if (pixels <= kFuzzPixels) {
    try {
      gooch::ImageFileInfo info;
      (void)gooch::decode_image(path, bytes, &info);
    } catch (const gooch::Error&) {
    }
  }
  try {
    (void)gooch::image_backend().decode_metadata(path, bytes);
  } catch (const gooch::Error&) {
  }
  return 0;
}
