#include "models/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "harness/core/error.h"

namespace gooch::models {

Bounds Mesh::bounds() const {
  if (positions.empty()) return {};
  Bounds b{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

namespace {

std::string vec_text(const glm::vec3& v) {
  std::ostringstream s;
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A uniform grid hash over positions: each point is compared only with the
// representatives in its own and the 26 neighbouring cells, so welding is
// linear in the vertex count. (Neither assimp's SpatialSort nor another Debian
// library offers this on our own Mesh without a copy into its types.)
// The cells live in one flat open-addressing table, each holding a chain of
// its representatives in insertion order through `next_`: the same cells,
// visited in the same order, as a map of per-cell vectors would give, without
// an allocation per cell (that map cost 8 us a vertex on a 2M-vertex mesh,
// measured).
class WeldGrid {
 public:
  WeldGrid(const std::vector<glm::vec3>& positions, float tolerance) : tolerance_(tolerance) {
    float extent = 0.0f;
    for (const glm::vec3& p : positions) extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    // Cells no smaller than 1e-7 of the model's extent keep the integer cell
    // coordinates far from overflow even at zero tolerance.
    cell_ = std::max(tolerance, 1e-7f * (1.0f + extent));
    std::size_t capacity = 16;
    while (capacity < 2 * positions.size()) capacity *= 2;  // at most half full
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    next_.assign(positions.size(), kNone);
  }

  // Calls visit(candidate) for every representative near p until it returns true.
  // A neighbouring cell is skipped when p lies farther than the tolerance
  // from the face they share: nothing in it can be near, so the result is
  // the same as visiting all 27, with one or two probes for most points.
  template <typename Visit>
  bool find(const glm::vec3& p, Visit&& visit) const {
    const std::array<std::int64_t, 3> c = cell(p);
    std::array<std::array<bool, 3>, 3> reach{};  // [axis][d + 1]
    const double margin = double(tolerance_) + 1e-6 * double(cell_);
    for (int a = 0; a < 3; ++a) {
      const double lo = double(c[std::size_t(a)]) * double(cell_), v = double(p[a]);
      reach[std::size_t(a)] = {v - lo <= margin, true, lo + double(cell_) - v <= margin};
    }
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      if (!reach[2][std::size_t(dz + 1)]) continue;
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        if (!reach[1][std::size_t(dy + 1)]) continue;
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          if (!reach[0][std::size_t(dx + 1)]) continue;
          const Slot& slot = slots_[probe(key({c[0] + dx, c[1] + dy, c[2] + dz}))];
          for (std::uint32_t candidate = slot.head; candidate != kNone; candidate = next_[candidate]) {
            if (visit(candidate)) return true;
          }
        }
      }
    }
    return false;
  }

  void insert(const glm::vec3& p, std::uint32_t index) {
    const std::uint64_t k = key(cell(p));
    Slot& slot = slots_[probe(k)];
    if (slot.head == kNone) {
      slot = {k, index, index};
    } else {
      next_[slot.tail] = index;
      slot.tail = index;
    }
  }
  bool near(const glm::vec3& a, const glm::vec3& b) const { return glm::distance(a, b) <= tolerance_; }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t head = kNone, tail = kNone;  // head == kNone: empty
  };

  // The slot holding `k`, or the empty one where it would go (linear probing).
  std::size_t probe(std::uint64_t k) const {
    std::uint64_t h = k + 0x9e3779b97f4a7c15ull;  // splitmix64's finaliser: keys of neighbouring cells spread
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
    for (std::size_t i = std::size_t(h) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i].head == kNone || slots_[i].key == k) return i;
    }
  }
  std::array<std::int64_t, 3> cell(const glm::vec3& p) const {
    return {std::int64_t(std::floor(double(p.x) / double(cell_))), std::int64_t(std::floor(double(p.y) / double(cell_))),
            std::int64_t(std::floor(double(p.z) / double(cell_)))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    // 21 bits a coordinate: cells repeat only beyond 2^21 cells, where a
    // collision merely costs a distance test.
    const auto bits = [](std::int64_t v) { return std::uint64_t(v) & ((std::uint64_t(1) << 21) - 1); };
    return bits(c[0]) | (bits(c[1]) << 21) | (bits(c[2]) << 42);
  }
  float tolerance_;
  float cell_;
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::vector<std::uint32_t> next_;  // the representative inserted after this one in its cell
};

glm::dvec3 face_cross(const Mesh& m, std::size_t t) {
  const glm::dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
      c(m.positions[m.indices[3 * t + 2]]);
  return glm::cross(b - a, c - a);  // length = twice the area
}

}  // namespace

