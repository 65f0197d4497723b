#pragma once
// PNG without OpenImageIO: Debian's libspng (0.7), decoding from and encoding
// into memory. Every PNG gooch reads or writes goes through here (references,
// renders, reports, `gooch compare`), so that a command whose images are PNGs
// never loads OpenImageIO (0.25-0.35 s of start-up a process; image_backend.h)
// and so that the values are exactly the file's:
//
// - Decoding is exact: 8-bit samples become v/255 (as to_float does), 16-bit
//   ones v/65535, for every colour type (grey, grey+alpha, RGB, RGBA, palette;
//   1, 2 and 4-bit grey scaled to the full range as the PNG specification
//   says, 15 -> 255 for 4 bits). A tRNS chunk becomes the alpha it defines
//   (palette alpha, or the one transparent grey/RGB value).
// - Alpha is straight (unassociated), as PNG defines it: colour values are
//   never multiplied or divided by alpha, on reading or on writing.
// - Colour chunks (gAMA, cHRM, sRGB, iCCP) are read and NOT applied: gooch
//   compares the values a file stores, and its renders are display values
//   with no transfer function (harness/image/image.h). Applying a file's gAMA
//   would make two PNGs holding the same samples compare different. The
//   chunks a file has are reported in PngInfo::colour_chunks, and
//   `gooch compare` says when one was ignored. sBIT is ignored too (the
//   samples are used at their stored depth).
// - Hardened like every input (harness/core/files.h): the bytes come from
//   read_input_file, the header (IHDR) is read and checked against the caps
//   before any pixel is decoded or memory for them is allocated, ancillary
//   chunks are capped (kMaxPngChunkCacheBytes), a CRC error in a critical
//   chunk is an error, and libspng (fuzzed upstream, OSS-Fuzz) never reads
//   past the buffer.
//
// Why libspng over libpng (both in Debian 12): errors come back as codes
// rather than through longjmp (which would skip C++ destructors), the
// limits are part of its API, and it decodes faster.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "harness/image/image.h"

namespace gooch {

struct WriteOptions;

namespace png {

// Decoded ancillary data kept in memory (text, iCCP, ...), in bytes.
inline constexpr std::size_t kMaxPngChunkCacheBytes = std::size_t(64) << 20;

// What the header (and the chunks before the image data) say.
struct PngInfo {
  int width = 0, height = 0;
  int bit_depth = 0;          // 1, 2, 4, 8 or 16
  int color_type = 0;         // PNG's: 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
  int channels = 0;           // as the file holds them: 1 grey .. 4 RGBA; palette 3; +1 with a tRNS chunk
  bool has_alpha = false;     // an alpha channel, or transparency from tRNS
  bool interlaced = false;    // Adam7
  std::vector<std::string> colour_chunks;  // of gAMA, cHRM, sRGB, iCCP: those present (not applied)
};

// Whether `bytes` begins with the PNG signature.
bool is_png(std::string_view bytes);

// The header of the PNG in `bytes` (`path` names it in messages), without
// decoding pixels. Throws gooch::Error(ExitCode::input) for a file that is
// not a PNG or whose header is damaged.
PngInfo read_info(const std::string& path, std::string_view bytes);

// Decodes to RGBA float (grey is copied to R, G and B; a missing alpha is 1).
// Refuses (ExitCode::input) an image of more than `max_pixels` pixels before
// decoding it, naming the size. Throws gooch::Error(ExitCode::input) naming
// the file and libspng's reason for a damaged file.
ImageF decode(const std::string& path, std::string_view bytes, std::uint64_t max_pixels, PngInfo* info = nullptr);

// The tEXt, zTXt and iTXt chunks: keyword -> text.
std::map<std::string, std::string> decode_text(const std::string& path, std::string_view bytes);

// Encodes `image` (1 to 4 channels: grey, grey+alpha, RGB, RGBA) as a PNG of
// options.depth 8 (u8) or 16 bits (u16; f16 and f32 also give 16 bits, the
// most PNG holds), zlib level options.png_compression, with
// options.metadata as tEXt chunks (and "Software" = gooch <version>).
// Values are clamped to [0, 1] and rounded to the nearest code (NaN becomes
// 0). Throws gooch::Error(ExitCode::output) naming `path`.
std::vector<unsigned char> encode(const std::string& path, const ImageF& image, const WriteOptions& options);
std::vector<unsigned char> encode(const std::string& path, const Image8& image, const WriteOptions& options);

}  // namespace png
}  // namespace gooch
