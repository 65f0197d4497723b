// Mesh sanity (models/mesh_sanity.h): what each defect looks like, that the
// procedural models show none of them, and what fix_winding does and does
// not touch.
#include "models/mesh_sanity.h"

#include <gtest/gtest.h>

#include "models/procedural.h"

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

}  // namespace
}  // namespace gooch::models