void validate_mesh(const Mesh& mesh) {
  const std::string& name = mesh.name.empty() ? std::string("<unnamed mesh>") : mesh.name;
  if (mesh.indices.empty() || mesh.positions.empty()) {
    throw Error(ExitCode::input, name + ": empty mesh (" + std::to_string(mesh.positions.size()) + " vertices, " +
                                     std::to_string(mesh.indices.size() / 3) + " triangles); expected at least one triangle");
  }
  if (mesh.indices.size() % 3 != 0) {
    throw Error(ExitCode::input, name + ": " + std::to_string(mesh.indices.size()) +
                                     " triangle indices, expected a multiple of 3");
  }
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
    throw Error(ExitCode::input, name + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                                     std::to_string(mesh.positions.size()) + " vertices, expected one per vertex");
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    if (!finite(p)) {
      throw Error(ExitCode::input, name + ": vertex " + std::to_string(i) + " has a non-finite position " + vec_text(p));
    }
    if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > kMaxCoordinate) {
      throw Error(ExitCode::input, name + ": vertex " + std::to_string(i) + " at " + vec_text(p) +
                                       " has a coordinate beyond +-1e18: squared distances overflow single precision "
                                       "there (every triangle would measure zero area); rescale the model");
    }
  }
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    if (!finite(mesh.normals[i])) {
      throw Error(ExitCode::input, name + ": vertex " + std::to_string(i) + " has a non-finite normal " +
                                       vec_text(mesh.normals[i]));
    }
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      throw Error(ExitCode::input, name + ": triangle " + std::to_string(i / 3) + " corner " + std::to_string(i % 3) +
                                       " has vertex index " + std::to_string(mesh.indices[i]) + ", but the mesh has " +
                                       std::to_string(mesh.positions.size()) + " vertices");
    }
  }
}

std::size_t drop_degenerate_triangles(Mesh& mesh, double relative_area) {
  const Bounds b = mesh.bounds();
  const double diagonal = glm::length(glm::dvec3(b.max) - glm::dvec3(b.min));  // in double: no overflow
  const double min_twice_area = 2.0 * relative_area * diagonal * diagonal;
  std::vector<std::uint32_t> kept;
  kept.reserve(mesh.indices.size());
  std::size_t dropped = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double twice_area = glm::length(face_cross(mesh, t));
    if (!(twice_area > min_twice_area)) {
      ++dropped;
      continue;
    }
    kept.insert(kept.end(), mesh.indices.begin() + std::ptrdiff_t(3 * t), mesh.indices.begin() + std::ptrdiff_t(3 * t + 3));
  }
  mesh.indices = std::move(kept);
  return dropped;
}

std::vector<std::uint32_t> position_classes(const std::vector<glm::vec3>& positions, float tolerance) {
  WeldGrid grid(positions, tolerance);
  std::vector<std::uint32_t> classes(positions.size());
  for (std::uint32_t i = 0; i < positions.size(); ++i) {
    std::uint32_t found = i;
    grid.find(positions[i], [&](std::uint32_t c) {
      if (!grid.near(positions[c], positions[i])) return false;
      found = c;
      return true;
    });
    classes[i] = found;
    if (found == i) grid.insert(positions[i], i);
  }
  return classes;
}

std::size_t weld_vertices(Mesh& mesh, const WeldOptions& options) {
  const bool with_normals = options.keep_split_normals && mesh.normals.size() == mesh.positions.size();
  const float min_cos = std::cos(glm::radians(options.normal_tolerance_degrees));
  WeldGrid grid(mesh.positions, options.tolerance);
  std::vector<std::uint32_t> remap(mesh.positions.size());
  for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) {
    std::uint32_t found = i;
    grid.find(mesh.positions[i], [&](std::uint32_t c) {
      if (!grid.near(mesh.positions[c], mesh.positions[i])) return false;
      if (with_normals && glm::dot(mesh.normals[c], mesh.normals[i]) < min_cos) return false;
      found = c;
      return true;
    });
    remap[i] = found;
    if (found == i) grid.insert(mesh.positions[i], i);
  }
  // Compact: keep representatives that a triangle uses, in first-use order.
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> compact(mesh.positions.size(), unused);
  std::vector<glm::vec3> positions, normals;
  for (std::uint32_t& index : mesh.indices) {
    const std::uint32_t rep = remap[index];
    if (compact[rep] == unused) {
      compact[rep] = std::uint32_t(positions.size());
      positions.push_back(mesh.positions[rep]);
      if (!mesh.normals.empty()) normals.push_back(mesh.normals[rep]);
    }
    index = compact[rep];
  }
  const std::size_t removed = mesh.positions.size() - positions.size();
  mesh.positions = std::move(positions);
  mesh.normals = std::move(normals);
  return removed;
}

