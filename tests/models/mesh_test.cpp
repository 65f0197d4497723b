// Mesh validation and clean-up: clear errors naming the mesh and element,
// zero-area triangles dropped, welding, crease normals, unit-box normalisation.
#include "models/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "harness/core/error.h"
#include "models/procedural.h"

namespace gooch::models {
namespace {

Mesh triangle_mesh() {
  Mesh m;
  m.name = "fixture.obj";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2};
  return m;
}

std::string error_of(const Mesh& m, ExitCode* code = nullptr) {
  try {
    validate_mesh(m);
  } catch (const Error& e) {
    if (code) *code = e.code();
    return e.what();
  }
  return "";
}

TEST(MeshValidation, AValidMeshPasses) { EXPECT_NO_THROW(validate_mesh(triangle_mesh())); }

TEST(MeshValidation, EmptyMeshIsAnInputErrorNamingTheFile) {
  Mesh m;
  m.name = "empty.ply";
  ExitCode code = ExitCode::ok;
  const std::string what = error_of(m, &code);
  EXPECT_EQ(code, ExitCode::input);
  EXPECT_NE(what.find("empty.ply"), std::string::npos) << what;
  EXPECT_NE(what.find("empty mesh"), std::string::npos) << what;
}

TEST(MeshValidation, NonFinitePositionNamesTheVertex) {
  Mesh m = triangle_mesh();
  m.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  ExitCode code = ExitCode::ok;
  const std::string what = error_of(m, &code);
  EXPECT_EQ(code, ExitCode::input);
  EXPECT_NE(what.find("fixture.obj: vertex 1"), std::string::npos) << what;
  m = triangle_mesh();
  m.normals[2].x = std::numeric_limits<float>::infinity();
  EXPECT_NE(error_of(m).find("vertex 2 has a non-finite normal"), std::string::npos);
}

TEST(MeshValidation, OutOfRangeIndexNamesTriangleAndCorner) {
  Mesh m = triangle_mesh();
  m.indices.insert(m.indices.end(), {0, 2, 7});
  const std::string what = error_of(m);
  EXPECT_NE(what.find("triangle 1 corner 2 has vertex index 7"), std::string::npos) << what;
  EXPECT_NE(what.find("3 vertices"), std::string::npos) << what;
}

TEST(MeshCleanup, ZeroAreaTrianglesAreDroppedAndCounted) {
  Mesh m = triangle_mesh();
  m.positions.push_back({2, 0, 0});  // on the line through vertices 0 and 1
  m.normals.push_back({0, 0, 1});
  m.indices.insert(m.indices.end(), {0, 1, 3, 1, 1, 2});  // collinear, and a repeated index
  EXPECT_EQ(drop_degenerate_triangles(m), 2u);
  EXPECT_EQ(m.triangle_count(), 1u);
}

TEST(MeshCleanup, WeldingKeepsSplitNormalsUnlessAskedNotTo) {
  Mesh c = cube(1);
  ASSERT_EQ(c.positions.size(), 24u);  // 6 faces x 4 corners
  Mesh kept = c;
  EXPECT_EQ(weld_vertices(kept), 0u);  // every duplicate position has a different normal
  Mesh merged = c;
  EXPECT_EQ(weld_vertices(merged, {1e-6f, false, 1.0f}), 16u);  // 8 corners remain
  EXPECT_EQ(merged.positions.size(), 8u);
  EXPECT_EQ(merged.triangle_count(), 12u);
}

TEST(MeshCleanup, WeldingUsesTheTolerance) {
  Mesh m = triangle_mesh();
  m.positions.push_back({1.0f + 1e-4f, 0, 0});
  m.normals.push_back({0, 0, 1});
  m.positions.push_back({0, 1, 0});
  m.normals.push_back({0, 0, 1});
  m.indices.insert(m.indices.end(), {0, 3, 4});
  Mesh tight = m, loose = m;
  EXPECT_EQ(weld_vertices(tight, {1e-6f, true, 1.0f}), 1u);  // only the exact duplicate of vertex 2
  EXPECT_EQ(weld_vertices(loose, {1e-3f, true, 1.0f}), 2u);
  EXPECT_EQ(loose.positions.size(), 3u);
}

TEST(MeshCleanup, PositionClassesOfASphereSeeThroughSeamAndPoles) {
  const Mesh s = uv_sphere(8, 4);
  const std::vector<std::uint32_t> classes = position_classes(s.positions, 1e-5f);
  std::size_t distinct = 0;
  for (std::uint32_t i = 0; i < classes.size(); ++i) distinct += classes[i] == i;
  EXPECT_EQ(distinct, 8u * 3u + 2u);  // three inner rings of 8 and two poles
}

TEST(MeshCleanup, CreaseNormalsSplitACubeAndKeepASphereSmooth) {
  Mesh c = cube(1);
  weld_vertices(c, {1e-6f, false, 1.0f});
  compute_crease_normals(c, 40.0);
  EXPECT_EQ(c.positions.size(), 24u);
  for (std::size_t t = 0; t < c.triangle_count(); ++t) {
    const glm::vec3 a = c.positions[c.indices[3 * t]], b = c.positions[c.indices[3 * t + 1]],
                    d = c.positions[c.indices[3 * t + 2]];
    const glm::vec3 face = glm::normalize(glm::cross(b - a, d - a));
    for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(c.normals[c.indices[3 * t + std::size_t(k)]], face), 0.9999f);
  }
  Mesh s = icosphere(3);
  const std::size_t before = s.positions.size();
  compute_crease_normals(s, 40.0);
  EXPECT_EQ(s.positions.size(), before);
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    EXPECT_GT(glm::dot(s.normals[i], glm::normalize(s.positions[i])), 0.99f);  // averaged faces approximate the sphere
  }
}

