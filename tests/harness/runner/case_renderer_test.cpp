// The render plan: only the passes a case needs, checked through the plan
// and through what the renderer did in GL: the objects it made, and GL's own
// count of the primitives and samples it drew (GL_PRIMITIVES_GENERATED,
// GL_SAMPLES_PASSED), not through timing and not through the plan's flags.
#include <gtest/gtest.h>

#include "harness/runner/case_renderer.h"
#include "harness/core/error.h"
#include "harness/suite/suite_file.h"
#include "models/procedural.h"
#include "tests/support/gl_test.h"

namespace gooch::runner {
namespace {

suite::CaseSpec make_case(const std::string& lighting_model, const std::string& edges, int samples) {
  const std::string text = std::string("[[case]]\nname = \"c\"\nmodel = { procedural = \"cube\", tessellation = 1 }\n") +
                           "resolution = 48\nsamples = " + std::to_string(samples) + "\nlighting = { model = \"" +
                           lighting_model + "\" }\nedges = " + edges + "\n";
  return suite::parse_suite(text, "/tmp/plan/suite.toml").cases.at(0);
}
suite::CaseSpec make_case(const std::string& lighting_model, bool edges, int samples) {
  return make_case(lighting_model, std::string(edges ? "true" : "false"), samples);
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

// --explain says whether the surface passes cull back faces, and why not:
// a closed cube framed as suites frame it is culled; an open cylinder is not;
// nor is the cube framed so tightly (margin 0.5, down its diagonal) that
// its box crosses the near plane. (A mirroring transform, the third reason, no suite can write:
// `scale` is positive; surface_pass_test checks its reason.) No GL context:
// the plan needs only the mesh and the view.
TEST(RenderPlan, ExplainSaysWhetherBackFacesAreCulledAndWhyNot) {
  GlCaseRenderer renderer;
  const auto explained = [&](const std::string& model, const std::string& camera) {
    const std::string text = "[[case]]\nname = \"c\"\nmodel = { procedural = \"" + model +
                             "\", tessellation = 2 }\nresolution = 48\nlighting = { model = \"gooch\" }\n" + camera;
    return renderer.plan(suite::parse_suite(text, "/tmp/plan/suite.toml").cases.at(0)).describe();
  };
  const std::string cube = explained("cube", "");
  EXPECT_NE(cube.find("(back faces culled in the surface passes: the mesh is closed and wound outward"),
            std::string::npos)
      << cube;
  const std::string cylinder = explained("cylinder", "");
  EXPECT_NE(cylinder.find("(back faces drawn in the surface passes: the mesh is not closed and wound outward)"),
            std::string::npos)
      << cylinder;
  // Looking down the cube's diagonal, a corner reaches the whole radius R of
  // its farthest vertex towards the eye, past the near plane at 0.75 R
  // (1.5 times the framed radius, 0.5 R at margin 0.5).
  const std::string close = explained("cube", "camera = { margin = 0.5, view_direction = [-1, -1, -1] }\n");
  EXPECT_NE(close.find("(back faces drawn in the surface passes: its bounding box crosses the near plane)"),
            std::string::npos)
      << close;
  // The plan without the mesh does not guess.
  EXPECT_EQ(plan_case(make_case("gooch", false, 1)).describe().find("back faces"), std::string::npos);
}

// A mesh handed to the renderer is the model's mesh: nothing is loaded, and
// a second one for the same model is refused.
TEST(CaseRenderer, AdoptedMeshIsTheModelsMeshAndNotLoaded) {
  GlCaseRenderer renderer;
  suite::ModelSpec model;
  model.procedural = "icosphere";
  model.tessellation = 2;
  models::Mesh mesh = models::make_procedural("icosphere", {1});
  const std::size_t triangles = mesh.triangle_count();
  const models::Mesh& kept = renderer.adopt_mesh(model, std::move(mesh));
  EXPECT_EQ(&renderer.mesh(model), &kept);
  EXPECT_EQ(renderer.mesh(model).triangle_count(), triangles);  // level 1's, not the spec's level 2
  EXPECT_EQ(renderer.counts().meshes_loaded, 0);
  EXPECT_THROW(renderer.adopt_mesh(model, models::make_procedural("icosphere", {1})), Error);
}

class GlCaseRendererTest : public testing::GlTest {};

// Renders `c` and returns what GL counted while it did.
testing::GlWork render_counted(GlCaseRenderer& renderer, const suite::CaseSpec& c, ImageF* image = nullptr) {
  renderer.context().make_current();
  testing::GlWorkQuery query;
  ImageF out = renderer.render(c);
  if (image) *image = std::move(out);
  return query.finish();
}

TEST_F(GlCaseRendererTest, CountsAreWhatGlDid) {
  GlCaseRenderer renderer(*context);
  const suite::CaseSpec lambert = make_case("lambert", false, 1);
  ImageF a;
  const testing::GlWork plain = render_counted(renderer, lambert, &a);
  const std::uint64_t triangles = renderer.mesh(lambert.model).triangle_count();
  ASSERT_GT(triangles, 0u);
  EXPECT_EQ(a.width, 48);
  // One surface draw: every triangle of the mesh went through GL, and some
  // of its samples reached the target.
  EXPECT_EQ(plain.primitives, triangles);
  EXPECT_GT(plain.samples, 0u);
  EXPECT_EQ(renderer.counts().surface_draws, 1);
  EXPECT_EQ(renderer.counts().line_passes_drawn, 0);
  EXPECT_EQ(renderer.counts().edge_classifications, 0);
  EXPECT_EQ(renderer.counts().stripe_tables_bound, 0);
  EXPECT_EQ(renderer.counts().multisample_targets_made, 0);  // GL_RENDERBUFFER_SAMPLES 0: no multisample storage
  EXPECT_EQ(renderer.counts().targets_made, 1);

  // The cube's creased normals cannot vanish: the renderer's plan knows it from the mesh.
  EXPECT_FALSE(renderer.plan(lambert).face_normal_fallback);

  const testing::GlWork again = render_counted(renderer, lambert);  // same spec: everything reused
  EXPECT_EQ(again.primitives, plain.primitives);
  EXPECT_EQ(again.samples, plain.samples);
  EXPECT_EQ(renderer.counts().meshes_loaded, 1);
  EXPECT_EQ(renderer.counts().meshes_uploaded, 1);
  EXPECT_EQ(renderer.counts().programs_built, 1);
  EXPECT_EQ(renderer.counts().targets_made, 1);
  EXPECT_EQ(renderer.counts().surface_draws, 2);

  // Metal with every edge class at 4 samples: the surface, then the line
  // pass's quads (a geometry shader's output) over it, into four samples a
  // pixel.
  const testing::GlWork metal = render_counted(renderer, make_case("metal", true, 4));
  EXPECT_GT(metal.primitives, triangles);
  EXPECT_GT(metal.samples, 3 * plain.samples);
  EXPECT_EQ(renderer.counts().line_passes_drawn, 1);
  EXPECT_EQ(renderer.counts().edge_classifications, 1);
  EXPECT_EQ(renderer.counts().stripe_tables_bound, 1);
  EXPECT_EQ(renderer.counts().multisample_targets_made, 1);
  EXPECT_EQ(renderer.counts().meshes_loaded, 1);  // the cube again
  EXPECT_EQ(renderer.counts().programs_built, 2);

  // The two-light approximation draws the mesh twice (SIG98 section 6): the
  // lights, then the blended highlights.
  const testing::GlWork two = render_counted(renderer, make_case("two_light", false, 1));
  EXPECT_EQ(two.primitives, 2 * triangles);
  EXPECT_EQ(renderer.counts().surface_draws, 5);
}

// The plan asks for a line class; GL draws only what exists. A closed cube
// has no boundary edges, so a boundaries-only line pass issues no draw: GL
// sees the surface's triangles and nothing more, and the count says so.
TEST_F(GlCaseRendererTest, ALinePassWithNothingToDrawDrawsNothing) {
  GlCaseRenderer renderer(*context);
  const suite::CaseSpec boundaries_only = make_case("lambert", std::string("{ boundaries = true }"), 1);
  const RenderPlan plan = renderer.plan(boundaries_only);
  ASSERT_TRUE(plan.boundaries);
  ASSERT_TRUE(plan.lines());
  const testing::GlWork work = render_counted(renderer, boundaries_only);
  EXPECT_EQ(work.primitives, renderer.mesh(boundaries_only.model).triangle_count());
  EXPECT_EQ(renderer.counts().line_passes_drawn, 0);
  EXPECT_EQ(renderer.counts().edge_classifications, 1);  // the search for boundaries did run
}

// ITI's back faces drawn as lines: the whole mesh a second time, after the
// surface, and some of it visible.
TEST_F(GlCaseRendererTest, BackFaceSilhouettesDrawTheMeshAgain) {
  GlCaseRenderer renderer(*context);
  const suite::CaseSpec surface = make_case("lambert", false, 1);
  const testing::GlWork plain = render_counted(renderer, surface);
  const suite::CaseSpec lines =
      make_case("lambert", std::string("{ silhouettes = true, method = \"backface_lines\" }"), 1);
  ASSERT_TRUE(renderer.plan(lines).backface_silhouettes);
  const testing::GlWork work = render_counted(renderer, lines);
  EXPECT_EQ(work.primitives, 2 * renderer.mesh(lines.model).triangle_count());
  EXPECT_GT(work.samples, plain.samples);
  EXPECT_EQ(renderer.counts().backface_passes_drawn, 1);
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
