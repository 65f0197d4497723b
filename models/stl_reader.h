#pragma once
// A reader for binary STL, the format CAD tools export first of all: an
// 80-byte header, a 32-bit triangle count, and a 50-byte record a triangle
// (a facet normal, three corners, a 16-bit attribute), little-endian.
//
// Why by hand (the charter prefers libraries): the format is a fixed-size
// record copy, and Debian 12's assimp 5.2 made it slow and large: one vertex
// and one normal per corner, then aiProcess_JoinIdenticalVertices over
// them (measured against this reader in docs/mesh-import.md). Debian's libadmesh reads
// only from a path through stdio (not the checked bytes of
// harness/core/files.h) into its own facet structures, a second copy of the
// mesh. The facet normals are not read: an STL's normals carry no smoothing
// (models/mesh_import.h, NormalsPolicy), so import_mesh generates them.
// Corners are joined where their positions are equal bit for bit (the
// clean-up after it welds equal values, -0 with 0, as it did after assimp),
// so the mesh import_mesh makes from it is the one it made from assimp's,
// vertex for vertex (tests/models/stl_reader_test.cpp).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "models/mesh.h"

namespace gooch::models {

// The triangles of a binary STL: positions in the order their corners first
// appear, three indices a triangle in file order, no normals. std::nullopt
// when `bytes` is not a binary STL: its size is not 84 + 50 * the count it
// declares (assimp's own test; an ASCII STL, or a truncated or padded
// binary one, goes to assimp, which reads or refuses it as before). Throws
// gooch::Error(ExitCode::unsupported) naming `name` when the declared count
// is above `max_triangles` (before anything is allocated) or the distinct
// positions are more than `max_vertices`.
std::optional<Mesh> read_binary_stl(std::string_view bytes, const std::string& name, std::size_t max_triangles,
                                    std::size_t max_vertices);

}  // namespace gooch::models
