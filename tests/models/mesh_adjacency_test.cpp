// The fast mesh preparation (models/mesh_adjacency.h and its users) against
// the implementation it replaced (reference_mesh_prep.h): the same welded
// vertices, the same edges in the same order with the same faces and
// classes, the same silhouettes, creases and boundaries for fixed views, and
// the same icosphere, on every procedural shape, on large ones, on triangle
// soups (every triangle its own three vertices, as an STL file holds them),
// and on soups jittered below the weld tolerance. GOOCH_REAL_MESHES may name
// a folder of real scanned and CAD meshes (.ply, .stl, .obj) to compare too.
#include "models/mesh_adjacency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <filesystem>
#include <random>

#include "models/edge_extraction.h"
#include "models/mesh_import.h"
#include "models/procedural.h"
#include "tests/models/reference_mesh_prep.h"

namespace gooch::models {
namespace {

// Edges are compared as sets: the old code numbered them in the order the
// faces met them, the new one by (lower, upper) welded vertex. Faces, welded
// vertices and face normals keep their order and must be identical.
using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

std::map<EdgeKey, Edge> edges_by_key(const EdgeClassification& c) {
  std::map<EdgeKey, Edge> out;
  for (const Edge& e : c.edges) out[{e.a, e.b}] = e;
  return out;
}

std::set<EdgeKey> keys_of(const EdgeClassification& c, const std::vector<std::uint32_t>& which) {
  std::set<EdgeKey> out;
  for (std::uint32_t i : which) out.insert({c.edges[i].a, c.edges[i].b});
  return out;
}

void expect_same_classification(const EdgeClassification& fast, const EdgeClassification& slow) {
  ASSERT_EQ(fast.positions.size(), slow.positions.size());
  EXPECT_TRUE(fast.positions == slow.positions);
  ASSERT_EQ(fast.faces.size(), slow.faces.size());
  EXPECT_TRUE(fast.faces == slow.faces);
  ASSERT_EQ(fast.edges.size(), slow.edges.size());
  const std::map<EdgeKey, Edge> f = edges_by_key(fast), s = edges_by_key(slow);
  ASSERT_EQ(f.size(), fast.edges.size()) << "an edge listed twice";
  std::size_t differing = 0;
  for (const auto& [key, a] : f) {
    const auto it = s.find(key);
    const bool same = it != s.end() && a.face_count == it->second.face_count && a.faces[0] == it->second.faces[0] &&
                      (a.face_count < 2 || a.faces[1] == it->second.faces[1]) &&
                      a.dihedral_crease == it->second.dihedral_crease && a.normals_split == it->second.normals_split;
    if (!same && differing++ < 5) ADD_FAILURE() << "edge " << key.first << "-" << key.second << " differs";
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(keys_of(fast, fast.boundary_edges), keys_of(slow, slow.boundary_edges));
  EXPECT_EQ(keys_of(fast, fast.crease_edges), keys_of(slow, slow.crease_edges));
  EXPECT_EQ(keys_of(fast, fast.manifold_edges), keys_of(slow, slow.manifold_edges));
  EXPECT_EQ(fast.boundary_edges.size(), slow.boundary_edges.size());
  EXPECT_EQ(fast.crease_edges.size(), slow.crease_edges.size());
  EXPECT_EQ(fast.manifold_edges.size(), slow.manifold_edges.size());
  EXPECT_EQ(fast.non_manifold_edge_count, slow.non_manifold_edge_count);
  EXPECT_EQ(fast.split_normal_edge_count, slow.split_normal_edge_count);
}

// Segments as a sorted list: the same lines, whatever their order.
std::vector<std::array<float, 6>> sorted(const std::vector<Segment>& segments) {
  std::vector<std::array<float, 6>> out;
  for (const Segment& s : segments) out.push_back({s.a.x, s.a.y, s.a.z, s.b.x, s.b.y, s.b.z});
  std::sort(out.begin(), out.end());
  return out;
}

bool same_segments(const std::vector<Segment>& a, const std::vector<Segment>& b) { return sorted(a) == sorted(b); }

// Views around a unit-sized model: perspective from several sides and
// distances, and orthographic along and off the axes.
std::vector<ViewPoint> fixed_views() {
  std::vector<ViewPoint> views;
  for (const glm::dvec3& eye : {glm::dvec3(2.0, 1.5, 4.0), glm::dvec3(-3.0, 0.2, -1.0), glm::dvec3(0.0, 0.0, 5.0),
                                glm::dvec3(0.3, -6.0, 0.7)}) {
    ViewPoint v;
    v.eye = eye;
    views.push_back(v);
  }
  for (const glm::dvec3& d : {glm::dvec3(0, 0, -1), glm::dvec3(-1, -1, -1), glm::dvec3(0.2, -1.0, 0.1)}) {
    ViewPoint v;
    v.orthographic = true;
    v.direction = d;
    views.push_back(v);
  }
  return views;
}

void expect_same_edges(const Mesh& mesh, const EdgeOptions& options = {}) {
  SCOPED_TRACE(mesh.name + ", " + std::to_string(mesh.triangle_count()) + " triangles");
  const EdgeClassification fast = classify_edges(mesh, options);
  const EdgeClassification slow = reference::classify_edges(mesh, options);
  expect_same_classification(fast, slow);
  for (const ViewPoint& view : fixed_views()) {
    const EdgeSegments f = extract_edges(fast, view), s = reference::extract_edges(slow, view);
    EXPECT_TRUE(same_segments(f.silhouettes, s.silhouettes)) << f.silhouettes.size() << " / " << s.silhouettes.size();
    EXPECT_TRUE(same_segments(f.creases, s.creases)) << f.creases.size() << " / " << s.creases.size();
    EXPECT_TRUE(same_segments(f.boundaries, s.boundaries)) << f.boundaries.size() << " / " << s.boundaries.size();
  }
}

// Every triangle with its own three vertices: what an STL file holds.
Mesh soup_of(const Mesh& m, float jitter = 0.0f, unsigned seed = 1) {
  Mesh s;
  s.name = m.name + " as a triangle soup";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> offset(-jitter, jitter);
  for (std::uint32_t index : m.indices) {
    glm::vec3 p = m.positions[index];
    if (jitter > 0.0f) p += glm::vec3(offset(rng), offset(rng), offset(rng));
    s.positions.push_back(p);
    s.normals.push_back(m.normals[index]);
    s.indices.push_back(std::uint32_t(s.indices.size()));
  }
  return s;
}

Mesh shape(const char* name, int level) {
  ProceduralParams p;
  p.level = level;
  return make_procedural(name, p);
}

TEST(MeshPreparationAgainstTheOldCode, EveryProceduralShapeAtSeveralLevels) {
  for (const ProceduralShape& s : procedural_shapes()) {
    for (int level : {1, 2, 5}) expect_same_edges(shape(std::string(s.name).c_str(), level));
  }
}

TEST(MeshPreparationAgainstTheOldCode, LargeMeshes) {
  // 1.3 M, 0.5 M and 0.26 M triangles: the old code needs seconds for each.
  expect_same_edges(shape("icosphere", 8));
  expect_same_edges(shape("sphere", 45));
  expect_same_edges(shape("teapot", 16));
  expect_same_edges(shape("part", 32));
}

TEST(MeshPreparationAgainstTheOldCode, CreaseAngleAndWeldTolerance) {
  EdgeOptions o;
  o.crease_angle_degrees = 10.0;
  o.weld_tolerance = 1e-4f;
  expect_same_edges(shape("teapot", 4), o);
  o.weld_tolerance = 0.0f;
  expect_same_edges(shape("part", 4), o);
}

TEST(MeshPreparationAgainstTheOldCode, TriangleSoupsAndJitterBelowTheTolerance) {
  for (const char* name : {"part", "teapot", "cube", "cylinder"}) {
    const Mesh m = shape(name, 3);
    expect_same_edges(soup_of(m));
    // Welded within 1e-6 (the default): jitter of at most 2e-7 a coordinate
    // keeps copies of one point within 3.5e-7 of each other.
    expect_same_edges(soup_of(m, 2e-7f));
  }
}

TEST(MeshPreparationAgainstTheOldCode, WeldingAndCreaseNormalsOfSoups) {
  for (const char* name : {"part", "teapot", "sphere"}) {
    SCOPED_TRACE(name);
    const Mesh m = shape(name, 3);
    for (float jitter : {0.0f, 2e-7f}) {
      Mesh fast = soup_of(m, jitter), slow = fast;
      const WeldOptions w{1e-6f, true, 1.0f};
      EXPECT_EQ(weld_vertices(fast, w), reference::weld_vertices(slow, w));
      EXPECT_TRUE(fast.positions == slow.positions);
      EXPECT_TRUE(fast.normals == slow.normals);
      EXPECT_TRUE(fast.indices == slow.indices);
      Mesh fast_n = soup_of(m, jitter), slow_n = fast_n;
      compute_crease_normals(fast_n, 40.0, 1e-6f);
      reference::compute_crease_normals(slow_n, 40.0, 1e-6f);
      EXPECT_TRUE(fast_n.positions == slow_n.positions);
      EXPECT_TRUE(fast_n.normals == slow_n.normals);
      EXPECT_TRUE(fast_n.indices == slow_n.indices);
      EXPECT_TRUE(position_classes(fast_n.positions, 1e-6f) == reference::position_classes(fast_n.positions, 1e-6f));
    }
  }
}

TEST(MeshPreparationAgainstTheOldCode, IcosphereIsTheSameMesh) {
  for (int level = 0; level <= 7; ++level) {
    SCOPED_TRACE(level);
    const Mesh fast = icosphere(level), slow = reference::icosphere(level);
    EXPECT_TRUE(fast.positions == slow.positions);
    EXPECT_TRUE(fast.normals == slow.normals);
    EXPECT_TRUE(fast.indices == slow.indices);
  }
}

// Real meshes: those in the tree (tests/models/meshes: only public-domain
// ones) always; point GOOCH_REAL_MESHES at a folder of others (scans and CAD
// parts whose licences keep them out of the tree: README, "CAD-sized
// meshes") to compare those too.
TEST(MeshPreparationAgainstTheOldCode, RealMeshesInTheTree) {
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(GOOCH_SOURCE_DIR) / "tests/models/meshes")) {
    if (entry.path().extension() != ".ply") continue;
    SCOPED_TRACE(entry.path().string());
    expect_same_edges(import_mesh(entry.path()));
    ++compared;
  }
  EXPECT_GT(compared, 0) << "no PLY in tests/models/meshes";
}

TEST(MeshPreparationAgainstTheOldCode, RealMeshesInGoochRealMeshes) {
  const char* dir = std::getenv("GOOCH_REAL_MESHES");
  if (!dir || !*dir) GTEST_SKIP() << "GOOCH_REAL_MESHES is not set: no real meshes to compare";
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".ply" && ext != ".stl" && ext != ".obj") continue;
    SCOPED_TRACE(entry.path().string());
    expect_same_edges(import_mesh(entry.path()));
    ++compared;
  }
  EXPECT_GT(compared, 0) << "no .ply, .stl or .obj file in " << dir;
}

