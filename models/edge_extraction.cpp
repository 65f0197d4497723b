// Edge classification after ITI section 3 (silhouettes, boundaries,
// creases); see edge_extraction.h for the rules and the default threshold.
#include "models/edge_extraction.h"

#include <algorithm>
#include <cmath>

#include <optional>

#include "harness/core/profile.h"
#include "models/mesh_adjacency.h"

namespace gooch::models {

EdgeClassification classify_edges(const Mesh& mesh, const EdgeOptions& options) {
  EdgeClassification out;
  std::optional<profile::Scope> timed(std::in_place, profile::Stage::weld_adjacency);
  std::vector<std::uint32_t> classes = position_classes(mesh.positions, options.weld_tolerance);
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
  classes = {};

  // Faces over welded vertices; zero-area ones have no orientation to compare.
  const std::size_t triangles = mesh.triangle_count();
  std::vector<std::uint32_t> source;  // the mesh's triangle of each face
  source.reserve(triangles);
  out.faces.reserve(triangles);
  std::vector<glm::dvec3> normals;  // for the dihedral test only (face_normal's arithmetic)
  normals.reserve(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::array<std::uint32_t, 3> f{welded[mesh.indices[3 * t]], welded[mesh.indices[3 * t + 1]],
                                         welded[mesh.indices[3 * t + 2]]};
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    const glm::dvec3 pa(out.positions[f[0]]), pb(out.positions[f[1]]), pc(out.positions[f[2]]);
    const glm::dvec3 cross = glm::cross(pb - pa, pc - pa);
    const double len = glm::length(cross);
    if (!(len > 0.0)) continue;
    out.faces.push_back(f);
    normals.push_back(cross / len);
    source.push_back(std::uint32_t(t));
  }
  welded = {};

  const HalfEdgeBuckets buckets = sort_half_edges(out.faces, std::uint32_t(out.positions.size()));
  timed.emplace(profile::Stage::edge_classification);
  const double crease_cos = std::cos(options.crease_angle_degrees * 3.14159265358979323846 / 180.0);
  const double split_cos = std::cos(options.split_normal_degrees * 3.14159265358979323846 / 180.0);
  const bool have_normals = mesh.normals.size() == mesh.positions.size();
  // The mesh's own vertex at the welded end `end` (lower or upper) of half-edge h.
  const auto original = [&](std::uint32_t h, std::uint32_t end) {
    const std::uint32_t k = h % 3, t = source[h / 3];
    const std::uint32_t at = out.faces[h / 3][k] == end ? k : (k + 1) % 3;
    return mesh.indices[3 * std::size_t(t) + at];
  };
  const auto differ = [&](std::uint32_t u, std::uint32_t v) {
    return u != v && double(glm::dot(mesh.normals[u], mesh.normals[v])) < split_cos;
  };
  out.edges.reserve(buckets.edge_count);
  out.manifold_edges.reserve(buckets.edge_count);
  for_each_edge(buckets, [&](std::uint32_t a, std::uint32_t b, std::span<const std::uint64_t> half_edges) {
    const std::uint32_t i = std::uint32_t(out.edges.size());
    Edge& e = out.edges.emplace_back();
    e.a = a;
    e.b = b;
    e.face_count = std::uint32_t(half_edges.size());
    const std::uint32_t h0 = std::uint32_t(half_edges[0]);
    e.faces[0] = h0 / 3;
    if (e.face_count == 1) {
      out.boundary_edges.push_back(i);
      return;
    }
    const std::uint32_t h1 = std::uint32_t(half_edges[1]);
    e.faces[1] = h1 / 3;
    if (e.face_count > 2) {
      ++out.non_manifold_edge_count;
      out.crease_edges.push_back(i);
      return;
    }
    out.manifold_edges.push_back(i);
    e.dihedral_crease = glm::dot(normals[e.faces[0]], normals[e.faces[1]]) < crease_cos;
    if (have_normals) {
      e.normals_split = differ(original(h0, a), original(h1, a)) && differ(original(h0, b), original(h1, b));
    }
    if (e.dihedral_crease || e.normals_split) out.crease_edges.push_back(i);
    if (e.normals_split && !e.dihedral_crease) ++out.split_normal_edge_count;
  });
  return out;
}

ViewPoint to_object_space(const ViewPoint& world, const glm::dmat4& model) {
  const glm::dmat4 inverse = glm::inverse(model);
  ViewPoint v = world;
  v.eye = glm::dvec3(inverse * glm::dvec4(world.eye, 1.0));
  v.direction = glm::dvec3(inverse * glm::dvec4(world.direction, 0.0));
  return v;
}

EdgeSegments extract_edges(const EdgeClassification& edges, const ViewPoint& view) {
  const profile::Scope timed(profile::Stage::silhouettes);
  // Facing once per face: front when the eye is on the side the normal points to.
  std::vector<bool> front(edges.faces.size());
  for (std::size_t f = 0; f < edges.faces.size(); ++f) {
    const glm::dvec3 n = face_normal(edges.positions, edges.faces[f]);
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

}  // namespace gooch::models
