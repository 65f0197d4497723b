// ITI's real-time silhouettes (edges.method, harness/render/backface_silhouette_pass.h)
// against the exact ones (harness/render/line_pass.h), on the paper suite's
// views: where they draw, how far from the exact lines, and the failure modes
// README.md documents, each measured here. Lines are 2.5 px silhouettes at
// 384x384 with 4x MSAA, over cool-to-warm shading (never black, so a black
// line shows everywhere); coverage is recovered against the same render
// without lines (compare/line_coverage.h).
#include <gtest/gtest.h>

#include <cstdio>

#include "harness/compare/line_coverage.h"
#include "harness/render/backface_silhouette_pass.h"
#include "harness/runner/case_renderer.h"
#include "harness/runner/case_truth.h"
#include "harness/suite/suite_file.h"
#include "tests/support/gl_test.h"

namespace gooch::runner {
namespace {

const float kBlack[3] = {0.0f, 0.0f, 0.0f};
constexpr double kWidth = 2.5;

std::string model_keys(const std::string& model) {
  if (model == "sphere") return "model = { procedural = \"sphere\", tessellation = 6 }\n";
  if (model == "part") {
    return "model = { procedural = \"part\", tessellation = 4 }\ntransform = { rotate = [-90, 0, 0] }\n"
           "camera = { view_direction = [-0.55, -0.35, -1.0], margin = 0.9 }\n";
  }
  // An open tube seen from above at 40 degrees: the inside shows through its top.
  return "model = { procedural = \"cylinder\", tessellation = 4 }\ncamera = { view_direction = [0, -0.8, -1] }\n";
}

suite::CaseSpec make_case(const std::string& model, const std::string& edges) {
  const std::string text = "[[case]]\nname = \"c\"\nresolution = 384\nsamples = 4\n" + model_keys(model) +
                           "lighting = { model = \"gooch\", kd = [0.7, 0.45, 0.3] }\nedges = " + edges + "\n";
  return suite::parse_suite(text, "/tmp/methods/suite.toml").cases.at(0);
}

std::string silhouettes_by(const std::string& method) {
  return "{ silhouettes = true, silhouette_width = 2.5, method = \"" + method + "\" }";
}

double total(const ImageF& coverage) {
  double sum = 0.0;
  for (float v : coverage.pixels) sum += double(v);
  return sum;
}

class GlSilhouetteMethods : public testing::GlTest {
 protected:
  ImageF coverage(GlCaseRenderer& renderer, const std::string& model, const std::string& edges) {
    const ImageF bare = renderer.render(make_case(model, "false"));
    return compare::line_coverage(renderer.render(make_case(model, edges)), bare, kBlack);
  }
};

// backface_lines straddles the silhouette as the exact capsule does: every
// exact silhouette pixel (coverage >= 1/2) has one of its pixels within 1 px,
// and on the sphere everything it draws lies within 1 px of an exact line.
// backface_offset lies inside the silhouette, so the exact line's outer half
// is up to its width away: within 2.5 px. Measured (sphere / part):
// lines 1.000 / 0.999 within 1 px, offset 1.000 / 0.992 within 2.5 px.
TEST_F(GlSilhouetteMethods, DrawSilhouettesWhereTheExactMethodDoes) {
  GlCaseRenderer renderer(*context);
  for (const char* model : {"sphere", "part"}) {
    const ImageF exact = coverage(renderer, model, silhouettes_by("exact"));
    ASSERT_GT(total(exact), 500.0) << model;
    const ImageF lines = coverage(renderer, model, silhouettes_by("backface_lines"));
    const ImageF offset = coverage(renderer, model, silhouettes_by("backface_offset"));
    EXPECT_GE(compare::lines_within(exact, lines, 1.0), 0.995) << model;
    EXPECT_GE(compare::lines_within(exact, offset, kWidth), 0.99) << model;
    const compare::CoverageError el = compare::coverage_error(lines, exact), eo = compare::coverage_error(offset, exact);
    // The offset line never covers the capsule's outer half: at least half
    // of the exact coverage is missed, by construction.
    EXPECT_GE(eo.missed, 0.45) << model;
    EXPECT_LE(el.missed, 0.2) << model;
    std::printf("%-6s lines: within 1 px %.4f, missed %.3f extra %.3f; offset: within 2.5 px %.4f, missed %.3f extra "
                "%.3f (of %.0f px of exact line)\n",
                model, compare::lines_within(exact, lines, 1.0), el.missed, el.extra,
                compare::lines_within(exact, offset, kWidth), eo.missed, eo.extra, total(exact));
  }
  const ImageF exact = coverage(renderer, "sphere", silhouettes_by("exact"));
  EXPECT_GE(compare::lines_within(coverage(renderer, "sphere", silhouettes_by("backface_lines")), exact, 1.0), 0.995);
  EXPECT_GE(compare::lines_within(coverage(renderer, "sphere", silhouettes_by("backface_offset")), exact, 1.0), 0.995);
}

// Failure mode: the back-face methods find silhouettes only. The part's
// creases that are not also silhouettes (the flange's top edges, the
// shaft's steps seen from above) are not drawn: measured, 6-8% of crease
// pixels have a method pixel within 1.5 px, and those are where a crease
// meets a silhouette. (A case asking for creases still gets them from the
// edge lists, as in ITI.)
TEST_F(GlSilhouetteMethods, FailureFindsNoCreases) {
  GlCaseRenderer renderer(*context);
  const ImageF creases = coverage(renderer, "part", "{ creases = true, crease_width = 2.5 }");
  ASSERT_GT(total(creases), 500.0);
  for (const char* method : {"backface_lines", "backface_offset"}) {
    const double found = compare::lines_within(creases, coverage(renderer, "part", silhouettes_by(method)), 1.5);
    EXPECT_LT(found, 0.2) << method;
    std::printf("part %s: %.3f of crease pixels found within 1.5 px\n", method, found);
  }
}

// Failure mode: the polygon offset is a multiple of each back face's own
// depth slope, so back faces seen edge-on are lifted far more than a line
// width. On the part, the bolt holes' wall silhouettes and bottom rims,
// hidden under the 0.25-thick flange, show through its top face: measured,
// 1.9% (lines) and 17.7% (offset) of what the methods draw lies more than
// 3 px from every exact line of any class.
TEST_F(GlSilhouetteMethods, FailureHiddenSilhouettesShowThroughThinWalls) {
  GlCaseRenderer renderer(*context);
  const ImageF every_line = coverage(renderer, "part",
                                     "{ silhouettes = true, creases = true, boundaries = true, silhouette_width = 2.5, "
                                     "crease_width = 2.5, boundary_width = 2.5 }");
  // The control: the exact silhouettes are all near an exact line, of course.
  EXPECT_EQ(compare::lines_within(coverage(renderer, "part", silhouettes_by("exact")), every_line, 3.0), 1.0);
  for (const char* method : {"backface_lines", "backface_offset"}) {
    const double near = compare::lines_within(coverage(renderer, "part", silhouettes_by(method)), every_line, 3.0);
    EXPECT_LT(near, 0.995) << method;
    EXPECT_GT(near, 0.75) << method;
    std::printf("part %s: %.3f of its line pixels within 3 px of an exact line\n", method, near);
  }
}

// Failure mode: through an opening the back faces are in plain view, and the
// pass paints every visible one. Looking into an open tube, the exact method
// draws its two outline generators (about 800 px of line); backface_lines
// wireframes the inside (about 22k px), backface_offset fills it (about 41k
// px, more than half of the tube's pixels).
TEST_F(GlSilhouetteMethods, FailureOpenMeshesShowTheirBackFaces) {
  GlCaseRenderer renderer(*context);
  const double exact = total(coverage(renderer, "cylinder", silhouettes_by("exact")));
  const double lines = total(coverage(renderer, "cylinder", silhouettes_by("backface_lines")));
  const double offset = total(coverage(renderer, "cylinder", silhouettes_by("backface_offset")));
  EXPECT_GT(exact, 200.0);
  EXPECT_GT(lines, 10.0 * exact);
  EXPECT_GT(offset, 20.0 * exact);
  std::printf("open tube: exact %.0f, backface_lines %.0f, backface_offset %.0f px of line\n", exact, lines, offset);
}

TEST_F(GlSilhouetteMethods, ThePlanSaysHowEachMethodDraws) {
  GlCaseRenderer renderer(*context);
  const RenderPlan lines = renderer.plan(make_case("sphere", silhouettes_by("backface_lines")));
  EXPECT_TRUE(lines.backface_silhouettes);
  EXPECT_FALSE(lines.silhouette_extraction);
  EXPECT_FALSE(lines.edge_classification);  // no creases or boundaries asked for
  EXPECT_NE(lines.describe().find("glLineWidth 2.5: drawn at 2.5 px"), std::string::npos) << lines.describe();
  const RenderPlan exact = renderer.plan(make_case("sphere", silhouettes_by("exact")));
  EXPECT_TRUE(exact.silhouette_extraction);
  EXPECT_FALSE(exact.backface_silhouettes);
  EXPECT_TRUE(exact.line_width_note.empty());

  renderer.render(make_case("sphere", silhouettes_by("backface_offset")));
  EXPECT_EQ(renderer.counts().backface_passes_drawn, 1);
  EXPECT_EQ(renderer.counts().line_passes_drawn, 0);
  EXPECT_EQ(renderer.counts().edge_classifications, 0);
  // Creases beside back-face silhouettes come from the edge lists.
  renderer.render(make_case("part", "{ silhouettes = true, creases = true, method = \"backface_lines\" }"));
  EXPECT_EQ(renderer.counts().backface_passes_drawn, 2);
  EXPECT_EQ(renderer.counts().line_passes_drawn, 1);
}

// The ground truth draws exact silhouettes whatever the method: a method's
// error against it is what the method gets wrong.
TEST_F(GlSilhouetteMethods, TheTruthStaysTheExactEdges) {
  GlCaseRenderer renderer(*context);
  const auto truth_of = [&](const std::string& method) {
    suite::CaseSpec c = make_case("part", silhouettes_by(method));
    c.width = c.height = 96;
    TruthSettings settings;
    settings.spp = 1;
    return render_case_truth(c, renderer.mesh(c.model), &renderer.edges(c.model, c.edges.crease_angle_degrees),
                             settings);
  };
  const ImageF exact = truth_of("exact");
  for (const char* method : {"backface_lines", "backface_offset"}) {
    EXPECT_EQ(truth_of(method).pixels, exact.pixels) << method;
  }
}

// One sample: aliased lines, whose width GL rounds; the plan says so.
TEST_F(GlSilhouetteMethods, ThePlanReportsARoundedOrClampedWidth) {
  GlCaseRenderer renderer(*context);
  suite::CaseSpec c = make_case("sphere", silhouettes_by("backface_lines"));
  c.samples = 1;
  const render::LineWidthLimits limits = render::query_line_width_limits();
  EXPECT_GE(limits.aliased_max, 1.0f);
  EXPECT_GE(limits.smooth_max, 1.0f);
  const std::string plan = renderer.plan(c).describe();
  EXPECT_NE(plan.find("glLineWidth 2.5: ROUNDED/CLAMPED to 3 px"), std::string::npos) << plan;
  EXPECT_NE(plan.find("GL_ALIASED_LINE_WIDTH_RANGE"), std::string::npos) << plan;
}

// GL's line widths: aliased lines round to whole pixels, and both ranges
// clamp (GPUs may hold wide lines at 1 px; llvmpipe allows up to 255).
TEST(LineWidth, RoundedWithoutMultisamplingAndClampedToTheRange) {
  const render::LineWidthLimits gpu{1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_EQ(render::drawn_line_width(2.5f, gpu, 4), 1.0f);
  EXPECT_EQ(render::drawn_line_width(2.5f, gpu, 1), 1.0f);
  const render::LineWidthLimits wide{1.0f, 8.0f, 0.5f, 10.0f};
  EXPECT_EQ(render::drawn_line_width(2.5f, wide, 1), 3.0f);
  EXPECT_EQ(render::drawn_line_width(2.4f, wide, 1), 2.0f);
  EXPECT_EQ(render::drawn_line_width(2.5f, wide, 4), 2.5f);
  EXPECT_EQ(render::drawn_line_width(20.0f, wide, 4), 10.0f);
  EXPECT_EQ(render::drawn_line_width(0.2f, wide, 1), 1.0f);
}

}  // namespace
}  // namespace gooch::runner
