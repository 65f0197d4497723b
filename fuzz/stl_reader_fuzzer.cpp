// libFuzzer target: the binary STL reader (models/stl_reader.h) on bytes
// whose header count mostly matches their size (the reader takes only
// those; random sizes would almost never reach it), then the checks every
// import makes of what it returns. Rejections must be gooch::Error; an
// index out of range, or anything else, is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "harness/core/error.h"
#include "models/stl_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  // The first byte even: the count set to what the size holds, the size cut to it.
  if (size > 0 && (data[0] & 1) == 0 && bytes.size() >= 84) {
    const std::uint32_t count = std::uint32_t((bytes.size() - 84) / 50);
    std::memcpy(bytes.data() + 80, &count, 4);
    bytes.resize(84 + std::size_t(count) * 50);
  }
  try {
    const auto mesh = gooch::models::read_binary_stl(bytes, "fuzz.stl", 1u << 16, 1u << 16);
    if (mesh) {
      if (mesh->indices.size() != 3 * ((bytes.size() - 84) / 50)) std::abort();
      for (std::uint32_t i : mesh->indices) {
        if (i >= mesh->positions.size()) std::abort();
      }
      gooch::models::validate_mesh(*mesh);
    }
  } catch (const gooch::Error&) {
  }
  return 0;
}