bool interpolated_normals_can_vanish(const Mesh& mesh) {
  // A weighted sum w0*n0 + w1*n1 + w2*n2 (w >= 0, sum 1) of unit normals all
  // within a half-space {x : dot(c, x) >= m} has dot(c, sum) >= m, so its
  // length is at least m; c is the normals' mean direction.
  constexpr double kMargin = 1e-3;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    std::array<glm::dvec3, 3> n;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.indices[t + std::size_t(k)];
      if (i >= mesh.normals.size()) return true;
      const glm::dvec3 v(mesh.normals[i]);
      const double len = glm::length(v);
      if (!std::isfinite(len) || len < 1e-12) return true;
      n[std::size_t(k)] = v / len;
    }
    const glm::dvec3 sum = n[0] + n[1] + n[2];
    const double len = glm::length(sum);
    if (!(len > 1e-12)) return true;
    const glm::dvec3 c = sum / len;
    for (const glm::dvec3& v : n) {
      if (!(glm::dot(c, v) >= kMargin)) return true;
    }
  }
  return false;
}

void compute_crease_normals(Mesh& mesh, double crease_angle_degrees, float weld_tolerance) {
  const std::vector<std::uint32_t> classes = position_classes(mesh.positions, weld_tolerance);
  const std::size_t faces = mesh.triangle_count();
  std::vector<glm::dvec3> weighted(faces), unit(faces);
  for (std::size_t t = 0; t < faces; ++t) {
    weighted[t] = face_cross(mesh, t);
    const double len = glm::length(weighted[t]);
    unit[t] = len > 0.0 ? weighted[t] / len : glm::dvec3(0.0);
  }
  // Corners grouped by position class.
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> corners_at;
  for (std::uint32_t c = 0; c < mesh.indices.size(); ++c) corners_at[classes[mesh.indices[c]]].push_back(c);

  const double min_cos = std::cos(glm::radians(crease_angle_degrees));
  std::vector<glm::vec3> positions, normals;
  std::vector<std::uint32_t> indices(mesh.indices.size());
  // Iterate classes in corner order so the output is deterministic.
  std::vector<bool> done(mesh.positions.size(), false);
  for (std::uint32_t first = 0; first < mesh.indices.size(); ++first) {
    const std::uint32_t cls = classes[mesh.indices[first]];
    if (done[cls]) continue;
    done[cls] = true;
    const std::vector<std::uint32_t>& corners = corners_at[cls];
    const std::size_t start = positions.size();
    for (std::uint32_t c : corners) {
      const glm::dvec3& own = unit[c / 3];
      glm::dvec3 sum(0.0);
      for (std::uint32_t other : corners) {
        // A degenerate face (zero normal) takes the plain average of its neighbours.
        if (own == glm::dvec3(0.0) || glm::dot(own, unit[other / 3]) >= min_cos) sum += weighted[other / 3];
      }
      const double len = glm::length(sum);
      const glm::vec3 n = len > 0.0 ? glm::vec3(sum / len) : glm::vec3(own == glm::dvec3(0.0) ? glm::dvec3(0, 0, 1) : own);
      std::uint32_t vertex = std::uint32_t(positions.size());
      for (std::size_t v = start; v < positions.size(); ++v) {
        if (glm::dot(normals[v], n) > 1.0f - 1e-6f) {
          vertex = std::uint32_t(v);
          break;
        }
      }
      if (vertex == positions.size()) {
        positions.push_back(mesh.positions[mesh.indices[c]]);
        normals.push_back(n);
      }
      indices[c] = vertex;
    }
  }
  mesh.positions = std::move(positions);
  mesh.normals = std::move(normals);
  mesh.indices = std::move(indices);
}

void normalize_to_unit_box(Mesh& mesh) {
  const Bounds b = mesh.bounds();
  const glm::vec3 size = b.size();
  const float extent = std::max({size.x, size.y, size.z});
  if (!(extent > 0.0f) || !std::isfinite(extent)) {
    throw Error(ExitCode::input, mesh.name + ": bounding box of extent " + std::to_string(extent) +
                                     " cannot be scaled to a unit box (all vertices coincide?)");
  }
  const glm::vec3 center = b.center();
  const float scale = 1.0f / extent;
  for (glm::vec3& p : mesh.positions) p = (p - center) * scale;
  mesh.source_transform = mesh.source_transform * glm::translate(glm::dmat4(1.0), glm::dvec3(center)) *
                          glm::scale(glm::dmat4(1.0), glm::dvec3(double(extent)));
}

}  // namespace gooch::models
