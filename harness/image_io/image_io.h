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

// Encodes in memory, then hands the bytes to write_file_atomically
// (harness/core/files.h): a reader never sees a half-written image, a failed
// write (a full disk) leaves the old file intact and throws
// ExitCode::output naming the file and the OS error.
void write_image(const std::string& path, const ImageF& image, const WriteOptions& options = {});
void write_image(const std::string& path, const Image8& image, const WriteOptions& options = {});

// Reads any format OpenImageIO knows; values as float, RGBA (a missing alpha
// becomes 1, grey becomes RGB). The file is read by read_input_file
// (harness/core/files.h: a regular file of at most kMaxImageFileBytes,
// opened without blocking) and decoded from memory.
ImageF read_image(const std::string& path);
// The string metadata of a file (e.g. "gooch:colour").
std::map<std::string, std::string> read_image_metadata(const std::string& path);

}  // namespace gooch
