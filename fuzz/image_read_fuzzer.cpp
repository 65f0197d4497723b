// libFuzzer target: the image loader (harness/image_io/image_io.h) through a
// temporary file, since read_image takes a path and OpenImageIO picks the
// reader by extension. The first byte chooses PNG, EXR or TIFF; a PNG (by
// its signature, whatever the extension) goes through libspng
// (png_codec.h), pixels and text chunks both.
// Rejections must be gooch::Error; anything else is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "fuzz/fuzz_input_file.h"
#include "harness/core/error.h"
#include "harness/image_io/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const gooch::fuzz::FuzzInputFile file(data, size, {".png", ".exr", ".tif"});
  if (!file.ok()) return 0;
  try {
    (void)gooch::read_image(file.path());
  } catch (const gooch::Error&) {
  }
  if (size > 8 && data[1] == 0x89) {
    try {
      (void)gooch::read_image_metadata(file.path());
    } catch (const gooch::Error&) {
    }
  }
  return 0;
}
