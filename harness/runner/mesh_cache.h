#pragma once
// The work of preparing an imported mesh, kept across runs: the imported,
// cleaned, welded and normalised Mesh (import_mesh), and its edge
// classification for each set of edge options (classify_edges). A 5.1M-
// triangle binary PLY took 8-24 s to import through assimp on this
// project's loaded 2-core VMs and 0.1-0.2 s to read from the cache; its
// edges take about as long to read (1-2.4 s) as to compute (0.3-2.1 s)
// there, both dominated by first touches of fresh memory (README, "Where
// the time goes"). So the cache's files are mapped, not read into memory
// (files.h, map_input_file), and the key streams the mesh file through the
// hash.
//
// With the mesh, whether its interpolated normals can vanish
// (models::interpolated_normals_can_vanish, which decides the renderer's
// face-normal fallback): about 45 ms of the main thread for a 5M-triangle
// mesh, every load, before it was kept here.
//
// Keys: XXH3 of the mesh file's bytes, the import options, and for edges
// the edge options, with kMeshCacheFormat (bump it whenever import_mesh,
// weld_vertices, compute_crease_normals or classify_edges changes what they
// produce: the key cannot see code). One file a key in the cache folder
// (out/mesh-cache), written through the atomic writer.
//
// A cache file is never trusted: it holds a magic, the format, its kind,
// the payload's size and the payload's XXH3; every count is checked against
// the bytes that are there and every index against what it indexes. A file
// that fails any check is reported (stderr), ignored and rebuilt. The two
// derived flags (closed_outward, normals_can_vanish) are taken as stored
// once they are 0 or 1: checking them is the work the cache saves, and they
// change what is drawn (culling, the face-normal fallback), never what
// memory is read.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "models/edge_extraction.h"
#include "models/mesh.h"
#include "models/mesh_import.h"

namespace gooch::runner {

// 2: Mesh::closed_outward; 3: normals_can_vanish; 4: per-face normals (STL) replaced by generated ones
inline constexpr std::uint32_t kMeshCacheFormat = 4;

// A mesh as the cache keeps it.
struct CachedMesh {
  models::Mesh mesh;
  bool normals_can_vanish = true;  // models::interpolated_normals_can_vanish(mesh)
};

class MeshCache {
 public:
  explicit MeshCache(std::filesystem::path folder) : folder_(std::move(folder)) {}
  const std::filesystem::path& folder() const { return folder_; }

  // The key of an import: "" when the file cannot be read (the import then
  // reports why).
  static std::string mesh_key(const std::filesystem::path& file, const models::ImportOptions& options);
  static std::string edges_key(const std::string& mesh_key, const models::EdgeOptions& options);

  std::filesystem::path mesh_path(const std::string& key) const { return folder_ / ("mesh-" + key + ".bin"); }
  std::filesystem::path edges_path(const std::string& key) const { return folder_ / ("edges-" + key + ".bin"); }

  // nullopt: absent, or corrupt (then `why` says what failed).
  std::optional<CachedMesh> load_mesh(const std::string& key, std::string* why = nullptr) const;
  std::optional<models::EdgeClassification> load_edges(const std::string& key, std::string* why = nullptr) const;
  // Throws gooch::Error(ExitCode::output) when the file cannot be written.
  void store_mesh(const std::string& key, const models::Mesh& mesh, bool normals_can_vanish) const;
  void store_edges(const std::string& key, const models::EdgeClassification& edges) const;

 private:
  std::filesystem::path folder_;
};

// The bytes of a cache file and back (the tests corrupt them).
std::string serialize_mesh(const models::Mesh& mesh, bool normals_can_vanish);
std::string serialize_edges(const models::EdgeClassification& edges);
// nullopt and `why` for anything that fails a check.
std::optional<CachedMesh> deserialize_mesh(std::string_view bytes, std::string& why);
std::optional<models::EdgeClassification> deserialize_edges(std::string_view bytes, std::string& why);

}  // namespace gooch::runner