TEST(MeshCleanup, NormalisationGivesAUnitBoxAndKeepsTheOriginalScale) {
  Mesh m = cube(1);
  for (glm::vec3& p : m.positions) p = p * glm::vec3(5.0f, 2.0f, 1.0f) + glm::vec3(10.0f, 0.0f, -3.0f);
  const std::vector<glm::vec3> original = m.positions;
  normalize_to_unit_box(m);
  const Bounds b = m.bounds();
  EXPECT_NEAR(b.size().x, 1.0f, 1e-6f);  // the largest extent, 10
  EXPECT_NEAR(b.size().y, 0.4f, 1e-6f);
  EXPECT_NEAR(glm::length(b.center()), 0.0f, 1e-6f);
  for (std::size_t i = 0; i < original.size(); ++i) {
    const glm::dvec4 back = m.source_transform * glm::dvec4(glm::dvec3(m.positions[i]), 1.0);
    EXPECT_NEAR(back.x, original[i].x, 1e-5);
    EXPECT_NEAR(back.y, original[i].y, 1e-5);
    EXPECT_NEAR(back.z, original[i].z, 1e-5);
  }
  Mesh flat = triangle_mesh();
  for (glm::vec3& p : flat.positions) p = glm::vec3(1.0f);
  EXPECT_THROW(normalize_to_unit_box(flat), Error);
}

// The face-normal fallback is left out only where no interpolated normal can vanish.
TEST(InterpolatedNormals, SmoothAndCreasedProceduralModelsNeverVanish) {
  for (const char* name : {"sphere", "uv_sphere", "torus", "cube", "cylinder", "part", "teapot"}) {
    const Mesh m = make_procedural(name, {});
    EXPECT_FALSE(interpolated_normals_can_vanish(m)) << name;
  }
}

TEST(InterpolatedNormals, ZeroOrNonFiniteNormalsCanVanish) {
  Mesh zero = triangle_mesh();
  zero.normals[1] = {0, 0, 0};
  EXPECT_TRUE(interpolated_normals_can_vanish(zero));
  Mesh nan = triangle_mesh();
  nan.normals[2].x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(interpolated_normals_can_vanish(nan));
}

TEST(InterpolatedNormals, OpposedNormalsAcrossATriangleCanVanish) {
  // n0 = -n1: the midpoint of edge 0-1 interpolates to zero.
  Mesh opposed = triangle_mesh();
  opposed.normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}};
  EXPECT_TRUE(interpolated_normals_can_vanish(opposed));
  // Three normals 120 degrees apart in a plane: zero is their centroid.
  Mesh fan = triangle_mesh();
  fan.normals = {{1, 0, 0}, {-0.5f, 0.8660254f, 0}, {-0.5f, -0.8660254f, 0}};
  EXPECT_TRUE(interpolated_normals_can_vanish(fan));
  // 80 degrees apart, all within a half-space: never zero.
  Mesh spread = triangle_mesh();
  const float s = std::sin(0.698f), c = std::cos(0.698f);  // 40 degrees off the mean
  spread.normals = {{s, 0, c}, {-s, 0, c}, {0, s, c}};
  EXPECT_FALSE(interpolated_normals_can_vanish(spread));
}

}  // namespace
}  // namespace gooch::models
