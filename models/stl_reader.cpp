// The binary STL reader; see stl_reader.h for what it reads and why it
// exists beside assimp.
#include "models/stl_reader.h"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "harness/core/error.h"

namespace gooch::models {

namespace {

constexpr std::size_t kHeader = 84, kRecord = 50;
constexpr const char* kCapWhy = " (models/mesh.h: about 11 GB to render and compare at the cap)";

std::uint32_t load_u32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

std::uint64_t mix(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  std::uint64_t h = (std::uint64_t(x) << 32 | y) * 0x9E3779B97F4A7C15ull;
  h ^= (h >> 29) + std::uint64_t(z) * 0xC2B2AE3D27D4EB4Full;
  return h ^ (h >> 32);
}

}  // namespace

std::optional<Mesh> read_binary_stl(std::string_view bytes, const std::string& name, std::size_t max_triangles,
                                    std::size_t max_vertices) {
  if (bytes.size() < kHeader) return std::nullopt;
  const std::uint64_t count = load_u32(bytes.data() + 80);
  if (count == 0 || kHeader + count * kRecord != bytes.size()) return std::nullopt;
  if (count > max_triangles) {
    throw Error(ExitCode::unsupported, name + ": " + std::to_string(count) +
                                           " triangles declared by its binary STL header, above the cap of " +
                                           std::to_string(max_triangles) + " triangles" + kCapWhy);
  }
  Mesh mesh;
  mesh.name = name;
  mesh.indices.resize(3 * count);
  // Distinct positions by their bits: an open-addressing table of vertex
  // numbers, grown at half full. A closed mesh has about half as many
  // vertices as triangles, so it starts at about as many slots as triangles.
  std::size_t slots = 1024;
  while (slots < count) slots *= 2;
  std::vector<std::uint32_t> table(slots, UINT32_MAX);
  std::vector<std::array<std::uint32_t, 3>> bits;  // each position's bits, beside mesh.positions
  bits.reserve(count / 2 + 16);
  mesh.positions.reserve(count / 2 + 16);
  const auto grow = [&] {
    slots *= 2;
    table.assign(slots, UINT32_MAX);
    for (std::uint32_t v = 0; v < bits.size(); ++v) {
      std::size_t s = mix(bits[v][0], bits[v][1], bits[v][2]) & (slots - 1);
      while (table[s] != UINT32_MAX) s = (s + 1) & (slots - 1);
      table[s] = v;
    }
  };
  const char* record = bytes.data() + kHeader;
  for (std::uint64_t t = 0; t < count; ++t, record += kRecord) {
    for (int k = 0; k < 3; ++k) {
      const char* p = record + 12 + 12 * k;  // after the facet normal
      const std::array<std::uint32_t, 3> b{load_u32(p), load_u32(p + 4), load_u32(p + 8)};
      std::size_t s = mix(b[0], b[1], b[2]) & (slots - 1);
      std::uint32_t v;
      while ((v = table[s]) != UINT32_MAX && bits[v] != b) s = (s + 1) & (slots - 1);
      if (v == UINT32_MAX) {
        v = std::uint32_t(bits.size());
        if (v >= max_vertices) {
          throw Error(ExitCode::unsupported, name + ": more than " + std::to_string(max_vertices) +
                                                 " distinct vertex positions in its " + std::to_string(count) +
                                                 " triangles, above the cap of " + std::to_string(max_vertices) +
                                                 " vertices" + kCapWhy);
        }
        table[s] = v;
        bits.push_back(b);
        mesh.positions.emplace_back(std::bit_cast<float>(b[0]), std::bit_cast<float>(b[1]),
                                    std::bit_cast<float>(b[2]));
        if (2 * bits.size() > slots) grow();
      }
      mesh.indices[3 * t + std::size_t(k)] = v;
    }
  }
  return mesh;
}

}  // namespace gooch::models
