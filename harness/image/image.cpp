#include "harness/image/image.h"

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace gooch {

namespace detail {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;  // x86-64 and arm64 (4 KiB base pages) PMD size
constexpr std::size_t kLargeBuffer = std::size_t(1) << 20;
}  // namespace

void* allocate_pixels(std::size_t bytes) {
  if (bytes < kLargeBuffer) return ::operator new(bytes);
  // Whole, aligned huge pages, so that the kernel can back all of it.
  const std::size_t size = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, size);
  if (!p) throw std::bad_alloc();
  // Advice only: where THP is off (or "never") this fails or does nothing,
  // and the buffer is ordinary memory.
  (void)madvise(p, size, MADV_HUGEPAGE);
  return p;
}

void free_pixels(void* p, std::size_t bytes) noexcept {
  if (bytes < kLargeBuffer) {
    ::operator delete(p);
  } else {
    std::free(p);
  }
}

}  // namespace detail

ImageF to_float(const Image8& image) {
  ImageF out(image.width, image.height, image.channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) out.pixels[i] = float(image.pixels[i]) / 255.0f;
  return out;
}

Image8 to_8bit(const ImageF& image) {
  Image8 out(image.width, image.height, image.channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    float v = image.pixels[i];
    v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
    out.pixels[i] = std::uint8_t(std::lround(v * 255.0f));
  }
  return out;
}

}  // namespace gooch
