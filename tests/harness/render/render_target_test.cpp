// The offscreen target: exact clears, readback orientation, MSAA coverage,
// limits, and the same scene on EGL and OSMesa.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "harness/core/error.h"
#include "harness/render/render_target.h"
#include "harness/render/surface_pass.h"
#include "harness/render/uniforms.h"
#include "lighting/lambert.h"
#include "models/procedural.h"
#include "tests/support/gl_test.h"

namespace gooch::render {
namespace {

using namespace gooch::gl;

class GlRenderTarget : public testing::GlTest {};

TEST_F(GlRenderTarget, ClearColourReadsBackExactlyAtRgba8) {
  RenderTarget t({7, 5, scene::ColorFormat::rgba8, scene::DepthFormat::none, 1});
  t.bind_for_drawing();
  // k/255 values survive UNORM8 exactly.
  glClearColor(51.0f / 255.0f, 102.0f / 255.0f, 204.0f / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const Image8 img = t.read_8bit();
  ASSERT_EQ(img.width, 7);
  ASSERT_EQ(img.height, 5);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      EXPECT_EQ(img.at(x, y, 0), 51);
      EXPECT_EQ(img.at(x, y, 1), 102);
      EXPECT_EQ(img.at(x, y, 2), 204);
      EXPECT_EQ(img.at(x, y, 3), 255);
    }
  }
}

TEST_F(GlRenderTarget, ClearColourReadsBackExactlyAtRgba32f) {
  RenderTarget t({3, 3, scene::ColorFormat::rgba32f, scene::DepthFormat::d32f, 1});
  t.bind_for_drawing();
  const float c[4] = {0.123456789f, -2.5f, 1e6f, 0.75f};  // float targets are unclamped
  glClearColor(c[0], c[1], c[2], c[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const ImageF img = t.read_float();
  for (size_t i = 0; i < img.pixels.size(); ++i) EXPECT_EQ(img.pixels[i], c[i % 4]) << i;
}

TEST_F(GlRenderTarget, ReadbackHasATopLeftOrigin) {
  RenderTarget t({4, 4, scene::ColorFormat::rgba8, scene::DepthFormat::none, 1});
  t.bind_for_drawing();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 3, 1, 1);  // GL's top-left pixel (GL rows count from the bottom)
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image8 img = t.read_8bit();
  EXPECT_EQ(img.at(0, 0, 0), 255);
  EXPECT_EQ(img.at(0, 3, 0), 0);
}

// A Lambert sphere framed to fill `target`, drawn over `background`.
void draw_lambert_sphere(const RenderTarget& target, const glm::vec4& background, const lighting::LambertParams& p) {
  const models::Mesh sphere = models::uv_sphere(48, 24);
  GpuMesh mesh(sphere);
  const Program program = build_surface_program({"lighting/lambert.glsl", false});
  SurfaceFrame frame;
  frame.camera = scene::fit_camera(sphere.bounds(), {}, double(target.spec().width) / double(target.spec().height));
  frame.light_direction = scene::paper_light_direction(frame.camera);
  target.bind_for_drawing();
  glClearColor(background.x, background.y, background.z, background.w);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  program.use();
  set_params(program, "lambert", p);
  draw_surface(program, mesh, frame);
}

// Renders a Lambert sphere; used for MSAA and cross-backend checks.
Image8 render_sphere(int size, int samples) {
  RenderTarget target({size, size, scene::ColorFormat::rgba8, scene::DepthFormat::d24, samples});
  lighting::LambertParams p;
  p.kd = glm::dvec3(0.0);  // black disc on white: every edge pixel is pure coverage
  p.ka = 0.0;
  draw_lambert_sphere(target, glm::vec4(1.0f), p);
  return target.read_8bit();
}

int count_intermediate(const Image8& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) n += img.at(x, y, 0) != 0 && img.at(x, y, 0) != 255;
  }
  return n;
}

TEST_F(GlRenderTarget, MsaaEdgesHaveIntermediateCoverageAndSingleSampleNone) {
  const Image8 one = render_sphere(64, 1);
  const Image8 four = render_sphere(64, 4);
  EXPECT_EQ(count_intermediate(one), 0);
  // A disc edge crosses about 2*pi*r pixels; most of them get partial coverage.
  EXPECT_GT(count_intermediate(four), 40);
}

