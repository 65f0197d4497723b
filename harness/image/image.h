#pragma once
// In-memory images: row-major, top-left origin (row 0 is the top of the
// picture, as image files store it; GL's bottom-left readback is flipped once,
// in RenderTarget). Float images hold the values as shaded: by default display
// values with no transfer function applied, as SIG98 shades (a case with
// srgb_output shades linearly and encodes sRGB in
// harness/render/shaders/output_encoding.glsl). No files here: those are the
// image_io layer's (harness/image_io/image_io.h).

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace gooch {

// Pixel storage. Buffers of a megabyte or more are backed by transparent
// huge pages where the kernel offers them on request (THP "madvise" mode,
// Debian's default): a fresh buffer otherwise costs a page fault every 4 KiB
// on its first write, and a 1024x1024 FLIP comparison, which fills about
// 120 MB of fresh planes, spent 40% of its time in them (29.7k faults; 3.6k
// with huge pages, and half the CPU time; measured with perf stat).
// Smaller buffers come from operator new as usual.
namespace detail {
void* allocate_pixels(std::size_t bytes);
void free_pixels(void* p, std::size_t bytes) noexcept;
}  // namespace detail

template <typename T>
struct PixelAllocator {
  using value_type = T;
  PixelAllocator() = default;
  template <typename U>
  PixelAllocator(const PixelAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(detail::allocate_pixels(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { detail::free_pixels(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const PixelAllocator<U>&) const noexcept {
    return true;
  }
};

template <typename T>
using PixelVector = std::vector<T, PixelAllocator<T>>;

template <typename T>
struct ImageT {
  int width = 0;
  int height = 0;
  int channels = 4;
  PixelVector<T> pixels;  // width * height * channels values

  ImageT() = default;
  ImageT(int w, int h, int c = 4, T fill = T{})
      : width(w), height(h), channels(c), pixels(std::size_t(w) * std::size_t(h) * std::size_t(c), fill) {}

  bool empty() const { return pixels.empty(); }
  std::size_t index(int x, int y, int c = 0) const {
    return (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c);
  }
  T& at(int x, int y, int c = 0) { return pixels[index(x, y, c)]; }
  const T& at(int x, int y, int c = 0) const { return pixels[index(x, y, c)]; }
};

using ImageF = ImageT<float>;
using Image8 = ImageT<std::uint8_t>;

// 8-bit <-> float: v/255 and round(clamp(v)*255), the conversions GL uses for
// UNORM8 (GL 4.5 section 2.3.5.1 and 17.3.5).
ImageF to_float(const Image8& image);
Image8 to_8bit(const ImageF& image);

}  // namespace gooch
