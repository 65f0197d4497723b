// image_io.h: PNG through libspng (png_codec.h), everything else through the
// OpenImageIO module (image_backend.h), opened with dlopen on first use.
#include <dlfcn.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/profile.h"
#include "harness/image_io/image_backend.h"
#include "harness/image_io/png_codec.h"

// The folder of libgooch_oiio.so as the program that links gooch says it:
// declared weak, so a program that defines none links and leaves it null.
// The build tree's test main defines it (the build folder); so does the
// source that find_package(gooch) adds to a consumer (the package's own
// libdir wherever the prefix was found, cmake/goochConfig.cmake.in). The
// library itself holds no path, so an installed prefix can be moved.
extern "C" __attribute__((weak)) const char gooch_oiio_module_dir[];

namespace gooch {

namespace {

namespace fs = std::filesystem;

const ImageBackend* load_backend(std::string& why) {
  // $GOOCH_OIIO_MODULE when set; the folder the linking program names
  // (gooch_oiio_module_dir); beside the running executable (the gooch
  // binary of the build tree); the libdir beside an installed bin/
  // (GOOCH_BIN_TO_LIBDIR, a relative path).
  std::vector<fs::path> candidates;
  std::error_code ec;
  if (const char* env = std::getenv("GOOCH_OIIO_MODULE"); env && *env) candidates.emplace_back(env);
  if (gooch_oiio_module_dir && *gooch_oiio_module_dir) {
    candidates.push_back(fs::path(gooch_oiio_module_dir) / "libgooch_oiio.so");
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "libgooch_oiio.so");
    candidates.push_back(exe.parent_path() / GOOCH_BIN_TO_LIBDIR / "libgooch_oiio.so");
  }
  for (const fs::path& c : candidates) {
    if (!fs::exists(c, ec)) {
      why += "\n  " + c.string() + ": not found";
      continue;
    }
    void* handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      why += "\n  " + c.string() + ": " + dlerror();
      continue;
    }
    using Entry = const ImageBackend* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "gooch_image_backend_v4"));
    if (!entry) {
      why += "\n  " + c.string() + ": no gooch_image_backend_v4";
      continue;
    }
    return entry();
  }
  return nullptr;
}

struct BackendSlot {
  std::once_flag once;
  const ImageBackend* backend = nullptr;
  std::string why;
};

BackendSlot& slot() {
  static BackendSlot s;
  return s;
}

}  // namespace

const ImageBackend& image_backend() {
  BackendSlot& s = slot();
  std::call_once(s.once, [&s] { s.backend = load_backend(s.why); });
  if (!s.backend) {
    throw Error(ExitCode::internal, "cannot load the OpenImageIO module libgooch_oiio.so; tried:" + s.why);
  }
  return *s.backend;
}

void preload_image_backend() {
  std::thread([] {
    try {
      image_backend();
    } catch (const Error&) {
      // Reported by the first real use.
    }
  }).detach();
}

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

bool png_path(const std::string& path) { return lower_extension(path) == ".png"; }

void write_bytes(const std::string& path, const std::vector<unsigned char>& bytes, DurableBatch* batch) {
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), batch);
}

}  // namespace

bool writable_image_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  for (const char* e : kWritableImageExtensions) {
    if (ext == e) return true;
  }
  return false;
}

void write_image(const std::string& path, const ImageF& image, const WriteOptions& options, DurableBatch* batch) {
  const profile::Scope timed(profile::Stage::encode);  // the write inside is charged to its own stages
  write_bytes(path, png_path(path) ? png::encode(path, image, options)
                                   : image_backend().encode_float(path, image, options),
              batch);
}

std::string encode_image(const std::string& path, const ImageF& image, const WriteOptions& options) {
  const profile::Scope timed(profile::Stage::encode);
  const std::vector<unsigned char> bytes =
      png_path(path) ? png::encode(path, image, options) : image_backend().encode_float(path, image, options);
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

void write_image(const std::string& path, const Image8& image, const WriteOptions& options, DurableBatch* batch) {
  const profile::Scope timed(profile::Stage::encode);
  write_bytes(path, png_path(path) ? png::encode(path, image, options)
                                   : image_backend().encode_8bit(path, image, options),
              batch);
}

namespace {

ImageFileInfo file_info(const png::PngInfo& header) {
  ImageFileInfo info;
  info.format = "png";
  info.width = header.width;
  info.height = header.height;
  info.channels = header.channels;
  info.has_alpha = header.has_alpha;
  info.sample_type = std::to_string(header.bit_depth) + "-bit" + (header.color_type == 3 ? " palette" : "");
  for (const std::string& chunk : header.colour_chunks) info.notes.push_back(chunk + " chunk not applied");
  return info;
}

}  // namespace

ImageF read_image(const std::string& path, ImageFileInfo* info) {
  return decode_image(path, read_input_file(path, kMaxImageFileBytes, "image"), info);
}

ImageF decode_image(const std::string& path, const std::string& bytes, ImageFileInfo* info) {
  if (!png::is_png(bytes)) return image_backend().decode(path, bytes, kMaxImagePixels, info);
  png::PngInfo header;
  ImageF image = png::decode(path, bytes, kMaxImagePixels, &header);
  if (info) *info = file_info(header);
  return image;
}

ImageFileInfo read_image_info(const std::string& path) {
  return decode_image_info(path, read_input_file(path, kMaxImageFileBytes, "image"));
}

ImageFileInfo decode_image_info(const std::string& path, const std::string& bytes) {
  if (!png::is_png(bytes)) return image_backend().decode_info(path, bytes);
  ImageFileInfo info = file_info(png::read_info(path, bytes));
  // libspng refuses a zero width or height in IHDR itself; kept for the contract.
  if (info.width <= 0 || info.height <= 0) {
    throw Error(ExitCode::input, path + ": the header declares an image of " + std::to_string(info.width) + "x" +
                                     std::to_string(info.height) + " pixels");
  }
  return info;
}

std::map<std::string, std::string> read_image_metadata(const std::string& path) {
  const std::string bytes = read_input_file(path, kMaxImageFileBytes, "image");
  if (png::is_png(bytes)) return png::decode_text(path, bytes);
  return image_backend().decode_metadata(path, bytes);
}

}  // namespace gooch
