#pragma once
// PNG files built byte by byte for the decoder's tests, with zlib and
// nothing of libspng or OpenImageIO, so that what a test expects is derived
// from the samples it put in (PNG specification, ISO/IEC 15948:2003): any
// colour type and depth, palettes, tRNS, ancillary chunks, Adam7 interlacing,
// and damage (a wrong CRC, a cut file, a lying header).

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gooch::testing_png {

inline void put32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s.push_back(char((v >> shift) & 0xFF));
}

// A chunk: length, type, data, CRC over type and data.
inline std::string chunk(const std::string& type, const std::string& data, bool break_crc = false) {
  std::string c;
  put32(c, std::uint32_t(data.size()));
  std::string body = type + data;
  c += body;
  std::uint32_t crc = std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size())));
  if (break_crc) crc ^= 1;
  put32(c, crc);
  return c;
}

inline std::string ihdr(std::uint32_t w, std::uint32_t h, int depth, int color_type, int interlace = 0) {
  std::string d;
  put32(d, w);
  put32(d, h);
  d.push_back(char(depth));
  d.push_back(char(color_type));
  d.push_back(0);  // deflate
  d.push_back(0);  // adaptive filtering
  d.push_back(char(interlace));
  return chunk("IHDR", d);
}

inline std::string deflate(const std::string& raw) {
  uLongf size = compressBound(uLong(raw.size()));
  std::string out(size, '\0');
  compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()),
            6);
  out.resize(size);
  return out;
}

inline const std::string& signature() {
  static const std::string s("\x89PNG\r\n\x1a\n", 8);
  return s;
}

// Samples (one value a channel, 0 .. 2^depth - 1) of a w x h image, row by
// row, packed at `depth` bits MSB first and each row prefixed with filter 0.
inline std::string scanlines(const std::vector<std::uint32_t>& samples, int w, int h, int channels, int depth) {
  std::string raw;
  const std::size_t row_values = std::size_t(w) * std::size_t(channels);
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);  // filter type None
    if (depth >= 8) {
      for (std::size_t i = 0; i < row_values; ++i) {
        const std::uint32_t v = samples[std::size_t(y) * row_values + i];
        if (depth == 16) raw.push_back(char(v >> 8));
        raw.push_back(char(v & 0xFF));
      }
    } else {
      int bits = 0;
      unsigned acc = 0;
      for (std::size_t i = 0; i < row_values; ++i) {
        acc = (acc << depth) | samples[std::size_t(y) * row_values + i];
        bits += depth;
        if (bits == 8) raw.push_back(char(acc)), acc = 0, bits = 0;
      }
      if (bits > 0) raw.push_back(char(acc << (8 - bits)));
    }
  }
  return raw;
}

// A whole non-interlaced PNG: signature, IHDR, `before_idat` (PLTE, tRNS,
// gAMA, ... already as chunks), IDAT, IEND.
inline std::string png(int w, int h, int depth, int color_type, int channels, const std::vector<std::uint32_t>& samples,
                       const std::string& before_idat = "") {
  return signature() + ihdr(std::uint32_t(w), std::uint32_t(h), depth, color_type) + before_idat +
         chunk("IDAT", deflate(scanlines(samples, w, h, channels, depth))) + chunk("IEND", "");
}

// Adam7: the seven passes' sub-images, each with its own scanlines.
inline std::string png_adam7(int w, int h, int channels, const std::vector<std::uint32_t>& samples) {
  static const int x0[7] = {0, 4, 0, 2, 0, 1, 0}, y0[7] = {0, 0, 4, 0, 2, 0, 1};
  static const int dx[7] = {8, 8, 4, 4, 2, 2, 1}, dy[7] = {8, 8, 8, 4, 4, 2, 2};
  const int color_type = channels == 4 ? 6 : channels == 3 ? 2 : channels == 2 ? 4 : 0;
  std::string raw;
  for (int p = 0; p < 7; ++p) {
    std::vector<std::uint32_t> sub;
    int sw = 0, sh = 0;
    for (int y = y0[p]; y < h; y += dy[p]) {
      ++sh;
      sw = 0;
      for (int x = x0[p]; x < w; x += dx[p]) {
        ++sw;
        for (int c = 0; c < channels; ++c) sub.push_back(samples[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)]);
      }
    }
    if (sw > 0 && sh > 0) raw += scanlines(sub, sw, sh, channels, 8);
  }
  return signature() + ihdr(std::uint32_t(w), std::uint32_t(h), 8, color_type, 1) + chunk("IDAT", deflate(raw)) +
         chunk("IEND", "");
}

}  // namespace gooch::testing_png
