// The edge-line pass: requested widths in pixels, hidden lines hidden,
// no z-fighting on a line that lies on its surface, and the same at 4x MSAA.
#include "harness/render/line_pass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "harness/render/surface_pass.h"
#include "harness/render/uniforms.h"
#include "lighting/lambert.h"
#include "models/edge_extraction.h"
#include "models/procedural.h"
#include "tests/support/gl_test.h"

namespace gooch::render {
namespace {

using namespace gooch::gl;

constexpr int kSize = 128;

class GlLinePass : public testing::GlTest, public ::testing::WithParamInterface<int> {};
class GlLinePassDepthCopy : public testing::GlTest {};

// Pixel (column, row in the top-left-origin readback) of a world point.
glm::dvec2 to_pixel(const scene::Camera& camera, const glm::dvec3& p) {
  const glm::dvec4 clip = camera.projection * camera.view * glm::dvec4(p, 1.0);
  const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
  return {(ndc.x * 0.5 + 0.5) * kSize, kSize - (ndc.y * 0.5 + 0.5) * kSize};
}

int value_at(const Image8& img, const glm::dvec2& px) {
  return img.at(std::clamp(int(std::floor(px.x)), 0, kSize - 1), std::clamp(int(std::floor(px.y)), 0, kSize - 1), 0);
}

// The surface under the tests' lines: the mesh lit by Lambert (kd 0.8,
// ka 1), into whatever framebuffer is bound.
void draw_lambert(const models::Mesh& mesh, const scene::Camera& camera) {
  GpuMesh gpu(mesh);
  const Program program = build_surface_program({"lighting/lambert.glsl", false});
  program.use();
  lighting::LambertParams p;
  p.kd = glm::dvec3(0.8);
  p.ka = 1.0;
  set_params(program, "lambert", p);
  SurfaceFrame frame;
  frame.camera = camera;
  frame.light_direction = scene::paper_light_direction(camera);
  draw_surface(program, gpu, frame);
}

// A light grey surface (Lambert with ka = 1 keeps it >= kd = 0.8) on white,
// then the given lines.
Image8 render(const models::Mesh* mesh, const models::EdgeSegments& lines, const scene::Camera& camera, int samples,
              const LineStyle& style) {
  const scene::TargetSpec spec{kSize, kSize, scene::ColorFormat::rgba8, scene::DepthFormat::d24, samples};
  RenderTarget target(spec);
  target.bind_for_drawing();
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (mesh) draw_lambert(*mesh, camera);
  LinePass pass;
  pass.draw(lines, camera, glm::dmat4(1.0), spec, style);
  return target.read_8bit();
}

scene::Camera front_camera(bool orthographic, glm::dvec3 direction = {0.0, 0.0, -1.0}) {
  scene::CameraSpec spec;
  spec.orthographic = orthographic;
  spec.view_direction = direction;
  return scene::fit_camera(models::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)}, spec, 1.0);
}

TEST_P(GlLinePass, MeasuredWidthMatchesTheRequestedWidth) {
  const scene::Camera camera = front_camera(true);
  for (float width : {1.5f, 3.0f, 6.0f}) {
    SCOPED_TRACE(width);
    models::EdgeSegments lines;
    lines.creases.push_back({{-0.6f, 0.13f, 0.0f}, {0.6f, 0.13f, 0.0f}});
    LineStyle style;
    style.crease_width = width;
    const Image8 img = render(nullptr, lines, camera, GetParam(), style);
    // Width across the line = summed darkness over a column (coverage at
    // MSAA edges counts fractionally), in the middle and away from the caps.
    for (int column : {50, 64, 78}) {
      double darkness = 0.0;
      for (int y = 0; y < kSize; ++y) darkness += 1.0 - img.at(column, y, 0) / 255.0;
      EXPECT_NEAR(darkness, width, 1.0) << "column " << column;
    }
    // The round cap reaches w/2 past the end point and no farther.
    const glm::dvec2 end = to_pixel(camera, {0.6, 0.13, 0.0});
    EXPECT_EQ(value_at(img, end + glm::dvec2(double(width) * 0.5 + 1.5, 0.0)), 255);
  }
}

