#pragma once
// The two building blocks of mesh preparation, each linear in the size of
// the mesh with a small constant, so a 5-million-triangle CAD mesh is
// prepared in a fraction of a second:
//
// - weld_by_position: which vertices are one point (within a tolerance).
//   Vertices are binned into cubic cells much larger than the tolerance, the
//   (cell, index) pairs radix-sorted, and each vertex compared only with the
//   lower-numbered vertices of its own cell and of the few neighbouring cells
//   it lies within the tolerance of (most vertices lie alone in the middle
//   of a cell and are never looked at again). It replaced a hash grid of one
//   std::vector per cell: 2.2 us a vertex against 0.06 us, CPU time on the
//   1.3M-triangle icosphere (655k vertices), measured with the old code kept
//   in tests/models/reference_mesh_prep.h.
//
// - sort_half_edges: which corners of which triangles make one edge. A counting
//   sort of the half-edges by their lower vertex (one bucket per vertex,
//   about six entries each) and a short sort by the upper vertex inside each
//   bucket: no hash map of 64-bit keys (std::unordered_map cost 0.4 us a
//   half-edge on the same mesh; classification as a whole fell from 3.0 s
//   to 0.15-0.22 s), and the same result on every run and platform.
//
// Hand-written because no Debian library does either on gooch's own arrays
// without copying them into its types (CGAL and OpenMesh build half-edge
// structures of their own from a copy of the mesh; assimp's SpatialSort
// answers radius queries one point at a time).

#include <array>
#include <cstdint>
#include <span>
#include <glm/glm.hpp>
#include <vector>

namespace gooch::models {

// For each vertex i, its representative: the lowest-numbered vertex j <= i
// that is a representative itself (its own representative) and lies within
// `tolerance` of i (glm::distance(p[j], p[i]) <= tolerance, in float), and,
// when `normals` is given, whose normal agrees with i's
// (dot(n[j], n[i]) >= min_normal_cos); i itself when there is none. Exact
// duplicates are always one class (tolerance 0 welds only those); a
// negative or non-finite tolerance welds nothing, and a vertex with a
// non-finite coordinate is its own class.
std::vector<std::uint32_t> weld_by_position(const std::vector<glm::vec3>& positions, float tolerance,
                                            const std::vector<glm::vec3>* normals = nullptr,
                                            float min_normal_cos = 1.0f);

// The half-edges of triangles (faces[f][k], k = 0..2; half-edge h = 3f+k
// runs from corner k to corner (k+1)%3), sorted into one bucket per lower
// vertex and, inside a bucket, by (upper vertex, h): a run of equal upper
// vertices is one edge, its half-edges in face order. Triangles with a
// repeated vertex must not be passed.
struct HalfEdgeBuckets {
  std::vector<std::uint32_t> begin;     // vertex v's bucket is entries[begin[v] .. begin[v+1])
  std::vector<std::uint64_t> entries;   // upper vertex << 32 | h
  std::size_t edge_count = 0;           // runs
};
HalfEdgeBuckets sort_half_edges(std::span<const std::array<std::uint32_t, 3>> faces, std::uint32_t vertex_count);

// Calls visit(lower, upper, half_edges) for every edge in order of (lower,
// upper) vertex; half_edges is the edge's run of entries (h = entry's low
// 32 bits), in face order.
template <typename Visit>
void for_each_edge(const HalfEdgeBuckets& buckets, Visit&& visit) {
  const std::size_t vertices = buckets.begin.empty() ? 0 : buckets.begin.size() - 1;
  for (std::size_t v = 0; v < vertices; ++v) {
    const std::uint64_t* r = buckets.entries.data() + buckets.begin[v];
    const std::uint64_t* const end = buckets.entries.data() + buckets.begin[v + 1];
    while (r < end) {
      const std::uint64_t* e = r + 1;
      while (e < end && (*e >> 32) == (*r >> 32)) ++e;
      visit(std::uint32_t(v), std::uint32_t(*r >> 32), std::span<const std::uint64_t>(r, e));
      r = e;
    }
  }
}

// The edges numbered in the order a loop over the faces meets them (ab, bc,
// ca of each face in turn), with each half-edge's edge: the numbering the
// icosphere's midpoints need.
struct EdgeGroups {
  std::vector<std::uint32_t> first;    // per edge: its first half-edge
  std::vector<std::uint32_t> edge_of;  // per half-edge: its edge
  std::size_t size() const { return first.size(); }
};
EdgeGroups group_edges_in_face_order(std::span<const std::array<std::uint32_t, 3>> faces, std::uint32_t vertex_count);

}  // namespace gooch::models
