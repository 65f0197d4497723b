#include "harness/image_io/png_codec.h"

#include <spng.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "harness/core/error.h"
#include "harness/image_io/image_io.h"

namespace gooch::png {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

struct ContextFree {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Context = std::unique_ptr<spng_ctx, ContextFree>;

[[noreturn]] void fail(ExitCode code, const std::string& path, const std::string& what, int err) {
  throw Error(code, path + ": " + what + ": " + spng_strerror(err));
}

// A decoder over `bytes`, the header read: what every read begins with.
Context open_decoder(const std::string& path, std::string_view bytes, spng_ihdr& ihdr) {
  if (!is_png(bytes)) {
    throw Error(ExitCode::input, path + ": cannot read image: " +
                                     (bytes.empty() ? std::string("the file is empty") : "not a PNG file"));
  }
  Context ctx(spng_ctx_new(0));
  if (!ctx) throw Error(ExitCode::unsupported, path + ": cannot decode: out of memory");
  // No chunk can be longer than the file; ancillary data kept in memory
  // (text, iCCP, once inflated) is capped on its own.
  const std::size_t chunk_limit = std::max<std::size_t>(bytes.size(), 1);
  int err = spng_set_chunk_limits(ctx.get(), chunk_limit, kMaxPngChunkCacheBytes);
  if (err == 0) err = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
  if (err != 0) fail(ExitCode::internal, path, "cannot set up the PNG decoder", err);
  err = spng_get_ihdr(ctx.get(), &ihdr);
  if (err != 0) fail(ExitCode::input, path, "cannot read the PNG header", err);
  return ctx;
}

PngInfo info_of(spng_ctx* ctx, const spng_ihdr& ihdr) {
  PngInfo info;
  info.width = int(std::min<std::uint32_t>(ihdr.width, 0x7fffffff));
  info.height = int(std::min<std::uint32_t>(ihdr.height, 0x7fffffff));
  info.bit_depth = ihdr.bit_depth;
  info.color_type = ihdr.color_type;
  info.interlaced = ihdr.interlace_method != 0;
  switch (ihdr.color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE: info.channels = 1; break;
    case SPNG_COLOR_TYPE_TRUECOLOR: info.channels = 3; break;
    case SPNG_COLOR_TYPE_INDEXED: info.channels = 3; break;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA: info.channels = 2; break;
    default: info.channels = 4; break;
  }
  info.has_alpha = info.channels == 2 || info.channels == 4;
  spng_trns trns;
  if (!info.has_alpha && spng_get_trns(ctx, &trns) == 0) {
    info.has_alpha = true;
    ++info.channels;
  }
  double gamma = 0;
  spng_chrm chrm;
  std::uint8_t intent = 0;
  spng_iccp iccp;
  if (spng_get_gama(ctx, &gamma) == 0) info.colour_chunks.push_back("gAMA");
  if (spng_get_chrm(ctx, &chrm) == 0) info.colour_chunks.push_back("cHRM");
  if (spng_get_srgb(ctx, &intent) == 0) info.colour_chunks.push_back("sRGB");
  if (spng_get_iccp(ctx, &iccp) == 0) info.colour_chunks.push_back("iCCP");
  return info;
}

std::string size_text(std::uint64_t w, std::uint64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

// The decoded bytes in `format` (SPNG_FMT_RGBA8 or SPNG_FMT_RGBA16, host-endian).
PixelVector<unsigned char> decode_to(const std::string& path, spng_ctx* ctx, int format) {
  std::size_t size = 0;
  int err = spng_decoded_image_size(ctx, format, &size);
  if (err != 0) fail(ExitCode::input, path, "cannot decode", err);
  PixelVector<unsigned char> out(size);
  // SPNG_DECODE_TRNS: the tRNS chunk becomes the alpha it defines, for
  // grey and RGB images too (palette entries always carry theirs).
  err = spng_decode_image(ctx, out.data(), out.size(), format, SPNG_DECODE_TRNS);
  if (err != 0) fail(ExitCode::input, path, "cannot decode image", err);
  return out;
}

void check_size(const std::string& path, const spng_ihdr& ihdr, std::uint64_t max_pixels) {
  const std::uint64_t pixels = std::uint64_t(ihdr.width) * std::uint64_t(ihdr.height);
  if (ihdr.width == 0 || ihdr.height == 0 || pixels > max_pixels) {
    throw Error(ExitCode::input, path + ": unsupported image size " + size_text(ihdr.width, ihdr.height) +
                                     " (at most " + std::to_string(max_pixels) + " pixels)");
  }
}

// PNG's colour type for `channels` interleaved values a pixel.
std::uint8_t color_type_for(const std::string& path, int channels) {
  switch (channels) {
    case 1: return SPNG_COLOR_TYPE_GRAYSCALE;
    case 2: return SPNG_COLOR_TYPE_GRAYSCALE_ALPHA;
    case 3: return SPNG_COLOR_TYPE_TRUECOLOR;
    case 4: return SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    default: break;
  }
  throw Error(ExitCode::internal, path + ": cannot write a PNG of " + std::to_string(channels) + " channels");
}

struct BufferFree {
  void operator()(void* p) const { std::free(p); }
};

// Encodes samples already in PNG's layout (8 bits, or 16 bits host-endian).
std::vector<unsigned char> encode_samples(const std::string& path, int width, int height, int channels, int depth,
                                          const void* samples, std::size_t size, const WriteOptions& options) {
  if (width <= 0 || height <= 0) throw Error(ExitCode::internal, path + ": cannot write an empty image");
  Context ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) throw Error(ExitCode::output, path + ": cannot encode the image: out of memory");
  spng_ihdr ihdr{};
  ihdr.width = std::uint32_t(width);
  ihdr.height = std::uint32_t(height);
  ihdr.bit_depth = std::uint8_t(depth);
  ihdr.color_type = color_type_for(path, channels);
  int err = spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (err == 0) err = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, std::clamp(options.png_compression, 0, 9));
  if (err == 0 && !options.png_row_filters) err = spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_DISABLE_FILTERING);
  if (err == 0) err = spng_set_ihdr(ctx.get(), &ihdr);
  // Text chunks: "Software" and the caller's metadata, as tEXt (keywords
  // are 1-79 Latin-1 bytes; longer ones are cut, as OpenImageIO's writer did).
  std::map<std::string, std::string> text = options.metadata;
  text.emplace("Software", "gooch " GOOCH_VERSION);
  std::vector<spng_text> chunks;
  for (auto& [key, value] : text) {
    spng_text t{};
    const std::size_t n = std::min<std::size_t>(key.size(), 79);
    if (n == 0) continue;
    std::memcpy(t.keyword, key.data(), n);
    t.type = SPNG_TEXT;
    t.length = value.size();
    t.text = value.data();
    chunks.push_back(t);
  }
  if (err == 0 && !chunks.empty()) err = spng_set_text(ctx.get(), chunks.data(), std::uint32_t(chunks.size()));
  if (err == 0) err = spng_encode_image(ctx.get(), samples, size, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  if (err != 0) fail(ExitCode::output, path, "cannot encode the image", err);
  std::size_t length = 0;
  std::unique_ptr<void, BufferFree> buffer(spng_get_png_buffer(ctx.get(), &length, &err));
  if (!buffer || err != 0) fail(ExitCode::output, path, "cannot encode the image", err);
  const auto* begin = static_cast<const unsigned char*>(buffer.get());
  return std::vector<unsigned char>(begin, begin + length);
}

}  // namespace

