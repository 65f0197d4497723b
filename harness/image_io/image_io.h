#pragma once
// Image files: PNG (8 or 16 bit) through libspng (png_codec.h), without
// OpenImageIO; every other format (EXR half or float, TIFF, JPEG, ...)
// through OpenImageIO, loaded as a module on first use (image_backend.h).
// Writing, the format follows the file's extension; reading, the file's
// content (a PNG signature), else its extension. Errors throw gooch::Error
// naming the file and the library's reason (ExitCode::input when reading,
// ExitCode::output when writing).
//
// Values are the file's, unchanged: no transfer function is applied (a PNG's
// gAMA, sRGB or iCCP chunk is reported, not applied: png_codec.h), and alpha
// is straight (unassociated) end to end. Colour is never multiplied or
// divided by alpha on reading or writing, in any format (OpenImageIO's PNG
// and TIFF code would associate it on reading and dissociate it on writing;
// gooch asks it not to), so a pixel written is the pixel read back: a render
// with a transparent or half-transparent coloured background blesses and
// checks exactly. EXR, whose convention is premultiplied colour, stores the
// values gooch gives it as they are.

#include <cstdint>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "harness/core/files.h"
#include "harness/image/image.h"

namespace gooch {

// The largest image gooch decodes, in pixels (16384 x 16384): checked from
// the header, before memory for the pixels is allocated.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t(1) << 28;

enum class PixelDepth { u8, u16, f16, f32 };

struct WriteOptions {
  PixelDepth depth = PixelDepth::u8;  // PNG: u8/u16; EXR: f16/f32; TIFF: any
  int png_compression = 6;            // zlib level 0-9 (1 is ~3x faster than 6 and fine for reports)
  // PNG row filters: libspng's per-row choice among all five (its default,
  // and the smaller file for most images), or none: 5-10x faster to encode,
  // and as small or smaller for flat synthetic images such as a FLIP map
  // (1024x1024 magma map at level 1: about 20-35 ms and 143 KB unfiltered,
  // 180-200 ms and 157 KB with the per-row choice).
  bool png_row_filters = true;
  std::map<std::string, std::string> metadata;  // written as string attributes (e.g. provenance)
};

// The file extensions write_image writes (lower case, with the dot; any case
// is accepted): PNG through libspng, the others through OpenImageIO's
// writers that can encode into memory (see oiio_module.cpp).
inline constexpr const char* kWritableImageExtensions[] = {".png", ".exr", ".tif", ".tiff"};
// Whether `path`'s extension is one of kWritableImageExtensions.
bool writable_image_path(const std::string& path);
// ".png, .exr, .tif or .tiff", for messages.
inline std::string writable_image_extensions_text() {
  std::string s;
  const std::size_t n = std::size(kWritableImageExtensions);
  for (std::size_t i = 0; i < n; ++i) s += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kWritableImageExtensions[i];
  return s;
}

// Encodes in memory, then hands the bytes to write_file_atomically
// (harness/core/files.h): a reader never sees a half-written image, a failed
// write (a full disk) leaves the old file intact and throws
// ExitCode::output naming the file and the OS error.
// With `batch`, the file is durable and in place only after batch->commit()
// (files.h: DurableBatch).
void write_image(const std::string& path, const ImageF& image, const WriteOptions& options = {},
                 DurableBatch* batch = nullptr);
// The bytes write_image would write to `path` (its extension picks the
// format), for a caller that hashes them before writing them
// (harness/accept/manifest.h).
std::string encode_image(const std::string& path, const ImageF& image, const WriteOptions& options = {});
void write_image(const std::string& path, const Image8& image, const WriteOptions& options = {},
                 DurableBatch* batch = nullptr);

// What a file holds, as its header says.
struct ImageFileInfo {
  std::string format;        // "png", or OpenImageIO's format name ("openexr", "tiff", "jpeg", ...)
  int width = 0, height = 0;
  int channels = 0;          // in the file: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA (a PNG's tRNS counts as alpha)
  bool has_alpha = false;
  std::string sample_type;   // "8-bit", "16-bit", "half", "float", ... (a palette PNG: "8-bit palette")
  std::vector<std::string> notes;  // what was read but not applied ("gAMA chunk ignored")
};

// Reads PNG (directly) and any format OpenImageIO knows (through the
// module); values as float, RGBA (a missing alpha becomes 1, grey is copied
// to R, G and B). The file is read by read_input_file (harness/core/files.h:
// a regular file of at most kMaxImageFileBytes, opened without blocking) and
// decoded from those bytes; an image over kMaxImagePixels is refused from its
// header. `info`, when given, receives what the file holds.
ImageF read_image(const std::string& path, ImageFileInfo* info = nullptr);
// What the file's header declares, without decoding a pixel (PNG through
// libspng, other formats through the module): a reference whose size differs
// from its case's is told apart before its pixels cost anything (a 261 KB
// PNG can declare 16384x16384, 4 GiB once decoded as float). Any declared
// size is returned as declared, over kMaxImagePixels too; throws
// gooch::Error(ExitCode::input) naming the file for one that cannot be read
// or whose header is damaged or declares no pixel.
ImageFileInfo read_image_info(const std::string& path);
// read_image and read_image_info on a file's bytes already read (by
// read_input_file): `path` names the file in messages. A check reads each
// reference once and decodes, sizes and copies it from the same bytes
// (harness/runner/reference_prefetch.h).
ImageF decode_image(const std::string& path, const std::string& bytes, ImageFileInfo* info = nullptr);
ImageFileInfo decode_image_info(const std::string& path, const std::string& bytes);
// The string metadata of a file (e.g. "gooch:colour").
std::map<std::string, std::string> read_image_metadata(const std::string& path);

}  // namespace gooch
