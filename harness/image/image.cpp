#include "harness/image/image.h"

#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <mutex>
#include <cmath>
#include <cstdlib>

namespace gooch {

namespace detail {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;  // x86-64 and arm64 (4 KiB base pages) PMD size
constexpr std::size_t kLargeBuffer = std::size_t(1) << 20;

// Large buffers freed are kept for the next one of the same size: a suite
// check allocates and frees one or two image-sized buffers a case (read-back,
// references decoded ahead, difference images), each over-aligned to a huge
// page, and glibc carves an aligned block out of fresh heap whenever the
// freed ones are not where the alignment needs them (their lifetimes
// overlap across threads). A fresh huge page is zeroed by the kernel on its
// first touch: in the paper suite's check that was 10% of its CPU time
// (perf, clear_page_erms) once references were decoded ahead. At most
// kKeptBuffers buffers and kKeptBytes are kept.
constexpr std::size_t kKeptBuffers = 8;
constexpr std::size_t kKeptBytes = std::size_t(256) << 20;

class KeptBuffers {
 public:
  void* take(std::size_t size) {
    const std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < count_; ++i) {
      if (kept_[i].size != size) continue;
      void* p = kept_[i].p;
      bytes_ -= size;
      kept_[i] = kept_[--count_];
      return p;
    }
    return nullptr;
  }
  bool keep(void* p, std::size_t size) {
    const std::lock_guard lock(mutex_);
    if (count_ == kKeptBuffers || bytes_ + size > kKeptBytes) return false;
    kept_[count_++] = {p, size};
    bytes_ += size;
    return true;
  }
 private:
  struct Buffer {
    void* p;
    std::size_t size;
  };
  std::mutex mutex_;
  std::array<Buffer, kKeptBuffers> kept_{};
  std::size_t count_ = 0, bytes_ = 0;
};

KeptBuffers& kept_buffers() {
  // Never destroyed: an image in a static object may be freed after it
  // would have been (the buffers it keeps stay reachable until exit).
  static KeptBuffers* const kept = new KeptBuffers;
  return *kept;
}

std::size_t huge_page_size(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

}  // namespace

void* allocate_pixels(std::size_t bytes) {
  if (bytes < kLargeBuffer) return ::operator new(bytes);
  // Whole, aligned huge pages, so that the kernel can back all of it.
  const std::size_t size = huge_page_size(bytes);
  if (void* kept = kept_buffers().take(size)) return kept;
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
    return;
  }
  if (!kept_buffers().keep(p, huge_page_size(bytes))) std::free(p);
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