TEST_P(GlLinePass, HiddenBackEdgesOfACubeAreAbsent) {
  const models::Mesh cube = models::cube(1);
  const models::EdgeClassification edges = models::classify_edges(cube);
  const scene::Camera camera = front_camera(false, glm::normalize(glm::dvec3(-1.0, -0.8, -0.6)));
  // Every crease, hidden or not: only the depth test may remove the far ones.
  models::EdgeSegments lines;
  for (std::uint32_t i : edges.crease_edges) {
    lines.creases.push_back({edges.positions[edges.edges[i].a], edges.positions[edges.edges[i].b]});
  }
  LineStyle style;
  style.crease_width = 3.0f;
  const Image8 img = render(&cube, lines, camera, GetParam(), style);
  const glm::dvec3 hidden_corner(-1.0, -1.0, -1.0);  // the eye is on the + side of every axis
  const auto is_hidden_edge = [&](const models::Segment& s) {
    return glm::dvec3(s.a) == hidden_corner || glm::dvec3(s.b) == hidden_corner;
  };
  // A hidden edge's image may cross a visible edge's image; there the
  // visible line rightly covers it, so those points are not tested.
  const auto near_visible_line = [&](const glm::dvec2& px) {
    for (const models::Segment& s : lines.creases) {
      if (is_hidden_edge(s)) continue;
      const glm::dvec2 a = to_pixel(camera, glm::dvec3(s.a)), b = to_pixel(camera, glm::dvec3(s.b));
      const double t = std::clamp(glm::dot(px - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      if (glm::distance(px, a + t * (b - a)) < 3.0) return true;
    }
    return false;
  };
  int hidden = 0, visible = 0, hidden_points_tested = 0;
  for (const models::Segment& s : lines.creases) {
    const glm::dvec3 a(s.a), b(s.b);
    const bool is_hidden = is_hidden_edge(s);
    // Sample the middle 60% of the edge, away from the outline at its ends.
    for (double t = 0.2; t <= 0.8; t += 0.05) {
      const glm::dvec2 px = to_pixel(camera, glm::mix(a, b, t));
      const int v = value_at(img, px);
      if (is_hidden) {
        if (near_visible_line(px)) continue;
        ++hidden_points_tested;
        EXPECT_GT(v, 180) << "hidden edge drawn at t=" << t;
      } else {
        EXPECT_LT(v, 60) << "visible edge missing at t=" << t;
      }
    }
    (is_hidden ? hidden : visible) += 1;
  }
  EXPECT_EQ(hidden, 3);
  EXPECT_GT(hidden_points_tested, 20);
  EXPECT_EQ(visible, 9);
}

TEST_P(GlLinePass, LineOnItsOwnSurfaceHasNoZFightingGaps) {
  // The subdivided cube's front face has interior grid lines exactly in its
  // plane; seen obliquely, depth varies along them.
  const models::Mesh cube = models::cube(2);
  const scene::Camera camera = front_camera(false, glm::normalize(glm::dvec3(-0.35, -0.25, -1.0)));
  models::EdgeSegments lines;
  lines.creases.push_back({{-1.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}});
  lines.creases.push_back({{0.0f, -1.0f, 1.0f}, {0.0f, 1.0f, 1.0f}});
  LineStyle style;
  style.crease_width = 2.0f;
  const Image8 img = render(&cube, lines, camera, GetParam(), style);
  for (const models::Segment& s : lines.creases) {
    for (double t = 0.02; t <= 0.98; t += 0.01) {
      EXPECT_LT(value_at(img, to_pixel(camera, glm::mix(glm::dvec3(s.a), glm::dvec3(s.b), t))), 60) << "t=" << t;
    }
  }
}

TEST_P(GlLinePass, SilhouetteKeepsItsFullWidthOverTheSurface) {
  // A sphere's outline seen along z: the inner half of the line lies over
  // surface that is nearer than the silhouette edge and must still show.
  const models::Mesh sphere = models::uv_sphere(64, 32);
  const models::EdgeClassification edges = models::classify_edges(sphere);
  const scene::Camera camera = front_camera(true);
  models::ViewPoint view;
  view.orthographic = true;
  view.direction = camera.gaze;
  LineStyle style;
  style.silhouette_width = 4.0f;
  const Image8 img = render(&sphere, models::extract_edges(edges, view), camera, GetParam(), style);
  const glm::dvec2 centre = to_pixel(camera, {0.0, 0.0, 0.0});
  const double radius = to_pixel(camera, {1.0, 0.0, 0.0}).x - centre.x;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * 3.14159265358979 * (k + 0.5) / 16.0;
    const glm::dvec2 dir(std::cos(a), std::sin(a));
    EXPECT_LT(value_at(img, centre + dir * (radius - 1.0)), 60) << "inner half at " << k;
    EXPECT_LT(value_at(img, centre + dir * (radius + 0.8)), 60) << "outer half at " << k;
    EXPECT_GT(value_at(img, centre + dir * (radius - 4.0)), 180) << "surface at " << k;
  }
}

// The sphere's silhouettes and a crease through its middle (half hidden)
// over its surface at 4x MSAA, into `framebuffer` (bound for drawing:
// RenderTarget's, or one of multisample renderbuffers), then resolved by a
// blit into `resolved` and read back as GL's rows; where the line pass read
// the surface depth, and its copy of it (when it made one) as GL's 32-bit
// integers.
struct LinesAndDepth {
  std::vector<std::uint8_t> color;
  LinePass::DepthSource source = LinePass::DepthSource::none;
  std::vector<GLuint> depth;
};
LinesAndDepth lines_over_sphere(GLuint framebuffer, GLuint resolved, const scene::TargetSpec& spec) {
  const models::Mesh sphere = models::uv_sphere(64, 32);
  const models::EdgeClassification edges = models::classify_edges(sphere);
  const scene::Camera camera = front_camera(false, glm::normalize(glm::dvec3(0.3, -0.2, -1.0)));
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, spec.width, spec.height);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_lambert(sphere, camera);
  models::ViewPoint view;
  view.eye = camera.eye;
  view.direction = camera.gaze;
  models::EdgeSegments lines = models::extract_edges(edges, view);
  lines.creases.push_back({{-1.5f, 0.1f, 0.2f}, {1.5f, -0.1f, -0.2f}});
  LineStyle style;
  style.silhouette_width = 3.0f;
  style.crease_width = 2.0f;
  LinePass pass;
  EXPECT_GT(pass.draw(lines, camera, glm::dmat4(1.0), spec, style), 0);
  // The surface's framebuffer is bound again (in place, the lines went into another).
  GLint bound = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  EXPECT_EQ(GLuint(bound), framebuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
  glBlitFramebuffer(0, 0, spec.width, spec.height, 0, 0, spec.width, spec.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  LinesAndDepth out;
  out.color.resize(std::size_t(spec.width) * std::size_t(spec.height) * 4);
  glReadPixels(0, 0, spec.width, spec.height, GL_RGBA, GL_UNSIGNED_BYTE, out.color.data());
  out.source = pass.last_depth_source();
  if (out.source == LinePass::DepthSource::copy) {
    Framebuffer depth_reader = Framebuffer::create();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, depth_reader.id());
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, pass.depth_copy().id(), 0);
    glReadBuffer(GL_NONE);
    out.depth.resize(std::size_t(spec.width) * std::size_t(spec.height));
    glReadPixels(0, 0, spec.width, spec.height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out.depth.data());
  }
  check_errors("lines over the sphere");
  return out;
}

