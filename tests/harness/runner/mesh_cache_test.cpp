// harness/runner/mesh_cache.h: imported meshes and their edges across runs,
// edge for edge what classify_edges gives, and never a corrupt file trusted.
#include "harness/runner/mesh_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <xxhash.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

#include "harness/runner/case_renderer.h"
#include "models/procedural.h"
#include "tests/support/slurp.h"

namespace gooch::runner {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

void expect_same_edges(const models::EdgeClassification& a, const models::EdgeClassification& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof a.positions[0]));
  EXPECT_EQ(a.faces, b.faces);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    const models::Edge &x = a.edges[i], &y = b.edges[i];
    ASSERT_TRUE(x.a == y.a && x.b == y.b && x.faces == y.faces && x.face_count == y.face_count &&
                x.dihedral_crease == y.dihedral_crease && x.normals_split == y.normals_split)
        << "edge " << i;
  }
  EXPECT_EQ(a.boundary_edges, b.boundary_edges);
  EXPECT_EQ(a.crease_edges, b.crease_edges);
  EXPECT_EQ(a.manifold_edges, b.manifold_edges);
  EXPECT_EQ(a.non_manifold_edge_count, b.non_manifold_edge_count);
  EXPECT_EQ(a.split_normal_edge_count, b.split_normal_edge_count);
}

void expect_same_mesh(const models::Mesh& a, const models::Mesh& b) {
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof a.positions[0]));
  ASSERT_EQ(a.normals.size(), b.normals.size());
  EXPECT_EQ(0, std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof a.normals[0]));
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.source_transform, b.source_transform);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.closed_outward, b.closed_outward);
}

// Overwrites the stored XXH3 so that only the semantic checks can refuse.
void reseal(std::string& bytes) {
  const std::uint64_t h = XXH3_64bits(bytes.data() + 24, bytes.size() - 24 - 8);
  std::memcpy(bytes.data() + bytes.size() - 8, &h, 8);
}

TEST(MeshCache, EdgesComeBackEdgeForEdgeOnEveryKindOfEdge) {
  // The part and the cube have creases, the open cylinder boundaries, the
  // teapot split normals, the icosphere only silhouette candidates.
  for (const char* name : {"part", "teapot", "cube", "cylinder", "icosphere"}) {
    SCOPED_TRACE(name);
    const models::Mesh mesh = models::make_procedural(name);
    const models::EdgeClassification edges = models::classify_edges(mesh);
    ASSERT_FALSE(edges.edges.empty());
    std::string why;
    const std::optional<models::EdgeClassification> back = deserialize_edges(serialize_edges(edges), why);
    ASSERT_TRUE(back) << why;
    expect_same_edges(edges, *back);
  }
  // So that every list is exercised.
  EXPECT_FALSE(models::classify_edges(models::make_procedural("cylinder")).boundary_edges.empty());
  EXPECT_FALSE(models::classify_edges(models::make_procedural("part")).crease_edges.empty());
}

TEST(MeshCache, MeshesComeBackWhole) {
  models::Mesh mesh = models::make_procedural("teapot");
  mesh.warnings = {"first warning", "second"};
  mesh.source_transform[3][0] = 2.5;
  std::string why;
  const std::optional<CachedMesh> back = deserialize_mesh(serialize_mesh(mesh, true), why);
  ASSERT_TRUE(back) << why;
  expect_same_mesh(mesh, back->mesh);
  EXPECT_TRUE(back->normals_can_vanish);
  // Both values of the closed-and-outward flag (the teapot is open) and of
  // the normals flag.
  const models::Mesh closed = models::make_procedural("part");
  ASSERT_TRUE(closed.closed_outward);
  const std::optional<CachedMesh> closed_back = deserialize_mesh(serialize_mesh(closed, false), why);
  ASSERT_TRUE(closed_back) << why;
  expect_same_mesh(closed, closed_back->mesh);
  EXPECT_FALSE(closed_back->normals_can_vanish);
}

