// image_io.h through the OpenImageIO module (image_backend.h), opened with
// dlopen on first use.
#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/image_io/image_backend.h"

namespace gooch {

namespace {

namespace fs = std::filesystem;

const ImageBackend* load_backend(std::string& why) {
  // Beside the running executable first (the gooch binary, an installed
  // copy), then the build tree this code was compiled in (test binaries).
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "libgooch_oiio.so");
    candidates.push_back(exe.parent_path() / ".." / "lib" / "libgooch_oiio.so");
  }
  candidates.push_back(fs::path(GOOCH_MODULE_DIR) / "libgooch_oiio.so");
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
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "gooch_image_backend_v2"));
    if (!entry) {
      why += "\n  " + c.string() + ": no gooch_image_backend_v2";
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

void write_image(const std::string& path, const ImageF& image, const WriteOptions& options) {
  const std::vector<unsigned char> bytes = image_backend().encode_float(path, image, options);
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_image(const std::string& path, const Image8& image, const WriteOptions& options) {
  const std::vector<unsigned char> bytes = image_backend().encode_8bit(path, image, options);
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

ImageF read_image(const std::string& path) {
  return image_backend().decode(path, read_input_file(path, kMaxImageFileBytes, "image"));
}

std::map<std::string, std::string> read_image_metadata(const std::string& path) {
  return image_backend().decode_metadata(path, read_input_file(path, kMaxImageFileBytes, "image"));
}

}  // namespace gooch
