// The binary PLY triangle reader; see ply_reader.h for what it reads and why
// it exists beside assimp.
#include "models/ply_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "harness/core/error.h"
#include "models/mesh_adjacency.h"

namespace gooch::models {

namespace {

enum class Scalar : std::uint8_t { i8, u8, i16, u16, i32, u32, f32, f64, unknown };

Scalar scalar_of(const std::string& t) {
  if (t == "char" || t == "int8") return Scalar::i8;
  if (t == "uchar" || t == "uint8") return Scalar::u8;
  if (t == "short" || t == "int16") return Scalar::i16;
  if (t == "ushort" || t == "uint16") return Scalar::u16;
  if (t == "int" || t == "int32") return Scalar::i32;
  if (t == "uint" || t == "uint32") return Scalar::u32;
  if (t == "float" || t == "float32") return Scalar::f32;
  if (t == "double" || t == "float64") return Scalar::f64;
  return Scalar::unknown;
}

std::size_t size_of(Scalar s) {
  switch (s) {
    case Scalar::i8: case Scalar::u8: return 1;
    case Scalar::i16: case Scalar::u16: return 2;
    case Scalar::i32: case Scalar::u32: case Scalar::f32: return 4;
    case Scalar::f64: return 8;
    case Scalar::unknown: break;
  }
  return 0;
}

template <typename T>
T load(const char* p, bool swap) {
  std::array<char, sizeof(T)> b;
  std::memcpy(b.data(), p, sizeof(T));
  if (swap) std::reverse(b.begin(), b.end());
  return std::bit_cast<T>(b);
}

// As assimp 5.2's PLY loader converts a property to its (single-precision) float.
float as_float(const char* p, Scalar s, bool swap) {
  switch (s) {
    case Scalar::i8: return float(load<std::int8_t>(p, swap));
    case Scalar::u8: return float(load<std::uint8_t>(p, swap));
    case Scalar::i16: return float(load<std::int16_t>(p, swap));
    case Scalar::u16: return float(load<std::uint16_t>(p, swap));
    case Scalar::i32: return float(load<std::int32_t>(p, swap));
    case Scalar::u32: return float(load<std::uint32_t>(p, swap));
    case Scalar::f32: return load<float>(p, swap);
    case Scalar::f64: return float(load<double>(p, swap));
    case Scalar::unknown: break;
  }
  return 0.0f;
}

// An integer property; false for a float type or a negative value.
bool as_index(const char* p, Scalar s, bool swap, std::uint64_t& out) {
  std::int64_t v = 0;
  switch (s) {
    case Scalar::i8: v = load<std::int8_t>(p, swap); break;
    case Scalar::u8: v = load<std::uint8_t>(p, swap); break;
    case Scalar::i16: v = load<std::int16_t>(p, swap); break;
    case Scalar::u16: v = load<std::uint16_t>(p, swap); break;
    case Scalar::i32: v = load<std::int32_t>(p, swap); break;
    case Scalar::u32: v = load<std::uint32_t>(p, swap); break;
    default: return false;
  }
  if (v < 0) return false;
  out = std::uint64_t(v);
  return true;
}

struct Property {
  std::string name;
  bool list = false;
  Scalar count = Scalar::unknown, value = Scalar::unknown;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

// assimp 5.2's aiProcess_JoinIdenticalVertices, reproduced so that a mesh
// read here is the mesh assimp gave (tests/models/ply_reader_test.cpp): the
// used vertices in order go into a std::unordered_map hashed by the bits of
// the position (hash_combine of std::hash<float> of x, y, z, the map made
// with one bucket per vertex of the file), whose equality is a distance of
// at most 1e-5 in position and in normal. So exact duplicates always join,
// and vertices closer than 1e-5 join when their hashes share a bucket (by
// chance: (1e-7, 0, 0) joined the origin in a three-triangle file while
// (1.000001, 0, 0) stayed apart from (1, 0, 0)). Returns, per used vertex, the
// first vertex it was joined to (itself if none).
std::vector<std::uint32_t> join_like_assimp(const std::vector<glm::vec3>& positions,
                                            const std::vector<glm::vec3>* normals, std::size_t file_vertices) {
  struct Vertex {
    glm::vec3 position, normal;
  };
  struct Hash {
    std::size_t operator()(const Vertex& v) const noexcept {
      std::size_t seed = 0;
      for (int k = 0; k < 3; ++k) seed ^= std::hash<float>()(v.position[k]) + 0x9e3779b9 + (seed << 6) + (seed >> 2);
      return seed;
    }
  };
  struct Equal {
    static float square_length(const glm::vec3& a, const glm::vec3& b) {
      const float x = a.x - b.x, y = a.y - b.y, z = a.z - b.z;
      return x * x + y * y + z * z;
    }
    bool operator()(const Vertex& a, const Vertex& b) const {
      constexpr float kEpsilon = 1e-5f;
      const float square_epsilon = kEpsilon * kEpsilon;
      return !(square_length(a.position, b.position) > square_epsilon) &&
             !(square_length(a.normal, b.normal) > square_epsilon);
    }
  };
  std::unordered_map<Vertex, std::uint32_t, Hash, Equal> index(file_vertices, Hash(), Equal());
  index.reserve(file_vertices);
  std::vector<std::uint32_t> first(positions.size());
  for (std::size_t u = 0; u < positions.size(); ++u) {
    const Vertex v{positions[u], normals ? (*normals)[u] : glm::vec3(0.0f)};
    const auto it = index.find(v);
    if (it == index.end()) {
      index[v] = std::uint32_t(u);
      first[u] = std::uint32_t(u);
    } else {
      first[u] = it->second;
    }
  }
  return first;
}

}  // namespace

std::optional<PlyTriangles> read_ply_triangles(std::string_view bytes, const std::string& name,
                                               std::size_t max_triangles, std::size_t max_vertices) {
  const std::size_t header_end = bytes.find("\nend_header");
  if (bytes.substr(0, 4) != "ply\n" || header_end == std::string_view::npos) return std::nullopt;
  std::size_t body = bytes.find('\n', header_end + 1);
  if (body == std::string_view::npos) return std::nullopt;
  ++body;
  // The header as ply_body_mismatch left it: known lines, one space between words.
  std::istringstream header{std::string(bytes.substr(0, header_end))};
  std::string format;
  std::vector<Element> elements;
  for (std::string line; std::getline(header, line);) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      Element e;
      words >> e.name >> e.count;
      if (!words) return std::nullopt;
      elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (elements.empty()) return std::nullopt;
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count, value;
        words >> count >> value;
        p.list = true;
        p.count = scalar_of(count);
        p.value = scalar_of(value);
      } else {
        p.value = scalar_of(type);
      }
      words >> p.name;
      if (!words || p.value == Scalar::unknown || (p.list && p.count == Scalar::unknown)) return std::nullopt;
      elements.back().properties.push_back(std::move(p));
    } else if (keyword != "ply" && keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      return std::nullopt;
    }
  }
  const bool swap = (format == "binary_big_endian") == (std::endian::native == std::endian::little);
  if (format != "binary_little_endian" && format != "binary_big_endian") return std::nullopt;
  if (elements.size() != 2 || elements[0].name != "vertex" || elements[1].name != "face") return std::nullopt;
  const Element& vertex = elements[0];
  const Element& face = elements[1];
  if (face.properties.size() != 1 || !face.properties[0].list ||
      (face.properties[0].name != "vertex_indices" && face.properties[0].name != "vertex_index")) {
    return std::nullopt;
  }
  // Where x, y, z (and nx, ny, nz) sit in a vertex record.
  std::size_t stride = 0;
  std::array<std::ptrdiff_t, 6> offset;
  offset.fill(-1);
  std::array<Scalar, 6> type{};
  static constexpr std::array<const char*, 6> kNames{"x", "y", "z", "nx", "ny", "nz"};
  for (const Property& p : vertex.properties) {
    if (p.list) return std::nullopt;
    // Colours and texture coordinates take part in assimp's join: such
    // files are left to it. What scanners add beside (confidence,
    // intensity) assimp reads into nothing.
    if (p.name != "x" && p.name != "y" && p.name != "z" && p.name != "nx" && p.name != "ny" && p.name != "nz" &&
        p.name != "confidence" && p.name != "intensity") {
      return std::nullopt;
    }
    for (std::size_t k = 0; k < kNames.size(); ++k) {
      if (p.name == kNames[k]) {
        if (offset[k] >= 0) return std::nullopt;  // named twice: assimp's choice is not ours to guess
        offset[k] = std::ptrdiff_t(stride);
        type[k] = p.value;
      }
    }
    stride += size_of(p.value);
  }
  if (offset[0] < 0 || offset[1] < 0 || offset[2] < 0) return std::nullopt;
  const int normal_parts = int(offset[3] >= 0) + int(offset[4] >= 0) + int(offset[5] >= 0);
  if (normal_parts != 0 && normal_parts != 3) return std::nullopt;
  const bool normals = normal_parts == 3;
  if (face.count > max_triangles) {
    // The message of the assimp path (mesh_import.cpp): faces as read.
    throw Error(ExitCode::unsupported, name + ": " + std::to_string(face.count) +
                                           " faces as read, above the cap of " + std::to_string(max_triangles) +
                                           " triangles (models/mesh.h: about 11 GB to render and compare at the cap)");
  }
  // ply_body_mismatch checked the body holds at least the fixed-size records;
  // faces are checked as they are read.
  const std::uint64_t available = bytes.size() - body;
  if (vertex.count > available / std::max<std::size_t>(stride, 1) || vertex.count >= (std::uint64_t(1) << 32)) {
    return std::nullopt;
  }
  const Property& list = face.properties[0];
  const std::size_t count_bytes = size_of(list.count), index_bytes = size_of(list.value);
  const std::size_t face_bytes = count_bytes + 3 * index_bytes;
  const std::uint64_t faces_at = body + vertex.count * stride;
  if (face.count > (bytes.size() - faces_at) / face_bytes) return std::nullopt;  // not all triangles, or short
  if (bytes.size() - faces_at != face.count * face_bytes) return std::nullopt;   // polygons, or a body that runs on

  PlyTriangles out;
  out.faces = face.count;
  out.has_normals = normals;
  std::vector<std::uint32_t>& indices = out.mesh.indices;
  indices.resize(3 * face.count);
  const std::uint32_t vertices = std::uint32_t(vertex.count);
  {
    const char* p = bytes.data() + faces_at;
    for (std::uint64_t f = 0; f < face.count; ++f, p += face_bytes) {
      std::uint64_t n = 0;
      if (!as_index(p, list.count, swap, n) || n != 3) return std::nullopt;
      for (int k = 0; k < 3; ++k) {
        std::uint64_t i = 0;
        if (!as_index(p + count_bytes + std::size_t(k) * index_bytes, list.value, swap, i) || i >= vertices) {
          return std::nullopt;
        }
        indices[3 * f + std::size_t(k)] = std::uint32_t(i);
      }
    }
  }
  // Referenced vertices in the file's order (as aiProcess_JoinIdenticalVertices
  // keeps them), exact duplicates joined to the first.
  std::vector<std::uint32_t> remap(vertices, UINT32_MAX);
  for (std::uint32_t i : indices) remap[i] = 0;
  std::vector<glm::vec3> positions, file_normals;
  const char* base = bytes.data() + body;
  const auto value = [&](std::uint32_t v, std::size_t k) {
    return as_float(base + std::size_t(v) * stride + std::size_t(offset[k]), type[k], swap);
  };
  std::vector<std::uint32_t> used;
  used.reserve(vertices);
  for (std::uint32_t v = 0; v < vertices; ++v) {
    if (remap[v] == UINT32_MAX) continue;
    used.push_back(v);
  }
  positions.resize(used.size());
  if (normals) file_normals.resize(used.size());
  for (std::size_t u = 0; u < used.size(); ++u) {
    positions[u] = glm::vec3(value(used[u], 0), value(used[u], 1), value(used[u], 2));
    if (normals) file_normals[u] = glm::vec3(value(used[u], 3), value(used[u], 4), value(used[u], 5));
  }
  // Joining, as aiProcess_JoinIdenticalVertices does it (join_like_assimp):
  // run only where it can change something, that is where two used vertices
  // with different bits lie within its tolerance (found by the linear weld,
  // with margin), or where the vertex cap needs its count. Exact duplicates
  // alone need no join here: the clean-up after the import welds them
  // anyway (models/mesh_import.cpp), so the mesh it makes is the same.
  std::vector<std::uint32_t> first(used.size());
  bool near_duplicates = used.size() > max_vertices;
  if (!near_duplicates) {
    const std::vector<std::uint32_t> near = weld_by_position(positions, 4e-5f);
    for (std::size_t u = 0; u < used.size() && !near_duplicates; ++u) {
      near_duplicates = near[u] != u && std::memcmp(&positions[u], &positions[near[u]], sizeof(glm::vec3)) != 0;
    }
  }
  if (near_duplicates) {
    first = join_like_assimp(positions, normals ? &file_normals : nullptr, vertices);
  } else {
    for (std::size_t u = 0; u < used.size(); ++u) first[u] = std::uint32_t(u);
  }
  // Keep the first of each, in order.
  std::vector<std::uint32_t> compact(used.size(), UINT32_MAX);
  Mesh& m = out.mesh;
  m.positions.reserve(used.size());
  if (normals) m.normals.reserve(used.size());
  for (std::size_t u = 0; u < used.size(); ++u) {
    if (first[u] != u) continue;
    compact[u] = std::uint32_t(m.positions.size());
    m.positions.push_back(positions[u]);
    if (normals) m.normals.push_back(file_normals[u]);
  }
  for (std::size_t u = 0; u < used.size(); ++u) remap[used[u]] = compact[first[u]];
  for (std::uint32_t& i : indices) i = remap[i];
  m.name = name;
  return out;
}

}  // namespace gooch::models
