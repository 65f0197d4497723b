#pragma once
// The triangle mesh every stage shares: positions, per-vertex normals,
// triangle indices, and bounds. Normals may be split (two vertices at one
// position with different normals) to carry creases; edge extraction welds by
// position to see through that.
//
// Also the clean-up every mesh passes before it is drawn: validation (clear
// errors naming the mesh and the element), zero-area triangles dropped,
// duplicate vertices welded, crease-aware normals, and the normalisation of
// imported meshes to a unit bounding box.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace gooch::models {

struct Bounds {
  glm::vec3 min{0.0f}, max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 size() const { return max - min; }
  float radius() const { return 0.5f * glm::length(max - min); }  // of the bounding sphere around the box
};

struct Mesh {
  std::string name;                 // for messages: a file path or a procedural name
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // one per position, unit length
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
  // Maps `positions` back to the source's own coordinates (identity unless
  // normalize_to_unit_box moved and scaled the mesh), so the original scale
  // stays available.
  glm::dmat4 source_transform{1.0};
  // What the import found that a user should know before trusting a render
  // (models/mesh_sanity.h: inward winding, doubled faces, ...); reports show
  // them beside the case's result.
  std::vector<std::string> warnings;
  // Closed and consistently wound outward (models/mesh_sanity.h:
  // orientation_known() and not wound_inward()), so no back face can be seen
  // from outside: the surface passes may cull them (render/surface_pass.h).
  // Set by import_mesh and make_procedural; false (nothing culled) wherever
  // it was not established, or the mesh changed after.
  bool closed_outward = false;

  std::size_t triangle_count() const { return indices.size() / 3; }
  Bounds bounds() const;
  // Every field, once (the incremental check and the truth cache hash a mesh
  // through it: harness/core/fields.h).
  template <typename F>
  void visit(F&& f) const {
    f("name", name);
    f("positions", positions);
    f("normals", normals);
    f("indices", indices);
    f("source_transform", source_transform);
    f("warnings", warnings);
    f("closed_outward", closed_outward);
  }
};

// Throws gooch::Error(ExitCode::input) naming mesh.name and the offending
// element: no triangles, an index count not a multiple of 3, an index out of
// range (triangle and corner), a non-finite position or normal (vertex index),
// a coordinate beyond +-kMaxCoordinate, or a normal count different from the
// position count.
void validate_mesh(const Mesh& mesh);

// Positions are single precision, and the clean-up measures squared
// distances in it: past 1e18 a squared difference can overflow (3.4e38), so
// every triangle would measure zero area (what a file with coordinates near
// 1e38 used to be told). Larger coordinates are refused as what they are.
inline constexpr float kMaxCoordinate = 1e18f;

// The largest mesh an import accepts, counted after assimp's triangulation
// and vertex joining, before gooch copies it: 2^24 triangles and vertices.
// Measured on 2 cores: an 8.4M-triangle binary STL through `check --against
// truth` at 64x64 peaked at 5.7 GB and took 109 s (about 680 bytes a
// triangle), so the cap keeps one case near 11 GB, under half of a 24 GiB
// machine. A larger mesh is ExitCode::unsupported (exit 9).
inline constexpr std::size_t kMaxMeshTriangles = std::size_t(1) << 24;
inline constexpr std::size_t kMaxMeshVertices = std::size_t(1) << 24;

// Drops triangles whose area is zero or below `relative_area` times the
// squared bounding-box diagonal (a scale-free test, so a tiny model is not
// emptied). Returns how many were dropped. Unused vertices stay.
std::size_t drop_degenerate_triangles(Mesh& mesh, double relative_area = 1e-14);

struct WeldOptions {
  float tolerance = 1e-6f;           // positions closer than this (absolute units) are one
  bool keep_split_normals = true;    // weld only where normals also agree, so creases survive
  float normal_tolerance_degrees = 1.0f;
};

// Merges duplicate vertices (see WeldOptions), remaps the indices and drops
// vertices no triangle uses. Returns how many vertices were removed.
std::size_t weld_vertices(Mesh& mesh, const WeldOptions& options = {});

// For each vertex, the index of a representative vertex at the same position
// (within `tolerance`): the position-only weld edge extraction uses, without
// changing the mesh. Deterministic: the representative is the lowest index.
std::vector<std::uint32_t> position_classes(const std::vector<glm::vec3>& positions, float tolerance);

// Replaces the normals by area-weighted face normals averaged over the faces
// around each position whose normals lie within `crease_angle_degrees` of
// each other; vertices are split where that gives a corner more than one
// normal, so a cube gets flat faces and a sphere stays smooth.
void compute_crease_normals(Mesh& mesh, double crease_angle_degrees, float weld_tolerance = 1e-6f);

// Whether a normal interpolated across some triangle can vanish: true where a
// vertex normal is zero or non-finite, or where a triangle's three normals do
// not all lie well inside one half-space (the cone they span contains zero
// or nearly: opposed normals across a sliver). False guarantees that every
// normal interpolated inside a triangle is at least 1e-3 times its shortest
// corner normal long, and stays non-zero under any invertible normal matrix
// (the half-space maps to a half-space), so the surface passes can leave out
// their face-normal fallback (render plan: "normal fallback").
// Linear in the triangle count.
bool interpolated_normals_can_vanish(const Mesh& mesh);

// Moves the bounding-box centre to the origin and scales uniformly so the
// largest extent is 1; composes the inverse into source_transform. A mesh with
// zero extent is an input error.
void normalize_to_unit_box(Mesh& mesh);

}  // namespace gooch::models
