#pragma once
// A reader for the PLY bodies that large scans and CAD exports are written
// as, in place of assimp for them: binary (either byte order), one
// vertex element of scalar properties (x, y, z, optionally nx, ny, nz; any
// others skipped) followed by one face element holding only a vertex_indices
// (or vertex_index) list, every face a triangle.
//
// Why by hand (the charter prefers libraries): with Debian 12's assimp 5.2
// the import stage of a 5.1M-triangle binary PLY took 11-55 s (three runs
// interleaved with the new code on a loaded 2-core VM; 8.4-24 s in issue
// 14's first measurement), where this reader and the same clean-up after it
// take 2.4-5.5 s, the read itself about 0.5 s (README, "CAD-sized meshes"). Debian 12's other PLY readers come with far larger
// libraries for one file shape (libopen3d-dev, with rply inside; CGAL's
// IO::read_PLY through iostreams); neither was measured. The header is parsed and checked before this is called
// (models/mesh_import.h, ply_body_mismatch); anything outside the shape above
// (ASCII bodies, polygons, tristrips, other elements, list properties on
// vertices, an index out of range) returns
// std::nullopt and goes to assimp as before, so no file is read differently
// from how it was, only faster (tests/models/ply_reader_test.cpp compares
// both, mesh for mesh).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "models/mesh.h"

namespace gooch::models {

struct PlyTriangles {
  Mesh mesh;             // positions, normals (empty unless the file has nx, ny, nz), indices as the file has them
  bool has_normals = false;
  std::size_t faces = 0;  // as declared (every one a triangle)
};

// `bytes` is a PLY whose header has passed ply_body_mismatch (a header of
// known lines and types, a body at least as long as a binary one needs).
// Returns the triangles as assimp would give them before its clean-up:
// vertices the file lists, in its order, unreferenced ones dropped; exact
// duplicates (equal position, normal bit for bit) joined to the first, as
// aiProcess_JoinIdenticalVertices does, only when more than `max_vertices`
// are used (the cap counts vertices after joining; the clean-up after the
// import welds them anyway); face and corner order kept. Returns
// std::nullopt when the file is not of the shape above, or its body is not
// what the header says (assimp then reads it and reports what it finds, as
// before). ASCII is left to assimp because its number parser
// (fast_atoreal_move, in single precision) is not correctly rounded: a
// correct parser would move some vertices by an ulp against what gooch read
// before. Throws gooch::Error(ExitCode::unsupported) when the declared face
// count is above `max_triangles`, before anything is allocated, with
// assimp's path's message.
std::optional<PlyTriangles> read_ply_triangles(std::string_view bytes, const std::string& name,
                                               std::size_t max_triangles, std::size_t max_vertices);

}  // namespace gooch::models