TEST(WeldByPosition, NoFinitePositionAtAllIsEveryVertexItsOwnClass) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<glm::vec3> p{{nan, 0, 0}, {inf, inf, inf}, {nan, nan, nan}};
  EXPECT_EQ(weld_by_position(p, 1e-5f), (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(WeldByPosition, TakesTheLowestNumberedRepresentativeWithinTheTolerance) {
  // 0 and 2 are 1.5 apart (two representatives); 1 lies within 1 of both.
  const std::vector<glm::vec3> p{{0, 0, 0}, {0.75f, 0, 0}, {1.5f, 0, 0}, {1.5f, 0, 0}};
  EXPECT_EQ(weld_by_position(p, 1.0f), (std::vector<std::uint32_t>{0, 0, 2, 2}));
  EXPECT_EQ(weld_by_position(p, 0.0f), (std::vector<std::uint32_t>{0, 1, 2, 2}));
  EXPECT_EQ(weld_by_position(p, -1.0f), (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

TEST(WeldByPosition, FindsNeighboursAcrossCellFaces) {
  // Pairs 1e-6 apart straddling every cell boundary the grid could put
  // between them: all welded, whatever the cell size.
  std::vector<glm::vec3> p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 a(u(rng), u(rng), u(rng));
    p.push_back(a);
    p.push_back(a + glm::vec3(6e-7f, -5e-7f, 4e-7f));
  }
  const std::vector<std::uint32_t> c = weld_by_position(p, 1e-6f);
  for (std::uint32_t i = 0; i < p.size(); i += 2) {
    ASSERT_EQ(c[i], i);
    ASSERT_EQ(c[i + 1], i) << "vertex " << i + 1;
  }
}

TEST(WeldByPosition, NormalsKeepSplitVerticesApart) {
  const std::vector<glm::vec3> p{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const std::vector<glm::vec3> n{{0, 0, 1}, {1, 0, 0}, {0, 0, 1}};
  EXPECT_EQ(weld_by_position(p, 0.0f, &n, 0.99f), (std::vector<std::uint32_t>{0, 1, 0}));
}

TEST(WeldByPosition, NonFiniteVerticesAreTheirOwnClass) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec3> p{{nan, 0, 0}, {0, 0, 0}, {nan, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(weld_by_position(p, 1e-6f), (std::vector<std::uint32_t>{0, 1, 2, 1}));
}

// Two triangles sharing the edge 1-2: (0,1,2) and (2,1,3).
const std::vector<std::array<std::uint32_t, 3>> kTwoFaces{{0, 1, 2}, {2, 1, 3}};

TEST(GroupEdges, NumbersEdgesInTheOrderTheFacesMeetThem) {
  const EdgeGroups g = group_edges_in_face_order(kTwoFaces, 4);
  ASSERT_EQ(g.size(), 5u);
  EXPECT_EQ(g.first, (std::vector<std::uint32_t>{0, 1, 2, 4, 5}));
  EXPECT_EQ(g.edge_of, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 4}));  // half-edges 1 and 3 are edge 1-2
}

TEST(GroupEdges, VisitsEdgesByVertexWithTheirHalfEdgesInFaceOrder) {
  const HalfEdgeBuckets b = sort_half_edges(kTwoFaces, 4);
  EXPECT_EQ(b.edge_count, 5u);
  std::vector<std::pair<EdgeKey, std::vector<std::uint32_t>>> seen;
  for_each_edge(b, [&](std::uint32_t lo, std::uint32_t hi, std::span<const std::uint64_t> half_edges) {
    std::vector<std::uint32_t> h;
    for (std::uint64_t e : half_edges) h.push_back(std::uint32_t(e));
    seen.push_back({{lo, hi}, h});
  });
  const std::vector<std::pair<EdgeKey, std::vector<std::uint32_t>>> expected{
      {{0, 1}, {0}}, {{0, 2}, {2}}, {{1, 2}, {1, 3}}, {{1, 3}, {4}}, {{2, 3}, {5}}};
  EXPECT_EQ(seen, expected);
}

// Vertices but no faces (a mesh whose every face was dropped): the buckets are
// all empty and the edge list is empty. Under UBSan this is the input that
// found pointer arithmetic on the empty entries vector's null data().
TEST(GroupEdges, VerticesWithoutFacesHaveNoEdges) {
  const HalfEdgeBuckets b = sort_half_edges({}, 6);
  EXPECT_EQ(b.edge_count, 0u);
  EXPECT_TRUE(b.entries.empty());
  EXPECT_EQ(b.begin, std::vector<std::uint32_t>(7, 0));
  EXPECT_EQ(group_edges_in_face_order({}, 6).size(), 0u);
}

}  // namespace
}  // namespace gooch::models
