#pragma once
// Mesh files through assimp (binary PLY of triangles and binary STL through
// gooch's own readers, models/ply_reader.h and models/stl_reader.h): OBJ, PLY, STL and glTF/GLB (any other format
// assimp reads works too, but those four are the ones tested). The file's
// meshes are flattened into one, node transforms applied, then validated,
// cleaned (zero-area triangles dropped, duplicates welded), given
// crease-aware normals where the file carries no smoothing information (see
// NormalsPolicy), and normalised to a unit bounding box with the original
// placement kept in Mesh::source_transform.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "models/mesh.h"
#include "models/mesh_sanity.h"

namespace gooch::models {

// Which normals shade the mesh, and so which vertices are split (a split
// normal along an edge is drawn as a crease: models/edge_extraction.h).
//
// A file's normals are authored smoothing only where they are per vertex: a
// normal shared by the faces around a point says the surface is smooth
// there, two normals at one point say it is creased. Normals stored once per
// face say nothing of the kind, since every edge splits them: an STL holds
// exactly one normal per facet (every STL, whatever its facet normals say),
// and an OBJ with one `vn` per face or a PLY written from such a file gives
// every triangle's three corners the same normal. Taken as authored, every
// edge of such a mesh was a crease (a finely tessellated STL rendered black
// with edges on) and every face shaded flat. So `automatic` generates
// crease-aware normals (compute_crease_normals at crease_angle_degrees, over
// positions welded first) for an STL, for a file without normals, and for a
// file whose every triangle has three bit-identical corner normals, and
// keeps the file's per-vertex normals otherwise: one mesh gives the same
// normals, vertices and creases in every format.
enum class NormalsPolicy {
  automatic,  // the file's normals where they are per vertex; generated otherwise
  file,       // the file's normals whenever it has them (an STL's facets shade flat)
  generate,   // always generated from the geometry
};

// Why the mesh has the normals it has (ImportReport::normals).
enum class NormalsSource {
  file,           // the file's per-vertex normals
  file_asked,     // the file's normals, per face, kept because NormalsPolicy::file asked
  none_in_file,   // generated: the file has no normals (or not for every part)
  stl_facets,     // generated: an STL stores one normal per facet, no smoothing
  per_face,       // generated: every triangle's corners share one normal (per-face normals)
  asked,          // generated: NormalsPolicy::generate
};
// One line for reports: "generated (crease angle 40 degrees): an STL stores
// one normal per facet, which carries no smoothing".
std::string describe(NormalsSource source, double crease_angle_degrees);

struct ImportOptions {
  bool normalize = true;               // centre at the origin, largest extent 1
  // Normals are generated (NormalsPolicy), split where the dihedral angle
  // between faces exceeds this; the same default as edge extraction's creases
  // so that a shading discontinuity and a crease line coincide.
  double crease_angle_degrees = 40.0;
  NormalsPolicy normals = NormalsPolicy::automatic;
  float weld_tolerance = 0.0f;         // absolute, in the file's units; 0 welds exact duplicates only
  // Reverse faces wound inward, and normals pointing against the outward
  // winding, where that is unambiguous (a closed, consistently wound mesh:
  // models/mesh_sanity.h); the suite key `model = { file = ..., fix_winding = true }`.
  bool fix_winding = false;
  // The resource caps (models/mesh.h); lower ones serve tests and callers
  // with less memory. Above them: ExitCode::unsupported.
  std::size_t max_triangles = kMaxMeshTriangles;
  std::size_t max_vertices = kMaxMeshVertices;
  // Binary triangle PLYs are read by models/ply_reader.h and binary STLs by
  // models/stl_reader.h, not assimp (the same mesh, bit for bit, far
  // faster); true sends every file through assimp (the tests compare them).
  bool assimp_only = false;
};

struct ImportReport {
  bool read_by_assimp = true;  // false: models/ply_reader.h or models/stl_reader.h read it
  std::string reader = "assimp";  // or "gooch's binary PLY reader", "gooch's binary STL reader"
  std::size_t source_meshes = 0;
  // The mesh as the reader gave it, before the clean-up (an STL: three
  // vertices a triangle, less those assimp joined with equal normals).
  std::size_t triangles_read = 0, vertices_read = 0;
  std::size_t degenerate_triangles_dropped = 0;
  std::size_t vertices_welded = 0;
  bool normals_generated = false;
  NormalsSource normals = NormalsSource::file;
  MeshSanity sanity;  // before fix_winding
  WindingFix fix;
};

// Throws gooch::Error(ExitCode::unsupported) for a mesh above
// kMaxMeshTriangles or kMaxMeshVertices (a PLY whose header declares more
// faces than the triangle cap: from the header, before any face is read), and gooch::Error(ExitCode::input)
// naming the file: missing or
// unreadable, a format assimp does not know, a file assimp cannot parse
// (with assimp's reason), a PLY whose body does not hold what its header
// declares (ply_body_mismatch), no triangles, or invalid data (see
// validate_mesh). What check_mesh_sanity finds becomes Mesh::warnings.
Mesh import_mesh(const std::filesystem::path& file, const ImportOptions& options = {}, ImportReport* report = nullptr);

// A PLY file's body against its header, before any importer trusts the
// counts: an ASCII body must hold exactly the declared elements, property by
// property (list properties by their own lengths); a binary one at least the
// bytes they need. Returns what disagrees, naming the header's counts and
// where the body ends or runs on ("" when they agree, and for anything that
// does not begin with "ply"), or a header with no end_header line. Without
// it, assimp rendered a short ASCII body with face indices read as vertices,
// would allocate whatever a header claims, and crashed on a binary header
// that never ends.
std::string ply_body_mismatch(std::string_view bytes);
// The same; when the header holds only PLY header lines (anything else is
// refused naming the line), `canonical` receives the file with its header
// rewritten as checked (one space between words, comments dropped): what the
// importer is given, so that assimp's looser header parser sees nothing this
// one did not (it found "element" inside a comment and read past its buffer).
std::string ply_body_mismatch(std::string_view bytes, std::string* canonical);
// The same; `declared_faces` receives the header's count of `face` elements
// (0 when the header is refused before its elements are known), so that
// import_mesh applies the triangle cap before the body is read.
std::string ply_body_mismatch(std::string_view bytes, std::string* canonical, std::uint64_t* declared_faces);

}  // namespace gooch::models
