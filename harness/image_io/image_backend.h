#pragma once
// The boundary between gooch and OpenImageIO. Linking Debian's OpenImageIO
// costs a process about 0.35 s before main() (it pulls in about 260 shared
// libraries; measured here: an empty program linked with it takes 0.35 s,
// without it 0.01 s). So OpenImageIO lives in one module, libgooch_oiio.so,
// that image_io.cpp opens with dlopen the first time an image other than a
// PNG is read or written (PNG goes through libspng, png_codec.h), or text is
// drawn: commands that touch no such image (`gooch info`, `gooch compare` on
// PNGs, an incremental check with nothing to do) never pay, and a check starts loading it on a worker
// thread while the GL context comes up (preload_image_backend).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "harness/image/image.h"
#include "harness/image_io/image_io.h"

namespace gooch {

// Where the pixels of a drawn text lie, relative to its origin (ImageBufAlgo::text_size).
struct TextBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  int width() const { return x1 - x0; }
};

// The module's entry points; gooch::Error thrown inside propagates as usual.
// The module touches no file: it encodes into and decodes from memory, and
// image_io.cpp does the file I/O through harness/core/files.h (one atomic
// writer for the whole program, one checked way to open an input).
struct ImageBackend {
  // The encoded file; the format follows `path`'s extension, which with the
  // path also names the image in messages.
  std::vector<unsigned char> (*encode_float)(const std::string& path, const ImageF& image, const WriteOptions& options);
  std::vector<unsigned char> (*encode_8bit)(const std::string& path, const Image8& image, const WriteOptions& options);
  // `bytes` is the whole file that `path` names; alpha is left as stored
  // (no association); an image over `max_pixels` is refused from its header.
  ImageF (*decode)(const std::string& path, const std::string& bytes, std::uint64_t max_pixels, ImageFileInfo* info);
  std::map<std::string, std::string> (*decode_metadata)(const std::string& path, const std::string& bytes);
  // What the header declares (format, size, channels, sample type), no pixel decoded.
  ImageFileInfo (*decode_info)(const std::string& path, const std::string& bytes);
  // Draws `text` into `image` (RGBA float) with its baseline at (x, y).
  void (*draw_text)(ImageF& image, int x, int y, const std::string& text, int font_px, const std::string& font_file,
                    const float color[4]);
  // The ink box of `text` drawn with its baseline's left end at (0, 0), in
  // pixels (y down: y0 < 0 above the baseline). Throws gooch::Error naming
  // the font when it cannot be measured.
  TextBox (*measure_text)(const std::string& text, int font_px, const std::string& font_file);
};

// Loads the module once (thread-safe); throws gooch::Error(ExitCode::internal)
// naming the paths tried when it cannot be found.
const ImageBackend& image_backend();

// Starts loading the module on a background thread; returns at once.
void preload_image_backend();

}  // namespace gooch

// The module exports this one symbol.
extern "C" const gooch::ImageBackend* gooch_image_backend_v4();
