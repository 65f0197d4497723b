#pragma once
// Image files through OpenImageIO: PNG (8 or 16 bit), EXR (half or float),
// TIFF. The format follows the file's extension. Errors throw gooch::Error
// naming the file and OpenImageIO's reason (ExitCode::input when reading,
// ExitCode::output when writing).

#include <map>
#include <string>

#include "harness/image/image.h"

namespace gooch {

enum class PixelDepth { u8, u16, f16, f32 };

struct WriteOptions {
  PixelDepth depth = PixelDepth::u8;  // PNG: u8/u16; EXR: f16/f32; TIFF: any
  int png_compression = 6;            // zlib level 0-9 (1 is ~3x faster than 6 and fine for reports)
  std::map<std::string, std::string> metadata;  // written as string attributes (e.g. provenance)
};

// Writes to a temporary file beside `path`, then renames it over `path`, so a
// reader never sees a half-written image and an interrupted write leaves the
// old file intact.
void write_image(const std::string& path, const ImageF& image, const WriteOptions& options = {});
void write_image(const std::string& path, const Image8& image, const WriteOptions& options = {});

// Reads any format OpenImageIO knows; values as float, RGBA (a missing alpha
// becomes 1, grey becomes RGB).
ImageF read_image(const std::string& path);
// The string metadata of a file (e.g. "gooch:colour").
std::map<std::string, std::string> read_image_metadata(const std::string& path);

}  // namespace gooch