// The line pass reads RenderTarget's multisample depth texture in place at
// sample 0 (line_pass.h), and copies any other depth attachment by a blit
// (which keeps sample 0 too): the lines drawn against either are the same,
// byte for byte.
TEST_F(GlLinePassDepthCopy, InPlaceDepthGivesTheBlittedCopysLines) {
  const scene::TargetSpec spec{kSize, kSize, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 4};
  // The blit's side: multisample renderbuffers, and a single-sample one to resolve into.
  Framebuffer blit_fbo = Framebuffer::create(), resolved_fbo = Framebuffer::create();
  Renderbuffer color = Renderbuffer::create(), depth = Renderbuffer::create(), resolved = Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, color.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, kSize, kSize);
  glBindRenderbuffer(GL_RENDERBUFFER, depth.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, kSize, kSize);
  glBindRenderbuffer(GL_RENDERBUFFER, resolved.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kSize, kSize);
  glBindFramebuffer(GL_FRAMEBUFFER, blit_fbo.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved.id());
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  const LinesAndDepth blitted = lines_over_sphere(blit_fbo.id(), resolved_fbo.id(), spec);

  RenderTarget target(spec);
  target.bind_for_drawing();
  GLint target_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fbo);
  const LinesAndDepth drawn = lines_over_sphere(GLuint(target_fbo), resolved_fbo.id(), spec);
  EXPECT_EQ(blitted.source, LinePass::DepthSource::copy);
  EXPECT_EQ(drawn.source, LinePass::DepthSource::multisample_in_place);

  // The copy holds the sphere's depths (nearer than the clear) over
  // thousands of pixels: the depth test had a surface to hide lines behind.
  int surface = 0;
  for (const GLuint d : blitted.depth) surface += d < 0xFFFFFF00u;
  EXPECT_GT(surface, 2000);
  // And the lines drawn against the copy and in place are the same.
  int dark = 0, differ = 0;
  for (std::size_t i = 0; i < drawn.color.size(); i += 4) {
    dark += drawn.color[i] < 100;
    for (std::size_t c = 0; c < 4; ++c) differ += drawn.color[i + c] != blitted.color[i + c];
  }
  EXPECT_GT(dark, 200);
  EXPECT_EQ(differ, 0);
}

