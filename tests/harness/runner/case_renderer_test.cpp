// The render plan: only the passes a case needs, checked through the plan
// and through the objects the renderer actually made (not through timing).
#include <gtest/gtest.h>

#include "harness/runner/case_renderer.h"
#include "harness/suite/suite_file.h"
#include "tests/support/gl_test.h"

namespace gooch::runner {
namespace {

suite::CaseSpec make_case(const std::string& lighting_model, bool edges, int samples) {
  const std::string text = std::string("[[case]]\nname = \"c\"\nmodel = { procedural = \"cube\", tessellation = 1 }\n") +
                           "resolution = 48\nsamples = " + std::to_string(samples) + "\nlighting = { model = \"" +
                           lighting_model + "\" }\nedges = " + (edges ? "true" : "false") + "\n";
  return suite::parse_suite(text, "/tmp/plan/suite.toml").cases.at(0);
}

TEST(RenderPlan, OnlyThePassesACaseNeeds) {
  const RenderPlan plain = plan_case(make_case("lambert", false, 1));
  EXPECT_FALSE(plain.lines());
  EXPECT_FALSE(plain.edge_classification);
  EXPECT_FALSE(plain.silhouette_extraction);
  EXPECT_FALSE(plain.stripe_table);
  EXPECT_FALSE(plain.highlight_pass);
  EXPECT_EQ(plain.target.samples, 1);
  EXPECT_EQ(plain.describe().find("resolve multisample target"), std::string::npos) << plain.describe();

  const RenderPlan metal = plan_case(make_case("metal", true, 4));
  EXPECT_TRUE(metal.stripe_table);
  EXPECT_TRUE(metal.silhouettes && metal.creases && metal.boundaries);
  EXPECT_TRUE(metal.edge_classification);
  EXPECT_NE(metal.describe().find("resolve multisample target"), std::string::npos) << metal.describe();

  const RenderPlan two = plan_case(make_case("two_light", false, 2));
  EXPECT_TRUE(two.highlight_pass);  // highlights come from the second, blended pass
}

TEST(RenderPlan, FaceNormalFallbackOnlyWhereNormalsCanVanish) {
  const suite::CaseSpec c = make_case("gooch", false, 1);
  const RenderPlan unknown = plan_case(c);  // mesh not consulted: the safe variant
  EXPECT_TRUE(unknown.face_normal_fallback);
  EXPECT_NE(unknown.describe().find("face-normal fallback"), std::string::npos) << unknown.describe();
  const RenderPlan sound = plan_case(c, false);
  EXPECT_FALSE(sound.face_normal_fallback);
  EXPECT_NE(sound.describe().find("no normal fallback"), std::string::npos) << sound.describe();
}

class GlCaseRendererTest : public testing::GlTest {};

TEST_F(GlCaseRendererTest, ObjectCountsFollowThePlan) {
  GlCaseRenderer renderer(*context);
  const ImageF a = renderer.render(make_case("lambert", false, 1));
  EXPECT_EQ(a.width, 48);
  EXPECT_EQ(renderer.counts().line_passes_drawn, 0);
  EXPECT_EQ(renderer.counts().edge_classifications, 0);
  EXPECT_EQ(renderer.counts().stripe_tables_bound, 0);
  EXPECT_EQ(renderer.counts().multisample_targets_made, 0);
  EXPECT_EQ(renderer.counts().targets_made, 1);

  // The cube's creased normals cannot vanish: the renderer's plan knows it from the mesh.
  EXPECT_FALSE(renderer.plan(make_case("lambert", false, 1)).face_normal_fallback);

  renderer.render(make_case("lambert", false, 1));  // same spec: everything reused
  EXPECT_EQ(renderer.counts().meshes_loaded, 1);
  EXPECT_EQ(renderer.counts().meshes_uploaded, 1);
  EXPECT_EQ(renderer.counts().programs_built, 1);
  EXPECT_EQ(renderer.counts().targets_made, 1);

  renderer.render(make_case("metal", true, 4));
  EXPECT_EQ(renderer.counts().line_passes_drawn, 1);
  EXPECT_EQ(renderer.counts().edge_classifications, 1);
  EXPECT_EQ(renderer.counts().stripe_tables_bound, 1);
  EXPECT_EQ(renderer.counts().multisample_targets_made, 1);
  EXPECT_EQ(renderer.counts().meshes_loaded, 1);  // the cube again
  EXPECT_EQ(renderer.counts().programs_built, 2);
}

// The table's largest level of each procedural shape is not only accepted
// when the suite is read but renders: a mesh of about a million triangles at
// most, drawn, and visible against the background.
TEST_F(GlCaseRendererTest, TheLargestLevelOfEveryShapeRenders) {
  for (const models::ProceduralShape& shape : models::procedural_shapes()) {
    SCOPED_TRACE(std::string(shape.name));
    const std::string text = "[[case]]\nname = \"c\"\nmodel = { procedural = \"" + std::string(shape.name) +
                             "\", tessellation = " + std::to_string(shape.max_level) +
                             " }\nresolution = 16\nsamples = 1\nbackground = [1, 1, 1]\n"
                             "lighting = { model = \"lambert\", kd = [0, 0, 0], ka = 0 }\n";
    const suite::CaseSpec c = suite::parse_suite(text, "/tmp/levels/suite.toml").cases.at(0);
    GlCaseRenderer renderer(*context);
    const ImageF image = renderer.render(c);
    EXPECT_LE(renderer.mesh(c.model).triangle_count(), 1400000u);
    EXPECT_GT(renderer.mesh(c.model).triangle_count(), 10000u);
    int drawn = 0;  // black model on white
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) drawn += image.at(x, y, 0) < 0.5f ? 1 : 0;
    }
    EXPECT_GT(drawn, 16) << "the model covers " << drawn << " of 256 pixels";
  }
}

TEST_F(GlCaseRendererTest, SamplePositionsAreInsideThePixel) {
  GlCaseRenderer renderer(*context);
  for (int n : {1, 2, 4}) {
    const auto p = renderer.sample_positions(n);
    ASSERT_EQ(p.size(), size_t(n));
    for (const auto& s : p) {
      EXPECT_GE(s.x, 0.0);
      EXPECT_LT(s.x, 1.0);
      EXPECT_GE(s.y, 0.0);
      EXPECT_LT(s.y, 1.0);
    }
  }
}

}  // namespace
}  // namespace gooch::runner