TEST(MeshCache, EveryCorruptionIsDetected) {
  const models::Mesh mesh = models::make_procedural("part");
  const std::string good_edges = serialize_edges(models::classify_edges(mesh));
  const std::string good_mesh = serialize_mesh(mesh, false);
  const auto edges_why = [](std::string bytes) {
    std::string why;
    EXPECT_FALSE(deserialize_edges(bytes, why));
    return why;
  };
  const auto mesh_why = [](std::string bytes) {
    std::string why;
    EXPECT_FALSE(deserialize_mesh(bytes, why));
    return why;
  };
  std::string flipped = good_edges;
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_NE(edges_why(flipped).find("checksum mismatch"), std::string::npos);
  EXPECT_NE(edges_why(good_edges.substr(0, good_edges.size() - 100)).find("truncated"), std::string::npos);
  EXPECT_NE(edges_why(good_edges + "x").find("truncated or overlong"), std::string::npos);
  EXPECT_NE(edges_why("").find("not a gooch mesh cache file"), std::string::npos);
  EXPECT_NE(edges_why(good_mesh).find("another kind"), std::string::npos);
  std::string old_format = good_edges;
  old_format[8] ^= 0x7f;
  EXPECT_NE(edges_why(old_format).find("format"), std::string::npos);

  // Correct checksums over wrong contents: the semantic checks refuse them.
  // Edges: the first face's first index (after the positions array) made huge.
  std::string bad_face = good_edges;
  std::uint64_t positions = 0;
  std::memcpy(&positions, bad_face.data() + 24, 8);
  const std::size_t first_face = 24 + 8 + positions * 12 + 8;
  const std::uint32_t huge = 0xfffffff0u;
  std::memcpy(bad_face.data() + first_face, &huge, 4);
  reseal(bad_face);
  EXPECT_NE(edges_why(bad_face).find("face index out of range"), std::string::npos);
  // Mesh: an index out of range, caught by validate_mesh.
  std::string bad_index = good_mesh;
  std::uint64_t name = 0, count = 0;
  std::memcpy(&name, bad_index.data() + 24, 8);
  std::size_t at = 24 + 8 + name;
  std::memcpy(&count, bad_index.data() + at, 8);
  at += 8 + count * 12;  // positions
  std::memcpy(&count, bad_index.data() + at, 8);
  at += 8 + count * 12;  // normals
  std::memcpy(bad_index.data() + at + 8, &huge, 4);  // the first index
  reseal(bad_index);
  EXPECT_NE(mesh_why(bad_index).find("invalid mesh"), std::string::npos);
  // The two flags closing the payload (before the 8-byte checksum): any value
  // but 0 or 1 is refused.
  for (const auto& [from_end, expected] : {std::pair<std::size_t, const char*>{8 + 2, "no valid closed_outward flag"},
                                          std::pair<std::size_t, const char*>{8 + 1, "no valid normals_can_vanish flag"}}) {
    std::string bad_flag = good_mesh;
    ASSERT_EQ(bad_flag[bad_flag.size() - from_end], char(from_end == 8 + 2 ? 1 : 0));  // the part: closed, normals hold
    bad_flag[bad_flag.size() - from_end] = 2;
    reseal(bad_flag);
    EXPECT_NE(mesh_why(bad_flag).find(expected), std::string::npos) << expected;
  }
  // Every single-byte truncation of a small file fails cleanly.
  const std::string small = serialize_edges(models::classify_edges(models::make_procedural("cube")));
  for (std::size_t n = 0; n < small.size(); n += 7) {
    std::string why;
    EXPECT_FALSE(deserialize_edges(small.substr(0, n), why)) << n;
  }
}

class MeshCacheFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-mesh-cache-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // A small closed mesh as an OBJ (the cube of the procedural table).
    const models::Mesh cube = models::make_procedural("cube");
    std::ofstream obj(dir / "cube.obj");
    for (const glm::vec3& p : cube.positions) obj << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (std::size_t t = 0; t < cube.triangle_count(); ++t) {
      obj << "f " << cube.indices[3 * t] + 1 << " " << cube.indices[3 * t + 1] + 1 << " " << cube.indices[3 * t + 2] + 1
          << "\n";
    }
    model.file = dir / "cube.obj";
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  suite::ModelSpec model;
};

TEST_F(MeshCacheFiles, AHitGivesWhatTheImportGaveAndACorruptFileIsRebuilt) {
  const MeshCache cache(dir / "cache");
  const models::Mesh imported = load_case_mesh(model);  // no cache
  std::string key;
  const models::Mesh first = load_case_mesh(model, &cache, &key);  // a miss: imports and stores
  ASSERT_FALSE(key.empty());
  ASSERT_TRUE(fs::exists(cache.mesh_path(key)));
  expect_same_mesh(imported, first);
  std::optional<bool> normals_can_vanish;
  const models::Mesh second = load_case_mesh(model, &cache, &key, &normals_can_vanish);  // a hit
  expect_same_mesh(imported, second);
  // The cube's creased normals cannot vanish, and the hit says so without the test.
  ASSERT_TRUE(normals_can_vanish.has_value());
  EXPECT_EQ(*normals_can_vanish, models::interpolated_normals_can_vanish(imported));
  EXPECT_FALSE(*normals_can_vanish);
  // Without a cache nothing is said (the renderer computes it).
  std::optional<bool> unsaid;
  (void)load_case_mesh(model, nullptr, nullptr, &unsaid);
  EXPECT_FALSE(unsaid.has_value());

  const models::EdgeClassification computed = models::classify_edges(imported);
  expect_same_edges(computed, case_edges(imported, {}, &cache, key));  // miss
  const fs::path edges_file = cache.edges_path(MeshCache::edges_key(key, {}));
  ASSERT_TRUE(fs::exists(edges_file));
  expect_same_edges(computed, case_edges(imported, {}, &cache, key));  // hit

  // Corrupt both files: each is detected, ignored and written again whole.
  for (const fs::path& f : {cache.mesh_path(key), edges_file}) {
    std::string bytes = slurp(f);
    bytes[bytes.size() / 2] ^= 0x01;
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  }
  std::string why;
  EXPECT_FALSE(cache.load_mesh(key, &why));
  EXPECT_NE(why.find(cache.mesh_path(key).string() + ": checksum mismatch"), std::string::npos) << why;
  expect_same_mesh(imported, load_case_mesh(model, &cache, &key));
  expect_same_edges(computed, case_edges(imported, {}, &cache, key));
  EXPECT_TRUE(cache.load_mesh(key, &why)) << why;
  EXPECT_TRUE(cache.load_edges(MeshCache::edges_key(key, {}), &why)) << why;
}

TEST_F(MeshCacheFiles, KeysFollowTheBytesAndTheOptions) {
  models::ImportOptions o;
  const std::string key = MeshCache::mesh_key(model.file, o);
  ASSERT_FALSE(key.empty());
  EXPECT_EQ(key, MeshCache::mesh_key(model.file, o));
  models::ImportOptions fix = o;
  fix.fix_winding = true;
  EXPECT_NE(key, MeshCache::mesh_key(model.file, fix));
  models::EdgeOptions e;
  models::EdgeOptions sharper = e;
  sharper.crease_angle_degrees = 30.0;
  EXPECT_NE(MeshCache::edges_key(key, e), MeshCache::edges_key(key, sharper));
  std::ofstream(model.file, std::ios::app) << "# one more line\n";
  EXPECT_NE(key, MeshCache::mesh_key(model.file, o)) << "the key must see the file's bytes";
  EXPECT_EQ(MeshCache::mesh_key(dir / "missing.obj", o), "");
}

}  // namespace
}  // namespace gooch::runner
