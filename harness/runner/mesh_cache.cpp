#include "harness/runner/mesh_cache.h"

#include <xxhash.h>

#include <cmath>
#include <cstring>
#include <system_error>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/profile.h"
#include "harness/runner/case_hash.h"

namespace gooch::runner {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'G', 'O', 'O', 'C', 'H', 'M', 'C', '\0'};
constexpr std::uint32_t kKindMesh = 1, kKindEdges = 2;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8;  // magic, format, kind, payload size; the XXH3 follows the payload
// A cache file is at most this big (a mesh at the caps of models/mesh.h).
constexpr std::uint64_t kMaxCacheFileBytes = std::uint64_t(4) << 30;

// Appends plain values and arrays of them, little-endian as the host is
// (the files never leave the machine that wrote them; a file from another
// byte order fails its checks and is rebuilt).
class Writer {
 public:
  // `payload_bytes`: what the fields will take (an estimate is fine): the
  // file is built in one buffer of that size, header first, with no
  // regrowth or final copy (a 253 MB edge file was copied three times, each
  // copy first-touching fresh memory at about 30 us a 4 KiB page here).
  explicit Writer(std::size_t payload_bytes = 0) {
    out_.reserve(kHeaderBytes + payload_bytes + 8);
    out_.resize(kHeaderBytes);
  }
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <typename T>
  void put_array(const std::vector<T>& v) {
    put(std::uint64_t(v.size()));
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put(std::uint64_t(s.size()));
    out_ += s;
  }
  std::string finish(std::uint32_t kind) {
    const std::uint64_t size = out_.size() - kHeaderBytes;
    std::memcpy(out_.data(), kMagic, sizeof kMagic);
    std::memcpy(out_.data() + 8, &kMeshCacheFormat, 4);
    std::memcpy(out_.data() + 12, &kind, 4);
    std::memcpy(out_.data() + 16, &size, 8);
    put(std::uint64_t(XXH3_64bits(out_.data() + kHeaderBytes, std::size_t(size))));
    return std::move(out_);
  }

 private:
  std::string out_;
};

template <typename T>
std::size_t bytes_of(const std::vector<T>& v) {
  return 8 + v.size() * sizeof(T);
}

// Reads what Writer wrote; every read checked against the bytes left.
class Reader {
 public:
  Reader(std::string_view bytes, std::size_t begin, std::size_t end) : p_(bytes.data() + begin), end_(bytes.data() + end) {}
  template <typename T>
  bool get(T& v) {
    if (std::size_t(end_ - p_) < sizeof v) return false;
    std::memcpy(&v, p_, sizeof v);
    p_ += sizeof v;
    return true;
  }
  template <typename T>
  bool get_array(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!get(n) || n > std::size_t(end_ - p_) / sizeof(T)) return false;
    v.resize(std::size_t(n));
    std::memcpy(v.data(), p_, std::size_t(n) * sizeof(T));
    p_ += std::size_t(n) * sizeof(T);
    return true;
  }
  bool get_string(std::string& s) {
    std::uint64_t n = 0;
    if (!get(n) || n > std::size_t(end_ - p_)) return false;
    s.assign(p_, std::size_t(n));
    p_ += std::size_t(n);
    return true;
  }
  // A run of n records of `size` bytes, in place (nullptr when short).
  const char* take(std::uint64_t n, std::size_t size) {
    if (n > std::size_t(end_ - p_) / size) return nullptr;
    const char* at = p_;
    p_ += std::size_t(n) * size;
    return at;
  }
  bool done() const { return p_ == end_; }

 private:
  const char* p_;
  const char* end_;
};

