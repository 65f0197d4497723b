// The OpenImageIO side of image_backend.h: built as the module
// libgooch_oiio.so, opened at run time by image_io.cpp.
#include "harness/image_io/image_backend.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

#include "harness/core/error.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTiffMetadataMarker = "gooch-metadata";

OIIO::TypeDesc type_of(PixelDepth d) {
  switch (d) {
    case PixelDepth::u8: return OIIO::TypeDesc::UINT8;
    case PixelDepth::u16: return OIIO::TypeDesc::UINT16;
    case PixelDepth::f16: return OIIO::TypeDesc::HALF;
    case PixelDepth::f32: return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UINT8;
}

// Encodes into memory (OpenImageIO's IOVecOutput) rather than into a file:
// the bytes then reach the disk only through write_file_atomically, which
// checks every write, fsync and close. Letting OpenImageIO write the file
// cannot be made honest from outside: its PNG writer goes through stdio
// without checking fwrite or fclose, so on a full disk it reported success
// for an empty file, and a short file cannot be told from a whole one
// afterwards.
std::vector<unsigned char> encode_pixels(const std::string& path, int width, int height, int channels,
                                         OIIO::TypeDesc in_type, const void* data, const WriteOptions& options) {
  if (width <= 0 || height <= 0) throw Error(ExitCode::internal, path + ": cannot write an empty image");
  const fs::path target(path);
  std::string format = target.extension().string();
  if (!format.empty()) format.erase(0, 1);
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto out = OIIO::ImageOutput::create(format.empty() ? path : format, &memory);
  if (!out || !out->supports("ioproxy")) {
    throw Error(ExitCode::output, path + ": no image writer for '" + target.extension().string() +
                                      "' (use " + writable_image_extensions_text() + "): " + OIIO::geterror());
  }
  OIIO::TypeDesc file_type = type_of(options.depth);
  if (format == "png" && (options.depth == PixelDepth::f16 || options.depth == PixelDepth::f32)) {
    file_type = OIIO::TypeDesc::UINT16;
  }
  OIIO::ImageSpec spec(width, height, channels, file_type);
  // The values are straight (unassociated) alpha: say so, so that TIFF tags
  // them as unassociated and no writer divides colour by alpha.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  spec.attribute("png:compressionLevel", options.png_compression);
  spec.attribute("Software", "gooch " GOOCH_VERSION);
  for (const auto& [key, value] : options.metadata) spec.attribute(key, value);
  if (format == "tif" || format == "tiff") {
    // TIFF keeps only its own tags, so the metadata travels in ImageDescription
    // as "key=value" lines under a marker line; read_image_metadata undoes it.
    std::string description = kTiffMetadataMarker;
    for (const auto& [key, value] : options.metadata) description += "\n" + key + "=" + value;
    spec.attribute("ImageDescription", description);
  }
  if (!out->open(path, spec)) throw Error(ExitCode::output, path + ": cannot encode the image: " + out->geterror());
  const bool wrote = out->write_image(in_type, data);
  const bool closed = out->close();
  if (!wrote || !closed || bytes.empty()) {
    throw Error(ExitCode::output, path + ": cannot encode the image: " + out->geterror());
  }
  return bytes;
}

std::vector<unsigned char> module_encode_float(const std::string& path, const ImageF& image,
                                               const WriteOptions& options) {
  return encode_pixels(path, image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT, image.pixels.data(),
                       options);
}

std::vector<unsigned char> module_encode_8bit(const std::string& path, const Image8& image,
                                              const WriteOptions& options) {
  WriteOptions o = options;
  if (o.depth != PixelDepth::u8) o.depth = PixelDepth::u8;
  return encode_pixels(path, image.width, image.height, image.channels, OIIO::TypeDesc::UINT8, image.pixels.data(),
                       o);
}

// Decodes bytes that read_input_file read (OpenImageIO's IOMemReader), so
// what was checked (a regular file of bounded size) is what is decoded; the
// format follows the name's extension, else the content.
std::unique_ptr<OIIO::ImageInput> open_bytes(const std::string& path, const std::string& bytes,
                                             OIIO::Filesystem::IOMemReader& memory) {
  // Straight alpha as stored: without this hint OpenImageIO multiplies the
  // colour of unassociated-alpha files (PNG, TIFF with unassociated extra
  // samples) by alpha on reading.
  // With a configuration, OpenImageIO's readers take the I/O proxy from it
  // (their open(name, spec, config) replaces the one given to create).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::Filesystem::IOProxy* proxy = &memory;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto in = OIIO::ImageInput::open(path, &config, &memory);
  if (!in) {
    std::string why = OIIO::geterror();
    if (why.empty()) why = bytes.empty() ? "the file is empty" : "not an image format OpenImageIO reads";
    throw Error(ExitCode::input, path + ": cannot read image: " + why);
  }
  return in;
}

std::string sample_type_name(OIIO::TypeDesc t) {
  switch (t.basetype) {
    case OIIO::TypeDesc::UINT8: return "8-bit";
    case OIIO::TypeDesc::UINT16: return "16-bit";
    case OIIO::TypeDesc::UINT32: return "32-bit integer";
    case OIIO::TypeDesc::HALF: return "half";
    case OIIO::TypeDesc::FLOAT: return "float";
    case OIIO::TypeDesc::DOUBLE: return "double";
    default: return t.c_str();
  }
}

// What the opened file's header declares; refused (ExitCode::input) when it
// declares no pixel or channel, or more channels than any format gooch reads.
ImageFileInfo header_info(const std::string& path, OIIO::ImageInput& in) {
  const OIIO::ImageSpec& spec = in.spec();
  const int w = spec.width, h = spec.height, c = spec.nchannels;
  if (w <= 0 || h <= 0 || c <= 0 || c > 64) {
    throw Error(ExitCode::input, path + ": the header declares an image of " + std::to_string(w) + "x" +
                                     std::to_string(h) + " pixels and " + std::to_string(c) + " channels");
  }
  ImageFileInfo info;
  info.format = in.format_name();
  info.width = w;
  info.height = h;
  info.channels = c;
  info.has_alpha = spec.alpha_channel >= 0 || c == 2 || c >= 4;
  info.sample_type = sample_type_name(spec.format);
  return info;
}

ImageFileInfo module_decode_info(const std::string& path, const std::string& bytes) {
  OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
  auto in = open_bytes(path, bytes, memory);
  return header_info(path, *in);
}

ImageF module_decode(const std::string& path, const std::string& bytes, std::uint64_t max_pixels,
                     ImageFileInfo* info) {
  OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
  auto in = open_bytes(path, bytes, memory);
  const ImageFileInfo header = header_info(path, *in);
  const int w = header.width, h = header.height, c = header.channels;
  if (std::uint64_t(w) * std::uint64_t(h) > max_pixels) {
    throw Error(ExitCode::input, path + ": unsupported image size " + std::to_string(w) + "x" + std::to_string(h) +
                                     "x" + std::to_string(c) + " (at most " + std::to_string(max_pixels) +
                                     " pixels)");
  }
  if (info) *info = header;
  std::vector<float> raw(std::size_t(w) * std::size_t(h) * std::size_t(c));
  if (!in->read_image(0, 0, 0, c, OIIO::TypeDesc::FLOAT, raw.data())) {
    throw Error(ExitCode::input, path + ": cannot decode image: " + in->geterror());
  }
  in->close();
  ImageF out(w, h, 4, 1.0f);
  for (std::size_t p = 0; p < std::size_t(w) * std::size_t(h); ++p) {
    const float* s = &raw[p * std::size_t(c)];
    float* d = &out.pixels[p * 4];
    if (c >= 3) {
      d[0] = s[0], d[1] = s[1], d[2] = s[2];
      if (c >= 4) d[3] = s[3];
    } else {
      d[0] = d[1] = d[2] = s[0];
      if (c == 2) d[3] = s[1];
    }
  }
  return out;
}

std::map<std::string, std::string> module_decode_metadata(const std::string& path, const std::string& bytes) {
  OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
  auto in = open_bytes(path, bytes, memory);
  std::map<std::string, std::string> out;
  for (const OIIO::ParamValue& p : in->spec().extra_attribs) {
    if (p.type() == OIIO::TypeDesc::STRING) out[p.name().string()] = p.get_string();
  }
  const std::string description = in->spec().get_string_attribute("ImageDescription");
  if (description.rfind(kTiffMetadataMarker, 0) == 0) {
    std::istringstream lines(description);
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      const auto eq = line.find('=');
      if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
    }
  }
  return out;
}

void module_draw_text(ImageF& image, int x, int y, const std::string& text, int font_px, const std::string& font_file,
                      const float color[4]) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT),
                     image.pixels.data());
  if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, font_px, font_file,
                                       OIIO::cspan<float>(color, size_t(image.channels < 4 ? image.channels : 4)))) {
    throw Error(ExitCode::internal, "render_text(\"" + text + "\"): " + buf.geterror());
  }
}

TextBox module_measure_text(const std::string& text, int font_px, const std::string& font_file) {
  if (text.empty()) return {};
  const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, font_px, font_file);
  if (!box.defined()) throw Error(ExitCode::internal, "text_size(\"" + text + "\") with " + font_file + ": " + OIIO::geterror());
  return {box.xbegin, box.ybegin, box.xend, box.yend};
}

}  // namespace

}  // namespace gooch

extern "C" __attribute__((visibility("default"))) const gooch::ImageBackend* gooch_image_backend_v4() {
  static const gooch::ImageBackend backend{&gooch::module_encode_float,  &gooch::module_encode_8bit,
                                           &gooch::module_decode,        &gooch::module_decode_metadata,
                                           &gooch::module_decode_info,   &gooch::module_draw_text,
                                           &gooch::module_measure_text};
  return &backend;
}
