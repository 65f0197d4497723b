#pragma once
// The edge lines of technical illustration (ITI section 3, after SIG98
// section 2): boundaries (an edge with one adjacent face), creases
// (discontinuities: a dihedral angle above a threshold, or normals split
// along the edge) and silhouettes (an edge between a front-facing and a
// back-facing face, found per view on the CPU).
//
// Adjacency is built once per mesh (models/mesh_adjacency.h: linear in the
// triangle count), over positions welded within a tolerance, so split normals (two vertices at one point) do not look like
// boundaries. An edge with more than two faces (non-manifold) is counted and
// drawn as a crease: it cannot be a silhouette or a boundary in the usual
// sense, and illustrators would draw it.
//
// Crease threshold: neither paper fixes one. The default, 40 degrees, keeps
// every edge of a 45-degree chamfer and of a cube (90) while a curved surface
// tessellated finer than 40 degrees a facet (the 16-segment coarsest level
// of our models has 22.5) shows no facet lines. It is a parameter.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "models/mesh.h"

namespace gooch::models {

struct EdgeOptions {
  double crease_angle_degrees = 40.0;  // dihedral angle (between face normals) above which an edge is a crease
  double split_normal_degrees = 1.0;   // vertex normals differing more than this across an edge split it
  float weld_tolerance = 1e-6f;        // absolute: positions this close are one vertex for adjacency
};

struct Edge {
  std::uint32_t a = 0, b = 0;              // welded vertex indices, a < b
  std::array<std::uint32_t, 2> faces{0, 0};  // the first two adjacent faces
  std::uint32_t face_count = 0;
  bool dihedral_crease = false;  // two faces meeting at more than the threshold
  bool normals_split = false;    // the faces' vertex normals differ at both ends
};

// View-independent: build once per mesh and keep it (this is the cache);
// silhouettes for each view come from extract_edges.
struct EdgeClassification {
  std::vector<glm::vec3> positions;                   // welded
  std::vector<std::array<std::uint32_t, 3>> faces;    // over welded vertices, zero-area faces left out
  // No face normals are kept: face_normal() derives them from positions and
  // faces when a view needs them. Stored, they were 24 bytes a face (123 MB
  // for 5.12M faces) of fresh memory filled on every load from the mesh
  // cache, and first touches of fresh memory were most of a big mesh's edge
  // time (README, "Where the time goes").
  std::vector<Edge> edges;                            // ordered by (a, b)
  std::vector<std::uint32_t> boundary_edges;          // indices into edges
  std::vector<std::uint32_t> crease_edges;            // dihedral, split-normal or non-manifold
  std::vector<std::uint32_t> manifold_edges;          // exactly two faces: silhouette candidates
  std::size_t non_manifold_edge_count = 0;            // more than two faces
  std::size_t split_normal_edge_count = 0;            // creases from split normals alone
};

EdgeClassification classify_edges(const Mesh& mesh, const EdgeOptions& options = {});

// The unit normal of face f, in double precision: the one arithmetic that
// classification, facing tests and the cache's checks share, so all of them
// see the same bits.
inline glm::dvec3 face_normal(const std::vector<glm::vec3>& positions, const std::array<std::uint32_t, 3>& f) {
  const glm::dvec3 pa(positions[f[0]]), pb(positions[f[1]]), pc(positions[f[2]]);
  const glm::dvec3 cross = glm::cross(pb - pa, pc - pa);
  return cross / glm::length(cross);
}

// Where the eye is, in the mesh's own (object) coordinates.
struct ViewPoint {
  bool orthographic = false;
  glm::dvec3 eye{0.0, 0.0, 5.0};          // perspective: the eye point
  glm::dvec3 direction{0.0, 0.0, -1.0};   // orthographic: the gaze (need not be unit)
};

// A world-space view brought into the space of a mesh drawn with `model`.
ViewPoint to_object_space(const ViewPoint& world, const glm::dmat4& model);

struct Segment {
  glm::vec3 a{0.0f}, b{0.0f};
};

struct EdgeSegments {
  std::vector<Segment> silhouettes, boundaries, creases;
  std::size_t total() const { return silhouettes.size() + boundaries.size() + creases.size(); }
};

// The lines of one view. A silhouette edge is never also listed as a crease;
// creases are kept where at least one adjacent face faces the eye (ITI draws
// creases of front faces; a crease with both faces turned away is hidden);
// boundaries are always kept (an open rim can be seen from either side).
// Hidden parts are left to the depth test of the line pass.
EdgeSegments extract_edges(const EdgeClassification& edges, const ViewPoint& view);

}  // namespace gooch::models