// The payload of a file of `kind`, or "" and `why`.
bool open_payload(std::string_view bytes, std::uint32_t kind, std::size_t& begin, std::size_t& end, std::string& why) {
  if (bytes.size() < kHeaderBytes + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    why = "not a gooch mesh cache file";
    return false;
  }
  std::uint32_t format = 0, k = 0;
  std::uint64_t size = 0;
  std::memcpy(&format, bytes.data() + 8, 4);
  std::memcpy(&k, bytes.data() + 12, 4);
  std::memcpy(&size, bytes.data() + 16, 8);
  if (format != kMeshCacheFormat) {
    why = "format " + std::to_string(format) + ", expected " + std::to_string(kMeshCacheFormat);
    return false;
  }
  if (k != kind) {
    why = "holds another kind of data";
    return false;
  }
  if (size != bytes.size() - kHeaderBytes - 8) {
    why = "truncated or overlong: its header declares " + std::to_string(size) + " payload bytes, it holds " +
          std::to_string(bytes.size() - kHeaderBytes - 8);
    return false;
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (XXH3_64bits(bytes.data() + kHeaderBytes, std::size_t(size)) != stored) {
    why = "checksum mismatch (the bytes changed after they were written)";
    return false;
  }
  begin = kHeaderBytes;
  end = kHeaderBytes + std::size_t(size);
  return true;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Mapped (files.h: the cache's files are only ever replaced by rename), or
// nullopt when absent; a file that cannot be read counts as corrupt.
std::optional<MappedInput> read_cache_file(const fs::path& path, std::string* why) {
  if (!input_exists(path)) return std::nullopt;
  try {
    return map_input_file(path, kMaxCacheFileBytes, "mesh cache file");
  } catch (const Error& e) {
    if (why) *why = e.what();
    return std::nullopt;
  }
}

// A cache file mapped and parsed by `parse` (deserialize_mesh or _edges):
// nullopt when absent or corrupt, then `why` names the file and what failed.
template <typename Parse>
auto load_cache_file(const fs::path& path, std::string* why, Parse parse)
    -> decltype(parse(std::string_view(), std::declval<std::string&>())) {
  const profile::Scope timed(profile::Stage::mesh_cache);
  const std::optional<MappedInput> file = read_cache_file(path, why);
  if (!file) return std::nullopt;
  std::string reason;
  auto parsed = parse(file->bytes(), reason);
  if (!parsed && why) *why = path.string() + ": " + reason;
  return parsed;
}

void store(const fs::path& folder, const fs::path& path, const std::string& bytes) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error(ExitCode::output, folder.string() + ": cannot create: " + ec.message());
  write_file_atomically(path, bytes);
}

}  // namespace

std::string MeshCache::mesh_key(const fs::path& file, const models::ImportOptions& o) {
  Xxh3Sink h;
  const auto feed = [&](const auto& v) { h.bytes(&v, sizeof v); };
  feed(kMeshCacheFormat);
  // Streamed into the hash: the import reads the file again only on a miss.
  try {
    read_input_chunks(file, kMaxMeshFileBytes, "mesh file", [&](std::string_view c) { h.bytes(c.data(), c.size()); });
  } catch (const Error&) {
    return "";
  }
  h.bytes(file.string().data(), file.string().size());  // the mesh's name is its path
  feed(o.normalize);
  feed(o.crease_angle_degrees);
  feed(o.normals);
  feed(o.weld_tolerance);
  feed(o.fix_winding);
  feed(o.max_triangles);
  feed(o.max_vertices);
  feed(o.assimp_only);
  return h.hex();
}

std::string MeshCache::edges_key(const std::string& mesh_key, const models::EdgeOptions& o) {
  Xxh3Sink h;
  const auto feed = [&](const auto& v) { h.bytes(&v, sizeof v); };
  feed(kMeshCacheFormat);
  h.bytes(mesh_key.data(), mesh_key.size());
  feed(o.crease_angle_degrees);
  feed(o.split_normal_degrees);
  feed(o.weld_tolerance);
  return h.hex();
}

std::string serialize_mesh(const models::Mesh& m, bool normals_can_vanish) {
  std::size_t warnings = 0;
  for (const std::string& s : m.warnings) warnings += 8 + s.size();
  Writer w(8 + m.name.size() + bytes_of(m.positions) + bytes_of(m.normals) + bytes_of(m.indices) +
           sizeof m.source_transform + 8 + warnings + 2);
  w.put_string(m.name);
  w.put_array(m.positions);
  w.put_array(m.normals);
  w.put_array(m.indices);
  w.put(m.source_transform);
  w.put(std::uint64_t(m.warnings.size()));
  for (const std::string& s : m.warnings) w.put_string(s);
  w.put(std::uint8_t(m.closed_outward ? 1 : 0));
  w.put(std::uint8_t(normals_can_vanish ? 1 : 0));
  return w.finish(kKindMesh);
}

std::optional<CachedMesh> deserialize_mesh(std::string_view bytes, std::string& why) {
  std::size_t begin = 0, end = 0;
  if (!open_payload(bytes, kKindMesh, begin, end, why)) return std::nullopt;
  Reader r(bytes, begin, end);
  CachedMesh cached;
  models::Mesh& m = cached.mesh;
  std::uint64_t warnings = 0;
  if (!r.get_string(m.name) || !r.get_array(m.positions) || !r.get_array(m.normals) || !r.get_array(m.indices) ||
      !r.get(m.source_transform) || !r.get(warnings) || warnings > end - begin) {
    why = "its arrays do not fit its bytes";
    return std::nullopt;
  }
  m.warnings.resize(std::size_t(warnings));
  for (std::string& s : m.warnings) {
    if (!r.get_string(s)) {
      why = "its warnings do not fit its bytes";
      return std::nullopt;
    }
  }
  std::uint8_t closed_outward = 0;
  if (!r.get(closed_outward) || closed_outward > 1) {
    why = "no valid closed_outward flag";
    return std::nullopt;
  }
  m.closed_outward = closed_outward == 1;
  std::uint8_t normals_can_vanish = 0;
  if (!r.get(normals_can_vanish) || normals_can_vanish > 1) {
    why = "no valid normals_can_vanish flag";
    return std::nullopt;
  }
  cached.normals_can_vanish = normals_can_vanish == 1;
  if (!r.done()) {
    why = "bytes after its last field";
    return std::nullopt;
  }
  // What every stage relies on, as validate_mesh checks an import.
  try {
    models::validate_mesh(m);
  } catch (const Error& e) {
    why = std::string("invalid mesh: ") + e.what();
    return std::nullopt;
  }
  return cached;
}

// Edges: positions, faces, and per edge (a, b, faces, face count, flags).
// The three index lists are derived on load, and face normals per view
// (models::face_normal), by the arithmetic classify_edges uses (so they are
// the same bits): storing them would double the file for nothing. Every face
// is checked to have an area, so that arithmetic never divides by zero.
std::string serialize_edges(const models::EdgeClassification& e) {
  Writer w(bytes_of(e.positions) + bytes_of(e.faces) + 8 + 20 * e.edges.size() + 8 + e.edges.size() + 16);
  w.put_array(e.positions);
  w.put_array(e.faces);
  std::vector<std::uint32_t> packed;
  packed.reserve(5 * e.edges.size());
  std::vector<std::uint8_t> flags;
  flags.reserve(e.edges.size());
  for (const models::Edge& x : e.edges) {
    packed.insert(packed.end(), {x.a, x.b, x.faces[0], x.faces[1], x.face_count});
    flags.push_back(std::uint8_t((x.dihedral_crease ? 1 : 0) | (x.normals_split ? 2 : 0)));
  }
  w.put_array(packed);
  w.put_array(flags);
  w.put(std::uint64_t(e.non_manifold_edge_count));
  w.put(std::uint64_t(e.split_normal_edge_count));
  return w.finish(kKindEdges);
}

std::optional<models::EdgeClassification> deserialize_edges(std::string_view bytes, std::string& why) {
  std::size_t begin = 0, end = 0;
  if (!open_payload(bytes, kKindEdges, begin, end, why)) return std::nullopt;
  Reader r(bytes, begin, end);
  models::EdgeClassification e;
  std::uint64_t packed_count = 0, flag_count = 0, non_manifold = 0, split = 0;
  const char* packed = nullptr;
  const char* flags = nullptr;
  // The per-edge records are read in place from the file's bytes (no copy).
  if (!r.get_array(e.positions) || !r.get_array(e.faces) || !r.get(packed_count) ||
      !(packed = r.take(packed_count, 4)) || !r.get(flag_count) || !(flags = r.take(flag_count, 1)) ||
      !r.get(non_manifold) || !r.get(split) || !r.done() || packed_count != 5 * flag_count) {
    why = "its arrays do not fit its bytes";
    return std::nullopt;
  }
  const std::size_t vertices = e.positions.size(), faces = e.faces.size();
  for (const glm::vec3& p : e.positions) {
    if (!finite(p)) {
      why = "a non-finite position";
      return std::nullopt;
    }
  }
  for (const std::array<std::uint32_t, 3>& f : e.faces) {
    if (f[0] >= vertices || f[1] >= vertices || f[2] >= vertices) {
      why = "a face index out of range";
      return std::nullopt;
    }
    // classify_edges' own arithmetic (edge_extraction.cpp).
    const glm::dvec3 pa(e.positions[f[0]]), pb(e.positions[f[1]]), pc(e.positions[f[2]]);
    const glm::dvec3 cross = glm::cross(pb - pa, pc - pa);
    const double len = glm::length(cross);
    if (!(len > 0.0)) {
      why = "a zero-area face";
      return std::nullopt;
    }
  }
  e.edges.resize(std::size_t(flag_count));
  std::size_t counted_non_manifold = 0, counted_split = 0;
  for (std::size_t i = 0; i < e.edges.size(); ++i) {
    models::Edge& x = e.edges[i];
    std::uint32_t q[5];
    std::memcpy(q, packed + 20 * i, sizeof q);
    const auto flag = std::uint8_t(flags[i]);
    x = {q[0], q[1], {q[2], q[3]}, q[4], (flag & 1) != 0, (flag & 2) != 0};
    if (x.a >= x.b || x.b >= vertices || x.face_count == 0 || x.faces[0] >= faces ||
        (x.face_count > 1 && x.faces[1] >= faces) || flag > 3) {
      why = "edge " + std::to_string(i) + " out of range";
      return std::nullopt;
    }
    const auto index = std::uint32_t(i);
    // The lists in classify_edges' order (edges in (a, b) order, each list ascending).
    if (x.face_count == 1) {
      e.boundary_edges.push_back(index);
    } else if (x.face_count > 2) {
      ++counted_non_manifold;
      e.crease_edges.push_back(index);
    } else {
      e.manifold_edges.push_back(index);
      if (x.dihedral_crease || x.normals_split) e.crease_edges.push_back(index);
      if (x.normals_split && !x.dihedral_crease) ++counted_split;
    }
  }
  if (counted_non_manifold != non_manifold || counted_split != split) {
    why = "its counts disagree with its edges";
    return std::nullopt;
  }
  e.non_manifold_edge_count = counted_non_manifold;
  e.split_normal_edge_count = counted_split;
  return e;
}

std::optional<CachedMesh> MeshCache::load_mesh(const std::string& key, std::string* why) const {
  return load_cache_file(mesh_path(key), why, deserialize_mesh);
}

std::optional<models::EdgeClassification> MeshCache::load_edges(const std::string& key, std::string* why) const {
  return load_cache_file(edges_path(key), why, deserialize_edges);
}

void MeshCache::store_mesh(const std::string& key, const models::Mesh& mesh, bool normals_can_vanish) const {
  const profile::Scope timed(profile::Stage::mesh_cache);
  store(folder_, mesh_path(key), serialize_mesh(mesh, normals_can_vanish));
}

void MeshCache::store_edges(const std::string& key, const models::EdgeClassification& edges) const {
  const profile::Scope timed(profile::Stage::mesh_cache);
  store(folder_, edges_path(key), serialize_edges(edges));
}

}  // namespace gooch::runner
