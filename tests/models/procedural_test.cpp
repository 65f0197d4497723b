// Procedural models: valid, deterministic, consistently wound, closed where
// they should be, analytic normals where promised, and the factory's errors.
#include "models/procedural.h"

#include <gtest/gtest.h>

#include <functional>

#include "harness/core/error.h"
#include "models/edge_extraction.h"

namespace gooch::models {
namespace {

ProceduralParams level(int l) {
  ProceduralParams p;
  p.level = l;
  return p;
}

TEST(Procedural, EveryNamedModelIsValidDeterministicAndWoundOutward) {
  for (std::string_view name : procedural_names()) {
    SCOPED_TRACE(std::string(name));
    const Mesh a = make_procedural(name, level(1));
    const Mesh b = make_procedural(name, level(1));
    EXPECT_NO_THROW(validate_mesh(a));
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_GT(a.triangle_count(), 10u);
    // Counter-clockwise seen from the side the normals point to.
    for (std::size_t t = 0; t < a.triangle_count(); ++t) {
      const glm::vec3 p0 = a.positions[a.indices[3 * t]], p1 = a.positions[a.indices[3 * t + 1]],
                      p2 = a.positions[a.indices[3 * t + 2]];
      const glm::vec3 n = a.normals[a.indices[3 * t]] + a.normals[a.indices[3 * t + 1]] + a.normals[a.indices[3 * t + 2]];
      ASSERT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), n), 0.0f) << "triangle " << t;
    }
    for (const glm::vec3& n : a.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
  }
}

TEST(Procedural, TessellationLevelRefines) {
  for (std::string_view name : procedural_names()) {
    SCOPED_TRACE(std::string(name));
    EXPECT_GT(make_procedural(name, level(2)).triangle_count(), make_procedural(name, level(1)).triangle_count());
  }
}

TEST(Procedural, ClosedModelsHaveNoBoundaryAndAreManifold) {
  for (std::string_view name : {"sphere", "icosphere", "torus", "cube", "part"}) {
    SCOPED_TRACE(std::string(name));
    const EdgeClassification e = classify_edges(make_procedural(name, level(2)));
    EXPECT_EQ(e.boundary_edges.size(), 0u);
    EXPECT_EQ(e.non_manifold_edge_count, 0u);
  }
}

TEST(Procedural, IcosphereAndTorusNormalsAreAnalytic) {
  const Mesh s = icosphere(2);
  EXPECT_EQ(s.triangle_count(), 20u * 16u);
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(s.positions[i]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(s.normals[i], s.positions[i]), 0.0f, 1e-6f);
  }
  const double major = 1.0, minor = 0.3;
  const Mesh t = torus(24, 12, major, minor);
  for (std::size_t i = 0; i < t.positions.size(); ++i) {
    // The tube centre nearest to p, plus minor radius along the normal, is p.
    const glm::dvec3 p(t.positions[i]);
    const glm::dvec3 centre = glm::normalize(glm::dvec3(p.x, p.y, 0.0)) * major;
    EXPECT_NEAR(glm::distance(centre + glm::dvec3(t.normals[i]) * minor, p), 0.0, 1e-6);
  }
}

TEST(Procedural, PartHasHolesCreasesAndCurvedFaces) {
  const Mesh part = flanged_shaft(32);
  const EdgeClassification e = classify_edges(part);
  // Closed surface with four bolt holes and no handle otherwise: genus 4,
  // so V - E + F = 2 - 2*4 over the welded topology.
  const long euler = long(e.positions.size()) - long(e.edges.size()) + long(e.faces.size());
  EXPECT_EQ(euler, 2 - 2 * 4);
  // Creases: each bolt hole has two rims, and the shaft's six profile corners
  // plus its foot are circles; all of them are 32-gons.
  EXPECT_GE(e.crease_edges.size(), std::size_t(4 * 2 * 32 + 6 * 32));
  const Bounds b = part.bounds();
  EXPECT_NEAR(b.size().x, 3.0f, 1e-6f);
  EXPECT_NEAR(b.max.z, 1.55f, 1e-6f);
}

TEST(Procedural, TeapotNormalsPointOutOfTheBody) {
  const Mesh t = teapot(8);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < t.positions.size(); ++i) {
    const glm::vec3 p = t.positions[i];
    // The body's side, away from spout (+x), handle (-x) and the lid.
    if (p.z < 0.5f || p.z > 2.0f || std::abs(p.y) < 1.0f) continue;
    EXPECT_GT(glm::dot(t.normals[i], glm::normalize(glm::vec3(p.x, p.y, 0.0f))), 0.5f) << i;
    ++checked;
  }
  EXPECT_GT(checked, 20u);
}

TEST(Procedural, UnknownNameListsTheValidOnes) {
  try {
    make_procedural("dodecahedron", {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    const std::string what = e.what();
    EXPECT_NE(what.find("dodecahedron"), std::string::npos);
    for (std::string_view n : procedural_names()) EXPECT_NE(what.find(std::string(n)), std::string::npos) << n;
  }
  EXPECT_THROW(make_procedural("cube", level(0)), Error);
  EXPECT_THROW(flanged_shaft(12), Error);
}

// What the suite caps at parse time (max_level, the icosphere's 8) only
// `gooch bench --scale` passes, through the generator's own limit (9, 5.2M
// triangles; not built here: the bench's full sweep builds it). Within the
// cap it is make_procedural's mesh; every other check stays.
std::string error_of(const std::function<Mesh()>& make) {
  try {
    make();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    return e.what();
  }
  return "";
}

TEST(Procedural, PastTheSuiteLevelsOnlyTheGeneratorLimitsTheLevel) {
  const Mesh within = make_procedural_past_suite_levels("icosphere", level(3));
  const Mesh suite = make_procedural("icosphere", level(3));
  EXPECT_EQ(within.positions, suite.positions);
  EXPECT_EQ(within.indices, suite.indices);
  EXPECT_TRUE(within.closed_outward);
  EXPECT_EQ(find_procedural("icosphere")->max_level, 8);
  EXPECT_NE(error_of([] { return make_procedural("icosphere", level(9)); }).find("outside 1..8"), std::string::npos);
  EXPECT_NE(error_of([] { return make_procedural_past_suite_levels("icosphere", level(10)); }).find("0..9 (got 10)"),
            std::string::npos);
  EXPECT_NE(error_of([] { return make_procedural_past_suite_levels("icosphere", level(0)); }).find("outside 1..8"),
            std::string::npos);
  ProceduralParams crossing = level(65);  // past the torus's 64, and its tube crossing the axis
  crossing.torus_minor_radius = 2.0;
  EXPECT_NE(error_of([&] { return make_procedural_past_suite_levels("torus", crossing); }).find("minor_radius"),
            std::string::npos);
  EXPECT_NE(error_of([] { return make_procedural_past_suite_levels("dodecahedron", level(1)); }).find("valid names"),
            std::string::npos);
}

}  // namespace
}  // namespace gooch::models