bool is_png(std::string_view bytes) {
  return bytes.size() >= sizeof kSignature && std::memcmp(bytes.data(), kSignature, sizeof kSignature) == 0;
}

PngInfo read_info(const std::string& path, std::string_view bytes) {
  spng_ihdr ihdr{};
  Context ctx = open_decoder(path, bytes, ihdr);
  return info_of(ctx.get(), ihdr);
}

ImageF decode(const std::string& path, std::string_view bytes, std::uint64_t max_pixels, PngInfo* info) {
  spng_ihdr ihdr{};
  Context ctx = open_decoder(path, bytes, ihdr);
  check_size(path, ihdr, max_pixels);  // before a byte of pixels is allocated
  if (info) *info = info_of(ctx.get(), ihdr);
  const std::size_t pixels = std::size_t(ihdr.width) * std::size_t(ihdr.height);
  ImageF out(int(ihdr.width), int(ihdr.height), 4);
  if (ihdr.bit_depth == 16) {
    const PixelVector<unsigned char> raw = decode_to(path, ctx.get(), SPNG_FMT_RGBA16);
    for (std::size_t i = 0; i < pixels * 4; ++i) {
      std::uint16_t v;
      std::memcpy(&v, raw.data() + 2 * i, 2);
      out.pixels[i] = float(v) / 65535.0f;
    }
  } else {
    const PixelVector<unsigned char> raw = decode_to(path, ctx.get(), SPNG_FMT_RGBA8);
    // v/255 as a table: the same values as to_float (harness/image/image.h).
    float table[256];
    for (int v = 0; v < 256; ++v) table[v] = float(v) / 255.0f;
    for (std::size_t i = 0; i < pixels * 4; ++i) out.pixels[i] = table[raw[i]];
  }
  return out;
}

std::map<std::string, std::string> decode_text(const std::string& path, std::string_view bytes) {
  spng_ihdr ihdr{};
  Context ctx = open_decoder(path, bytes, ihdr);
  // Text may follow the image data: decode the image (to a throwaway
  // buffer) so that libspng reads every chunk.
  check_size(path, ihdr, std::uint64_t(1) << 28);
  decode_to(path, ctx.get(), SPNG_FMT_RGBA8);
  std::uint32_t n = 0;
  std::map<std::string, std::string> out;
  if (spng_get_text(ctx.get(), nullptr, &n) != 0 || n == 0) return out;
  std::vector<spng_text> text(n);
  if (const int err = spng_get_text(ctx.get(), text.data(), &n); err != 0) {
    fail(ExitCode::input, path, "cannot read the text chunks", err);
  }
  for (std::uint32_t i = 0; i < n; ++i) out[text[i].keyword] = std::string(text[i].text, text[i].length);
  return out;
}

std::vector<unsigned char> encode(const std::string& path, const ImageF& image, const WriteOptions& options) {
  const std::size_t values = image.pixels.size();
  if (options.depth == PixelDepth::u8) {
    return encode(path, to_8bit(image), options);
  }
  std::vector<std::uint16_t> samples(values);
  for (std::size_t i = 0; i < values; ++i) {
    float v = image.pixels[i];
    v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
    samples[i] = std::uint16_t(std::lround(double(v) * 65535.0));
  }
  return encode_samples(path, image.width, image.height, image.channels, 16, samples.data(),
                        samples.size() * sizeof(std::uint16_t), options);
}

std::vector<unsigned char> encode(const std::string& path, const Image8& image, const WriteOptions& options) {
  return encode_samples(path, image.width, image.height, image.channels, 8, image.pixels.data(), image.pixels.size(),
                        options);
}

}  // namespace gooch::png