// A lit sphere over a coloured background, resolved by the target's draw
// or by Mesa's blit, read back raw (GL's rows, RGBA, the target's type).
std::vector<float> render_lit_sphere(scene::ColorFormat format, int samples, bool by_blit) {
  RenderTarget target({96, 80, format, scene::DepthFormat::d24, samples});
  lighting::LambertParams p;
  p.kd = glm::dvec3(0.9, 0.6, 0.3);
  p.ka = 0.1;
  draw_lambert_sphere(target, glm::vec4(0.2f, 0.4f, 0.7f, 1.0f), p);
  if (by_blit) {
    target.resolve_by_blit();
  } else {
    target.resolve();
  }
  // Both leave the single-sample framebuffer bound for drawing.
  GLint resolved = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &resolved);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(resolved));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<float> out(std::size_t(96 * 80 * 4));
  if (format == scene::ColorFormat::rgba8) {
    std::vector<std::uint8_t> bytes(out.size());
    glReadPixels(0, 0, 96, 80, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    for (std::size_t i = 0; i < bytes.size(); ++i) out[i] = float(bytes[i]);  // the byte itself
  } else {
    glReadPixels(0, 0, 96, 80, GL_RGBA, GL_FLOAT, out.data());
  }
  check_errors("reading the resolved sphere");
  return out;
}

// resolve() draws what glBlitFramebuffer would give, byte for byte (its
// arithmetic is the blit's), at every sample count and an 8-bit and a float
// format; the edges, where the samples differ, are what is compared.
TEST_F(GlRenderTarget, ResolveByDrawGivesTheBlitsValues) {
  for (const auto& [format, samples] :
       {std::pair{scene::ColorFormat::rgba8, 2}, std::pair{scene::ColorFormat::rgba8, 4},
        std::pair{scene::ColorFormat::rgba16f, 4}, std::pair{scene::ColorFormat::rgba32f, 4}}) {
    SCOPED_TRACE(std::string(scene::to_string(format)) + ", " + std::to_string(samples) + " samples");
    const std::vector<float> drawn = render_lit_sphere(format, samples, false);
    const std::vector<float> blitted = render_lit_sphere(format, samples, true);
    const std::vector<float> one = render_lit_sphere(format, 1, false);
    int edge = 0, differ = 0;
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      edge += drawn[i] != one[i];
      differ += drawn[i] != blitted[i];
    }
    EXPECT_GT(edge, 100) << "the resolve averaged no differing samples: the comparison would prove nothing";
    EXPECT_EQ(differ, 0);
  }
}

TEST_F(GlRenderTarget, SampleCountAboveMaxIsAClearError) {
  try {
    RenderTarget t({8, 8, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 8});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::unsupported);
    EXPECT_NE(std::string(e.what()).find("sample count 8"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RenderTarget({8, 8, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 3}), Error);
}

TEST_F(GlRenderTarget, ImpossibleSizesAreClearErrors) {
  for (auto [w, h] : {std::pair{0, 8}, std::pair{8, -1}, std::pair{8193, 8}, std::pair{100000, 100000}}) {
    try {
      RenderTarget t({w, h, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 1});
      FAIL() << w << "x" << h;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::unsupported);
      EXPECT_NE(std::string(e.what()).find("outside 1x1"), std::string::npos) << e.what();
    }
  }
}

TEST_F(GlRenderTarget, OneByOneAndFourSamplesWork) {
  RenderTarget t({1, 1, scene::ColorFormat::rgba16f, scene::DepthFormat::d24, 4});
  t.bind_for_drawing();
  glClearColor(0.5f, 0.25f, 0.125f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const ImageF img = t.read_float();
  EXPECT_EQ(img.at(0, 0, 0), 0.5f);
  EXPECT_EQ(img.at(0, 0, 1), 0.25f);
  EXPECT_EQ(img.at(0, 0, 2), 0.125f);
}

// What GL allocated, not what was asked: GL_RENDERBUFFER_SAMPLES of the
// storage draws go to (0 for single-sample storage, at least the count asked
// for otherwise).
TEST_F(GlRenderTarget, AllocatedSamplesAreGlsAnswer) {
  const RenderTarget single({4, 4, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 1});
  EXPECT_EQ(single.allocated_samples(), 0);
  const RenderTarget four({4, 4, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 4});
  EXPECT_GE(four.allocated_samples(), 4);
  GLint bound = 0;
  four.bind_for_drawing();
  glGetIntegerv(GL_SAMPLES, &bound);  // of the framebuffer bound for drawing
  EXPECT_EQ(bound, four.allocated_samples());
}

TEST_F(GlRenderTarget, SameSceneIsBitIdenticalOnEglAndOsmesa) {
  std::string why;
  gl::Context* egl = testing::shared_context("egl-device", &why);
  if (!egl) {
    if (testing::running_in_ci()) FAIL() << why;
    GTEST_SKIP() << why;
  }
  const Image8 a = render_sphere(96, 4);
  gl::Context* osmesa = testing::shared_context("osmesa", &why);
  if (!osmesa) {
    if (testing::running_in_ci()) FAIL() << why;
    GTEST_SKIP() << why;
  }
  const Image8 b = render_sphere(96, 4);
  testing::shared_context(backend(), &why);  // leave the fixture's context current
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
  // Measured true on llvmpipe (same Mesa build on both paths).
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(count_intermediate(a), 0);  // the scene is not trivially blank
}

}  // namespace
}  // namespace gooch::render
