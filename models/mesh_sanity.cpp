#include "models/mesh_sanity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <sstream>

#include "models/mesh_adjacency.h"

namespace gooch::models {

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string count_text(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

bool MeshSanity::orientation_known() const {
  return closed() && inconsistent_edges == 0 && opposite_duplicates == 0 && same_duplicates == 0 &&
         box_volume > 0.0 && std::abs(signed_volume) > 1e-6 * box_volume;
}

MeshSanity check_mesh_sanity(const Mesh& mesh) {
  MeshSanity s;
  // Positions within a millionth of the model's size are one vertex, as for
  // edge extraction (a UV sphere's seam and poles differ by rounding only).
  const Bounds bounds = mesh.bounds();
  const glm::vec3 extent = bounds.max - bounds.min;
  const float tolerance = 1e-6f * std::max({extent.x, extent.y, extent.z, 1e-30f});
  const std::vector<std::uint32_t> cls = position_classes(mesh.positions, tolerance);
  // Faces over position classes; the edges and repeated faces are counted
  // with the linear bucketing of models/mesh_adjacency.h (two std::sorts of
  // 15M edge uses and 5M faces took 2.4-4.9 s of a 5.1M-triangle import).
  std::vector<std::array<std::uint32_t, 3>> faces;
  faces.reserve(mesh.triangle_count());
  const bool have_normals = mesh.normals.size() == mesh.positions.size();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::array<std::uint32_t, 3> corner{mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    const std::array<std::uint32_t, 3> c{cls[corner[0]], cls[corner[1]], cls[corner[2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    ++s.triangles;
    const glm::dvec3 p0(mesh.positions[c[0]]), p1(mesh.positions[c[1]]), p2(mesh.positions[c[2]]);
    s.signed_volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
    faces.push_back(c);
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
  const std::uint32_t classes = std::uint32_t(mesh.positions.size());
  {
    const HalfEdgeBuckets buckets = sort_half_edges(faces, classes);
    for_each_edge(buckets, [&](std::uint32_t a, std::uint32_t, std::span<const std::uint64_t> uses) {
      int direction = 0;  // +1 for each face running the edge from its lower vertex
      for (const std::uint64_t e : uses) {
        const std::uint32_t h = std::uint32_t(e);
        direction += faces[h / 3][h % 3] == a ? 1 : -1;
      }
      if (uses.size() == 1) ++s.boundary_edges;
      if (uses.size() > 2) ++s.non_manifold_edges;
      if (uses.size() == 2 && direction != 0) ++s.inconsistent_edges;
    });
  }
  // Repeated faces: bucketed by their lowest vertex (a counting sort), then
  // sorted by the other two inside each bucket (a handful of faces).
  struct FaceKey {
    std::uint32_t b, c;  // the two higher vertices, b < c
    bool odd;            // the face's corner order is an odd permutation of (a, b, c)
  };
  std::vector<std::uint32_t> begin(std::size_t(classes) + 1, 0);
  std::vector<FaceKey> keyed(faces.size());
  {
    std::vector<std::uint32_t> lowest(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f) {
      std::array<std::uint32_t, 3> v = faces[f];
      bool odd = false;
      // Sorting three values with swaps: each swap flips the parity.
      if (v[0] > v[1]) std::swap(v[0], v[1]), odd = !odd;
      if (v[1] > v[2]) std::swap(v[1], v[2]), odd = !odd;
      if (v[0] > v[1]) std::swap(v[0], v[1]), odd = !odd;
      lowest[f] = v[0];
      keyed[f] = {v[1], v[2], odd};
      ++begin[std::size_t(v[0]) + 1];
    }
    for (std::size_t v = 0; v < classes; ++v) begin[v + 1] += begin[v];
    std::vector<FaceKey> sorted(faces.size());
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::size_t f = 0; f < faces.size(); ++f) sorted[fill[lowest[f]]++] = keyed[f];
    keyed = std::move(sorted);
  }
  faces = {};
  const auto before = [](const FaceKey& x, const FaceKey& y) { return x.b != y.b ? x.b < y.b : x.c < y.c; };
  for (std::size_t v = 0; v < classes; ++v) {
    FaceKey* const lo = keyed.data() + begin[v];
    FaceKey* const hi = keyed.data() + begin[v + 1];
    if (hi - lo > 1) std::sort(lo, hi, before);
    for (FaceKey* i = lo; i < hi;) {
      FaceKey* j = i;
      std::size_t odd = 0;
      while (j < hi && j->b == i->b && j->c == i->c) odd += (j++)->odd ? 1 : 0;
      const std::size_t run = std::size_t(j - i), even = run - odd;
      const std::size_t pairs = std::min(even, odd);
      s.opposite_duplicates += pairs;
      // What is left after pairing has one winding; without a pair, one of
      // them is the original.
      const std::size_t rest = run - 2 * pairs;
      s.same_duplicates += pairs > 0 ? rest : (rest > 0 ? rest - 1 : 0);
      i = j;
    }
  }
  const glm::dvec3 size = glm::dvec3(bounds.max) - glm::dvec3(bounds.min);
  s.box_volume = size.x * size.y * size.z;
  return s;
}

WindingFix fix_winding(Mesh& mesh, const MeshSanity& sanity) {
  WindingFix fix;
  fix.asked = true;
  if (!sanity.orientation_known()) return fix;
  if (sanity.wound_inward()) {
    reverse_winding(mesh);
    fix.faces_reversed = true;
  }
  // After the faces are outward, the normals that pointed with the old
  // winding point against the new one, and the other way round.
  const std::size_t against =
      fix.faces_reversed ? sanity.corners - sanity.normals_against_winding : sanity.normals_against_winding;
  if (sanity.corners > 0 && 2 * against > sanity.corners) {
    reverse_normals(mesh);
    fix.normals_reversed = true;
  }
  return fix;
}

std::vector<std::string> sanity_warnings(const MeshSanity& s, const WindingFix& fix) {
  std::vector<std::string> w;
  const std::string volume = "signed volume " + number_text(s.box_volume > 0 ? s.signed_volume / s.box_volume : 0.0) +
                             " of its bounding box";
  if (fix.faces_reversed) {
    w.push_back("faces were wound inward (a closed mesh, " + volume + "): reversed, as fix_winding asks");
  } else if (s.wound_inward()) {
    w.push_back("faces are wound inward (a closed mesh, " + volume +
                "): normals made from the winding point inside, which swaps cool and warm, and the lines take "
                "back faces for front ones; fix_winding = true in the model table reverses them");
  }
  if (fix.normals_reversed) {
    w.push_back("the file's normals pointed against the outward winding at " +
                std::to_string(s.normals_against_winding) + " of " + std::to_string(s.corners) +
                " corners: negated, as fix_winding asks");
  } else if (s.normals_against() && !s.wound_inward()) {
    w.push_back("the file's normals point against the faces' winding at " + std::to_string(s.normals_against_winding) +
                " of " + std::to_string(s.corners) + " corners: shading and lines disagree about which side is out" +
                (s.orientation_known() ? std::string("; fix_winding = true makes the normals follow the winding")
                                       : std::string()));
  }
  if (s.opposite_duplicates > 0) {
    w.push_back(std::to_string(s.opposite_duplicates) + " of " + std::to_string(s.triangles) + " triangles " +
                (s.opposite_duplicates == 1 ? "has" : "have") +
                " a copy with the opposite winding (a surface stored two-sided): the copies z-fight, and every "
                "edge they share draws as a line");
  }
  if (s.same_duplicates > 0) {
    w.push_back(count_text(s.same_duplicates, "triangle repeats", "triangles repeat") +
                " another's corners with the same winding: the copies z-fight");
  }
  if (s.non_manifold_edges > 0) {
    w.push_back(count_text(s.non_manifold_edges, "edge has", "edges have") +
                " more than two faces (non-manifold): each draws as a crease line");
  }
  if (s.inconsistent_edges > 0) {
    w.push_back(count_text(s.inconsistent_edges, "edge joins", "edges join") +
                " two faces wound opposite ways: some faces face in and some out");
  }
  if (fix.asked && !s.orientation_known()) {
    std::string why;
    if (s.inconsistent_edges > 0 || s.opposite_duplicates > 0 || s.same_duplicates > 0) {
      why = "its faces do not agree on a winding";
    } else if (!s.closed()) {
      why = "the mesh is not closed (" + count_text(s.boundary_edges, "boundary edge", "boundary edges") + ", " +
            count_text(s.non_manifold_edges, "non-manifold edge", "non-manifold edges") + ")";
    } else {
      why = "it encloses no volume";
    }
    w.push_back("fix_winding: left as it is, since " + why + ": inside and outside are not defined");
  }
  return w;
}

void reverse_winding(Mesh& mesh) {
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
}

void reverse_normals(Mesh& mesh) {
  for (glm::vec3& n : mesh.normals) n = -n;
}

}  // namespace gooch::models
