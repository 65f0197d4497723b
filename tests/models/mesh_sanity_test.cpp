// Mesh sanity (models/mesh_sanity.h): what each defect looks like, that the
// procedural models show none of them, and what fix_winding does and does
// not touch.
#include "models/mesh_sanity.h"

#include <gtest/gtest.h>

#include "models/procedural.h"
#include "tests/models/reference_mesh_prep.h"

namespace gooch::models {
namespace {

// The cube with 8 shared corners (positions only), wound outward.
Mesh shared_cube() {
  Mesh m = cube(1);
  weld_vertices(m, {1e-6f, false, 1.0f});
  m.normals.clear();
  return m;
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(MeshSanity, ProceduralModelsAreSoundClosedOnesOutward) {
  for (const ProceduralShape& shape : procedural_shapes()) {
    SCOPED_TRACE(std::string(shape.name));
    ProceduralParams p;
    p.level = 2;
    const Mesh m = make_procedural(shape.name, p);
    const MeshSanity s = check_mesh_sanity(m);
    EXPECT_EQ(s.non_manifold_edges, 0u);
    EXPECT_EQ(s.inconsistent_edges, 0u);
    EXPECT_EQ(s.opposite_duplicates + s.same_duplicates, 0u);
    EXPECT_EQ(s.normals_against_winding, 0u) << "of " << s.corners;
    EXPECT_GT(s.corners, 0u);
    const bool open = shape.name == "cylinder" || shape.name == "teapot";
    EXPECT_EQ(s.closed(), !open);
    EXPECT_EQ(s.orientation_known(), !open);
    EXPECT_FALSE(s.wound_inward());
    if (!open) {
      EXPECT_GT(s.signed_volume, 0.0);
    }
    EXPECT_TRUE(sanity_warnings(s, {}).empty());
  }
  // The volume is the enclosed one: the cube [-1, 1]^3 holds 8.
  EXPECT_NEAR(check_mesh_sanity(shared_cube()).signed_volume, 8.0, 1e-9);
}

TEST(MeshSanity, InwardWindingIsFoundAndFixedWhereUnambiguous) {
  Mesh m = shared_cube();
  reverse_winding(m);
  const MeshSanity s = check_mesh_sanity(m);
  EXPECT_TRUE(s.orientation_known());
  EXPECT_TRUE(s.wound_inward());
  EXPECT_NEAR(s.signed_volume, -8.0, 1e-9);
  const std::vector<std::string> before = sanity_warnings(s, {});
  ASSERT_EQ(before.size(), 1u);
  EXPECT_NE(before[0].find("faces are wound inward (a closed mesh, signed volume -1 of its bounding box)"),
            std::string::npos) << before[0];
  EXPECT_NE(before[0].find("fix_winding = true"), std::string::npos) << before[0];
  const WindingFix fix = fix_winding(m, s);
  EXPECT_TRUE(fix.faces_reversed);
  EXPECT_FALSE(fix.normals_reversed);  // no normals
  EXPECT_EQ(m.indices, shared_cube().indices);
  EXPECT_NE(sanity_warnings(s, fix)[0].find("reversed, as fix_winding asks"), std::string::npos);
  EXPECT_FALSE(check_mesh_sanity(m).wound_inward());
}

TEST(MeshSanity, NormalsAgainstTheWindingAreFoundAndFollowTheFix) {
  // Outward winding, inward normals: shading swaps cool and warm.
  Mesh m = cube(1);
  reverse_normals(m);
  MeshSanity s = check_mesh_sanity(m);
  EXPECT_FALSE(s.wound_inward());
  EXPECT_TRUE(s.normals_against());
  EXPECT_TRUE(has_warning(sanity_warnings(s, {}), "normals point against the faces' winding at 36 of 36 corners"));
  WindingFix fix = fix_winding(m, s);
  EXPECT_FALSE(fix.faces_reversed);
  EXPECT_TRUE(fix.normals_reversed);
  EXPECT_EQ(check_mesh_sanity(m).normals_against_winding, 0u);
  // Inside out entirely (faces and normals): both are turned.
  m = cube(1);
  reverse_winding(m);
  reverse_normals(m);
  s = check_mesh_sanity(m);
  EXPECT_TRUE(s.wound_inward());
  EXPECT_FALSE(s.normals_against());  // they agree with each other
  fix = fix_winding(m, s);
  EXPECT_TRUE(fix.faces_reversed && fix.normals_reversed);
  const Mesh reference = cube(1);
  EXPECT_EQ(m.indices, reference.indices);
  EXPECT_EQ(m.normals, reference.normals);
}

TEST(MeshSanity, DoubledFacesNonManifoldEdgesAndInconsistentWindingAreCountedAndNotFixed) {
  // Every triangle twice, the copy reversed (a surface stored two-sided).
  Mesh doubled = shared_cube();
  const std::size_t n = doubled.indices.size();
  for (std::size_t i = 0; i < n; i += 3) {
    doubled.indices.insert(doubled.indices.end(), {doubled.indices[i], doubled.indices[i + 2], doubled.indices[i + 1]});
  }
  MeshSanity s = check_mesh_sanity(doubled);
  EXPECT_EQ(s.triangles, 24u);
  EXPECT_EQ(s.opposite_duplicates, 12u);
  EXPECT_EQ(s.same_duplicates, 0u);
  EXPECT_EQ(s.non_manifold_edges, 18u);  // every edge of the cube: four faces each
  EXPECT_FALSE(s.orientation_known());
  const Mesh before = doubled;
  WindingFix fix = fix_winding(doubled, s);
  EXPECT_FALSE(fix.faces_reversed || fix.normals_reversed);
  EXPECT_EQ(doubled.indices, before.indices);
  const auto w = sanity_warnings(s, fix);
  EXPECT_TRUE(has_warning(w, "12 of 24 triangles have a copy with the opposite winding")) << w[0];
  EXPECT_TRUE(has_warning(w, "18 edges have more than two faces (non-manifold)"));
  EXPECT_TRUE(has_warning(w, "fix_winding: left as it is, since its faces do not agree on a winding"));

  // The same triangle twice with the same winding.
  Mesh repeated = shared_cube();
  repeated.indices.insert(repeated.indices.end(), repeated.indices.begin(), repeated.indices.begin() + 3);
  s = check_mesh_sanity(repeated);
  EXPECT_EQ(s.same_duplicates, 1u);
  EXPECT_EQ(s.opposite_duplicates, 0u);
  EXPECT_TRUE(has_warning(sanity_warnings(s, {}), "1 triangle repeats another's corners with the same winding"));

  // One face turned: its three edges join faces wound opposite ways.
  Mesh flipped = shared_cube();
  std::swap(flipped.indices[1], flipped.indices[2]);
  s = check_mesh_sanity(flipped);
  EXPECT_EQ(s.inconsistent_edges, 3u);
  EXPECT_TRUE(s.closed());
  EXPECT_FALSE(s.orientation_known());
  EXPECT_TRUE(has_warning(sanity_warnings(s, {}), "3 edges join two faces wound opposite ways"));

  // An open mesh says why fix_winding left it.
  Mesh open = shared_cube();
  open.indices.resize(open.indices.size() - 6);
  s = check_mesh_sanity(open);
  EXPECT_EQ(s.boundary_edges, 4u);
  WindingFix asked;
  asked.asked = true;
  EXPECT_TRUE(has_warning(sanity_warnings(s, asked), "fix_winding: left as it is, since the mesh is not closed (4 "
                                                     "boundary edges, 0 non-manifold edges)"));
  EXPECT_TRUE(sanity_warnings(s, {}).empty());  // open is not a defect by itself
}

TEST(MeshSanity, SplitNormalsAtOnePositionAreOneVertexForTopology) {
  // cube(1) has 24 corners (4 a face, split normals): still closed and manifold.
  const MeshSanity s = check_mesh_sanity(cube(1));
  EXPECT_TRUE(s.closed());
  EXPECT_EQ(s.boundary_edges, 0u);
}

void expect_same_sanity(const Mesh& m, const std::string& what) {
  const MeshSanity a = check_mesh_sanity(m), b = reference::check_mesh_sanity(m);
  EXPECT_EQ(a.triangles, b.triangles) << what;
  EXPECT_EQ(a.boundary_edges, b.boundary_edges) << what;
  EXPECT_EQ(a.non_manifold_edges, b.non_manifold_edges) << what;
  EXPECT_EQ(a.inconsistent_edges, b.inconsistent_edges) << what;
  EXPECT_EQ(a.opposite_duplicates, b.opposite_duplicates) << what;
  EXPECT_EQ(a.same_duplicates, b.same_duplicates) << what;
  EXPECT_EQ(a.signed_volume, b.signed_volume) << what;
  EXPECT_EQ(a.box_volume, b.box_volume) << what;
  EXPECT_EQ(a.normals_against_winding, b.normals_against_winding) << what;
  EXPECT_EQ(a.corners, b.corners) << what;
}

// The linear counting against the sorting it replaced (tests/models/reference_mesh_prep.h).
TEST(MeshSanity, CountsAsTheSortingCheckDid) {
  std::vector<std::pair<std::string, Mesh>> meshes{
      {"sphere", uv_sphere(24, 12)}, {"icosphere", icosphere(4)}, {"torus", torus(24, 12)}, {"cube", cube(3)},
      {"cylinder", open_cylinder(16, 3)}, {"part", flanged_shaft(24)}, {"teapot", teapot(6)}};
  // Damage of every kind the check counts: doubled faces both ways (three
  // copies of some), faces turned, a fin (non-manifold), holes.
  Mesh damaged = torus(20, 10);
  const std::size_t t = damaged.triangle_count();
  for (std::size_t f = 0; f < t; f += 7) {
    const std::uint32_t a = damaged.indices[3 * f], b = damaged.indices[3 * f + 1], c = damaged.indices[3 * f + 2];
    damaged.indices.insert(damaged.indices.end(), {a, c, b});
    if (f % 21 == 0) damaged.indices.insert(damaged.indices.end(), {b, c, a});
    if (f % 35 == 0) damaged.indices.insert(damaged.indices.end(), {a, b, c});
  }
  for (std::size_t f = 3; f < t; f += 11) std::swap(damaged.indices[3 * f + 1], damaged.indices[3 * f + 2]);
  damaged.indices.erase(damaged.indices.begin() + 30, damaged.indices.begin() + 60);
  damaged.positions.push_back(glm::vec3(3.0f, 0.0f, 0.0f));
  damaged.normals.push_back(glm::vec3(0.0f, 0.0f, 1.0f));
  damaged.indices.insert(damaged.indices.end(), {damaged.indices[0], damaged.indices[1],
                                                 std::uint32_t(damaged.positions.size() - 1)});
  {
    const MeshSanity d = check_mesh_sanity(damaged);
    EXPECT_GT(d.opposite_duplicates, 0u);
    EXPECT_GT(d.same_duplicates, 0u);
    EXPECT_GT(d.non_manifold_edges, 0u);
    EXPECT_GT(d.inconsistent_edges, 0u);
    EXPECT_GT(d.boundary_edges, 0u);
  }
  meshes.emplace_back("damaged", damaged);
  for (auto& [name, m] : meshes) {
    expect_same_sanity(m, name);
    Mesh inward = m;
    reverse_winding(inward);
    expect_same_sanity(inward, name + " reversed");
    Mesh unnormalled = m;
    unnormalled.normals.clear();
    expect_same_sanity(unnormalled, name + " without normals");
  }
}

}  // namespace
}  // namespace gooch::models