// One line pass over targets made one after another, each deleted before
// the next (the case renderer makes a new target when a case's size or
// format changes, and GL may give the new one's textures the old names):
// every target gets its lines, none go to a deleted texture.
TEST_F(GlLinePassDepthCopy, EveryNewTargetGetsItsLines) {
  const scene::Camera camera = front_camera(true);
  models::EdgeSegments lines;
  lines.creases.push_back({{-0.6f, 0.13f, 0.0f}, {0.6f, 0.13f, 0.0f}});
  LineStyle style;
  style.crease_width = 3.0f;
  LinePass pass;
  for (int size : {kSize, kSize / 2, kSize, kSize}) {
    SCOPED_TRACE(size);
    const scene::TargetSpec spec{size, size, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 4};
    RenderTarget target(spec);
    target.bind_for_drawing();
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    EXPECT_GT(pass.draw(lines, camera, glm::dmat4(1.0), spec, style), 0);
    EXPECT_EQ(pass.last_depth_source(), LinePass::DepthSource::multisample_in_place);
    const Image8 img = target.read_8bit();
    int dark = 0;
    for (int y = 0; y < size; ++y) dark += img.at(size / 2, y, 0) < 128;
    // About the width (3 px) dark across the middle column.
    EXPECT_GE(dark, 2);
    EXPECT_LE(dark, 4);
  }
}

INSTANTIATE_TEST_SUITE_P(GlSamples, GlLinePass, ::testing::Values(1, 4),
                         [](const ::testing::TestParamInfo<int>& i) { return std::string("x").append(std::to_string(i.param)); });

}  // namespace
}  // namespace gooch::render
