#pragma once
// The mesh preparation gooch shipped before issue 14's speed work, kept as
// the oracle the fast code is tested against: a hash grid of std::vector
// cells for welding, a std::unordered_map of 64-bit edge keys for adjacency,
// a std::map of midpoints for the icosphere, and the per-view facing test
// over std::vector<bool>. Straightforward and slow; the tests compare the
// classified edges and the silhouettes of fixed views, edge for edge.
//
// One documented difference: where two representatives both lie within the
// tolerance of a vertex (clusters of points closer than the tolerance in
// chains, never in the meshes tested), this grid took the first one it met
// in its cell order, the fast weld takes the lowest-numbered one.

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/glm.hpp>
#include <map>
#include <unordered_map>
#include <vector>

#include "models/edge_extraction.h"
#include "models/mesh.h"
#include "models/mesh_sanity.h"

namespace gooch::models::reference {

class WeldGrid {
 public:
  WeldGrid(const std::vector<glm::vec3>& positions, float tolerance) : tolerance_(tolerance) {
    float extent = 0.0f;
    for (const glm::vec3& p : positions) extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    cell_ = std::max(tolerance, 1e-7f * (1.0f + extent));
  }
  template <typename Visit>
  bool find(const glm::vec3& p, Visit&& visit) const {
    const std::array<std::int64_t, 3> c = cell(p);
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (std::uint32_t candidate : it->second) {
            if (visit(candidate)) return true;
          }
        }
      }
    }
    return false;
  }
  void insert(const glm::vec3& p, std::uint32_t index) { cells_[key(cell(p))].push_back(index); }
  bool near(const glm::vec3& a, const glm::vec3& b) const { return glm::distance(a, b) <= tolerance_; }

 private:
  std::array<std::int64_t, 3> cell(const glm::vec3& p) const {
    return {std::int64_t(std::floor(double(p.x) / double(cell_))), std::int64_t(std::floor(double(p.y) / double(cell_))),
            std::int64_t(std::floor(double(p.z) / double(cell_)))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    const auto bits = [](std::int64_t v) { return std::uint64_t(v) & ((std::uint64_t(1) << 21) - 1); };
    return bits(c[0]) | (bits(c[1]) << 21) | (bits(c[2]) << 42);
  }
  float tolerance_;
  float cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

inline std::vector<std::uint32_t> position_classes(const std::vector<glm::vec3>& positions, float tolerance) {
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

inline std::size_t weld_vertices(Mesh& mesh, const WeldOptions& options = {}) {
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

inline glm::dvec3 face_cross(const Mesh& m, std::size_t t) {
  const glm::dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
      c(m.positions[m.indices[3 * t + 2]]);
  return glm::cross(b - a, c - a);
}

inline void compute_crease_normals(Mesh& mesh, double crease_angle_degrees, float weld_tolerance = 1e-6f) {
  const std::vector<std::uint32_t> classes = reference::position_classes(mesh.positions, weld_tolerance);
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

inline EdgeClassification classify_edges(const Mesh& mesh, const EdgeOptions& options = {}) {
  EdgeClassification out;
  const std::vector<std::uint32_t> classes = reference::position_classes(mesh.positions, options.weld_tolerance);
  // Welded vertex numbering: representatives in first-seen order.
  std::vector<std::uint32_t> welded(mesh.positions.size(), UINT32_MAX);
  for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) {
    const std::uint32_t rep = classes[i];
    if (welded[rep] == UINT32_MAX) {
      welded[rep] = std::uint32_t(out.positions.size());
      out.positions.push_back(mesh.positions[rep]);
    }
    welded[i] = welded[rep];
  }

  struct Occurrence {
    std::uint32_t face;
    std::uint32_t original_a, original_b;  // the mesh's vertices at the edge's a and b ends
  };
  std::vector<glm::dvec3> normals;  // unit, one a face
  std::unordered_map<std::uint64_t, std::uint32_t> edge_of;
  std::vector<std::array<Occurrence, 2>> occurrences;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::array<std::uint32_t, 3> original{mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    const std::array<std::uint32_t, 3> f{welded[original[0]], welded[original[1]], welded[original[2]]};
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    const glm::dvec3 pa(out.positions[f[0]]), pb(out.positions[f[1]]), pc(out.positions[f[2]]);
    const glm::dvec3 cross = glm::cross(pb - pa, pc - pa);
    const double len = glm::length(cross);
    if (!(len > 0.0)) continue;  // zero area: no orientation to compare
    const std::uint32_t face = std::uint32_t(out.faces.size());
    out.faces.push_back(f);
    normals.push_back(cross / len);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
      std::uint32_t oa = original[std::size_t(k)], ob = original[std::size_t((k + 1) % 3)];
      if (a > b) {
        std::swap(a, b);
        std::swap(oa, ob);
      }
      const std::uint64_t key = (std::uint64_t(a) << 32) | b;
      auto [it, inserted] = edge_of.emplace(key, std::uint32_t(out.edges.size()));
      if (inserted) {
        Edge e;
        e.a = a;
        e.b = b;
        out.edges.push_back(e);
        occurrences.emplace_back();
      }
      Edge& e = out.edges[it->second];
      if (e.face_count < 2) {
        e.faces[e.face_count] = face;
        occurrences[it->second][e.face_count] = {face, oa, ob};
      }
      ++e.face_count;
    }
  }

  const double crease_cos = std::cos(options.crease_angle_degrees * 3.14159265358979323846 / 180.0);
  const double split_cos = std::cos(options.split_normal_degrees * 3.14159265358979323846 / 180.0);
  const bool have_normals = mesh.normals.size() == mesh.positions.size();
  for (std::uint32_t i = 0; i < out.edges.size(); ++i) {
    Edge& e = out.edges[i];
    if (e.face_count == 1) {
      out.boundary_edges.push_back(i);
      continue;
    }
    if (e.face_count > 2) {
      ++out.non_manifold_edge_count;
      out.crease_edges.push_back(i);
      continue;
    }
    out.manifold_edges.push_back(i);
    const glm::dvec3& n0 = normals[e.faces[0]];
    const glm::dvec3& n1 = normals[e.faces[1]];
    e.dihedral_crease = glm::dot(n0, n1) < crease_cos;
    if (have_normals) {
      const Occurrence& o0 = occurrences[i][0];
      const Occurrence& o1 = occurrences[i][1];
      const auto differ = [&](std::uint32_t u, std::uint32_t v) {
        return u != v && double(glm::dot(mesh.normals[u], mesh.normals[v])) < split_cos;
      };
      e.normals_split = differ(o0.original_a, o1.original_a) && differ(o0.original_b, o1.original_b);
    }
    if (e.dihedral_crease || e.normals_split) out.crease_edges.push_back(i);
    if (e.normals_split && !e.dihedral_crease) ++out.split_normal_edge_count;
  }
  return out;
}

inline EdgeSegments extract_edges(const EdgeClassification& edges, const ViewPoint& view) {
  // Facing once per face: front when the eye is on the side the normal points to.
  std::vector<bool> front(edges.faces.size());
  for (std::size_t f = 0; f < edges.faces.size(); ++f) {
    const std::array<std::uint32_t, 3>& ft = edges.faces[f];
    const glm::dvec3 pa(edges.positions[ft[0]]), pb(edges.positions[ft[1]]), pc(edges.positions[ft[2]]);
    const glm::dvec3 cross = glm::cross(pb - pa, pc - pa);
    const glm::dvec3 n = cross / glm::length(cross);
    if (view.orthographic) {
      front[f] = glm::dot(n, -view.direction) > 0.0;
    } else {
      const std::array<std::uint32_t, 3>& t = edges.faces[f];
      const glm::dvec3 centroid =
          (glm::dvec3(edges.positions[t[0]]) + glm::dvec3(edges.positions[t[1]]) + glm::dvec3(edges.positions[t[2]])) / 3.0;
      front[f] = glm::dot(n, view.eye - centroid) > 0.0;
    }
  }
  EdgeSegments out;
  const auto segment = [&](const Edge& e) { return Segment{edges.positions[e.a], edges.positions[e.b]}; };
  for (std::uint32_t i : edges.boundary_edges) out.boundaries.push_back(segment(edges.edges[i]));
  for (std::uint32_t i : edges.manifold_edges) {
    const Edge& e = edges.edges[i];
    if (front[e.faces[0]] != front[e.faces[1]]) out.silhouettes.push_back(segment(e));
  }
  for (std::uint32_t i : edges.crease_edges) {
    const Edge& e = edges.edges[i];
    const bool silhouette = e.face_count == 2 && front[e.faces[0]] != front[e.faces[1]];
    if (silhouette || !(front[e.faces[0]] || front[e.faces[1]])) continue;
    out.creases.push_back(segment(e));
  }
  return out;
}

// The icosphere's subdivision with a std::map of midpoints; its triangles
// pass the same winding rule as every procedural model.
inline Mesh icosphere(int subdivisions) {
  Mesh m;
  m.name = "icosphere";
  const auto vertex = [&](const glm::dvec3& p, const glm::dvec3& n) {
    m.positions.emplace_back(p);
    m.normals.emplace_back(glm::normalize(n));
    return std::uint32_t(m.positions.size() - 1);
  };
  const auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::dvec3 pa(m.positions[a]), pb(m.positions[b]), pc(m.positions[c]);
    const glm::dvec3 geometric = glm::cross(pb - pa, pc - pa);
    if (glm::dot(geometric, geometric) == 0.0) return;
    const glm::dvec3 shading = glm::dvec3(m.normals[a]) + glm::dvec3(m.normals[b]) + glm::dvec3(m.normals[c]);
    if (glm::dot(geometric, shading) < 0.0) std::swap(b, c);
    m.indices.insert(m.indices.end(), {a, b, c});
  };
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<glm::dvec3, 12> corners{{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}}};
  for (const glm::dvec3& c : corners) vertex(glm::normalize(c), c);
  std::vector<std::array<std::uint32_t, 3>> faces{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                  {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                  {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
      const auto key = std::minmax(i, j);
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      const glm::dvec3 p = glm::normalize(glm::dvec3(m.positions[i]) + glm::dvec3(m.positions[j]));
      return midpoints[key] = vertex(p, p);
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(faces.size() * 4);
    for (const auto& f : faces) {
      const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  for (const auto& f : faces) triangle(f[0], f[1], f[2]);
  return m;
}
// The sanity check before it counted edges and repeated faces with the
// linear bucketing (two std::sorts: 2.4-4.9 s of a 5.1M-triangle import).
inline MeshSanity check_mesh_sanity(const Mesh& mesh) {
  MeshSanity s;
  // Positions within a millionth of the model's size are one vertex, as for
  // edge extraction (a UV sphere's seam and poles differ by rounding only).
  const Bounds bounds = mesh.bounds();
  const glm::vec3 extent = bounds.max - bounds.min;
  const float tolerance = 1e-6f * std::max({extent.x, extent.y, extent.z, 1e-30f});
  // The reference weld, not the production one: the oracle shares no code with
  // what it checks.
  const std::vector<std::uint32_t> cls = reference::position_classes(mesh.positions, tolerance);
  struct EdgeUse {
    std::uint32_t a, b;  // a < b
    int direction;       // +1 when the face runs a -> b
  };
  struct FaceKey {
    std::array<std::uint32_t, 3> sorted;
    bool odd;  // the face's corner order is an odd permutation of `sorted`
  };
  std::vector<EdgeUse> edges;
  std::vector<FaceKey> faces;
  edges.reserve(mesh.indices.size());
  faces.reserve(mesh.triangle_count());
  const bool have_normals = mesh.normals.size() == mesh.positions.size();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::array<std::uint32_t, 3> corner{mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    const std::array<std::uint32_t, 3> c{cls[corner[0]], cls[corner[1]], cls[corner[2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    ++s.triangles;
    const glm::dvec3 p0(mesh.positions[c[0]]), p1(mesh.positions[c[1]]), p2(mesh.positions[c[2]]);
    s.signed_volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = c[std::size_t(k)], b = c[std::size_t((k + 1) % 3)];
      edges.push_back(a < b ? EdgeUse{a, b, 1} : EdgeUse{b, a, -1});
    }
    FaceKey key{c, false};
    // Sorting three values with swaps: each swap flips the parity.
    auto& v = key.sorted;
    if (v[0] > v[1]) std::swap(v[0], v[1]), key.odd = !key.odd;
    if (v[1] > v[2]) std::swap(v[1], v[2]), key.odd = !key.odd;
    if (v[0] > v[1]) std::swap(v[0], v[1]), key.odd = !key.odd;
    faces.push_back(key);
    if (have_normals) {
      const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
      if (glm::dot(face, face) > 0.0) {
        for (const std::uint32_t i : corner) {
          const glm::dvec3 n(mesh.normals[i]);
          if (glm::dot(n, n) == 0.0) continue;
          ++s.corners;
          if (glm::dot(n, face) < 0.0) ++s.normals_against_winding;
        }
      }
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const EdgeUse& x, const EdgeUse& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int direction = 0;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) direction += edges[j++].direction;
    const std::size_t uses = j - i;
    if (uses == 1) ++s.boundary_edges;
    if (uses > 2) ++s.non_manifold_edges;
    if (uses == 2 && direction != 0) ++s.inconsistent_edges;
    i = j;
  }
  std::sort(faces.begin(), faces.end(), [](const FaceKey& x, const FaceKey& y) { return x.sorted < y.sorted; });
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i, odd = 0;
    while (j < faces.size() && faces[j].sorted == faces[i].sorted) odd += faces[j++].odd ? 1 : 0;
    const std::size_t even = (j - i) - odd;
    const std::size_t pairs = std::min(even, odd);
    s.opposite_duplicates += pairs;
    // What is left after pairing has one winding; without a pair, one of
    // them is the original.
    const std::size_t rest = (j - i) - 2 * pairs;
    s.same_duplicates += pairs > 0 ? rest : (rest > 0 ? rest - 1 : 0);
    i = j;
  }
  const glm::dvec3 size = glm::dvec3(bounds.max) - glm::dvec3(bounds.min);
  s.box_volume = size.x * size.y * size.z;
  return s;
}

}  // namespace gooch::models::reference
