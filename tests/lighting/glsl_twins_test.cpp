// Every lighting model's GLSL twin against its CPU reference: a dense sweep
// of inputs through the shade probe, a sphere through the real surface pass
// (per pixel, both passes for two_light), constant-normal quads through the
// per-vertex pass, and the measured error of two_light per vertex.
// Bounds: 1e-5 on RGBA32F (float arithmetic vs double), 1/255 on RGBA8.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "harness/core/printf_text.h"
#include "harness/scene/camera.h"
#include "harness/render/gpu_mesh.h"
#include "harness/render/lighting_binding.h"
#include "harness/render/render_target.h"
#include "harness/render/shade_probe.h"
#include "harness/render/surface_pass.h"
#include "lighting/models.h"
#include "models/mesh.h"
#include "models/procedural.h"
#include "tests/lighting/shading_cases.h"
#include "tests/support/gl_test.h"

namespace gooch::render {
namespace {

using namespace gooch::gl;
using lighting::AnyParams;
using lighting::Color;
using lighting::Vec3;

struct TwinCase {
  std::string label;
  AnyParams params;
};

std::vector<TwinCase> twin_cases() {
  std::vector<TwinCase> cases;
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    cases.push_back({std::string(m.name), lighting::default_params(m.name)});
  }
  lighting::PhongParams phong0;
  phong0.exponent = 0.0;
  phong0.kd = Color(0.3);
  phong0.ks = 0.4;
  cases.push_back({"phong exponent 0", phong0});
  cases.push_back({"tone constant luminance", lighting::ToneParams{0.9, 0.0, lighting::tone_y_from_b}});
  cases.push_back({"gooch clamped ends", lighting::GoochParams{Color(1.0), 0.9, 0.8, 0.5, 0.5, 0.5, 20.0}});
  lighting::MetalParams iti;
  iti.variant = lighting::metal_iti;
  cases.push_back({"metal iti", iti});
  lighting::MetalParams shifted;
  shifted.cool_warm_shift = 0.6;
  shifted.axis = Vec3(0.3, 0.9, 0.2);
  cases.push_back({"metal cool-to-warm", shifted});
  // The engines' highlights (lighting/highlight.h) in every model that has
  // the field; the sweep reaches n.l <= 0 with r.v > 0, where only the gate
  // of "additive" tells it from "additive_ungated".
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    for (const int blend : {lighting::highlight_additive, lighting::highlight_additive_ungated}) {
      AnyParams p = lighting::default_params(m.name);
      bool has = false;
      lighting::visit_fields(p, [&](const char* name, auto& value) {
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, int>) {
          if (std::string(name) == "highlight") value = blend, has = true;
        }
      });
      if (has) cases.push_back({std::string(m.name) + " highlight " + std::string(lighting::kHighlightBlendNames[blend]), p});
    }
  }
  return cases;
}

Vec3 as_double(const glm::vec3& v) { return Vec3(v); }

struct WorstError {
  double error = 0.0;
  std::string where;
  void update(double e, const std::string& at) {
    if (e > error) {
      error = e;
      where = at;
    }
  }
};

double max_channel_error(const Color& a, const Color& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

std::string describe(const char* what, const glm::vec3& v) {
  return printf_text("%s(%.4f, %.4f, %.4f)", what, double(v.x), double(v.y), double(v.z));
}

class GlLightingTwins : public testing::GlTest {};

TEST_F(GlLightingTwins, ShadeProbeAgreesWithCpuOnADenseSweep) {
  // 128 normals x 8 lights x 4 views; the light and view sets include the
  // paper's light (perpendicular to an orthographic gaze along -z).
  const auto normals = lighting::testing::sphere_directions(128);
  auto lights = lighting::testing::sphere_directions(6);
  lights.push_back(glm::normalize(Vec3(1.0, 1.0, 0.0)));
  lights.push_back(Vec3(0.0, 0.0, 1.0));
  auto views = lighting::testing::sphere_directions(3);
  views.push_back(Vec3(0.0, 0.0, 1.0));
  std::vector<ShadeInput> inputs;
  for (const Vec3& n : normals) {
    for (const Vec3& l : lights) {
      for (const Vec3& v : views) inputs.push_back({glm::vec3(n), glm::vec3(l), glm::vec3(v)});
    }
  }
  ShadeProbe probe;
  for (const TwinCase& c : twin_cases()) {
    const std::vector<glm::vec4> gpu = probe.evaluate(c.params, inputs);
    ASSERT_EQ(gpu.size(), inputs.size());
    WorstError worst;
    for (size_t i = 0; i < inputs.size(); ++i) {
      // The CPU sees the float inputs the GPU saw, so only arithmetic differs.
      const Color cpu = lighting::shade(c.params, as_double(inputs[i].n), as_double(inputs[i].l), as_double(inputs[i].v));
      EXPECT_EQ(gpu[i].w, 1.0f) << c.label << " input " << i;
      worst.update(max_channel_error(Color(glm::vec3(gpu[i])), cpu), "input " + std::to_string(i) + " " +
                                                              describe("n", inputs[i].n) + " " +
                                                              describe("l", inputs[i].l) + " " +
                                                              describe("v", inputs[i].v));
    }
    std::printf("[sweep] %-24s worst %.3g at %s\n", c.label.c_str(), worst.error, worst.where.c_str());
    EXPECT_LE(worst.error, 1e-5) << c.label << " at " << worst.where;
  }
}

// A unit sphere drawn orthographically with the SIG98 light; the normal of
// every pixel comes from a render of the same pass with normal_probe.glsl.
struct SphereScene {
  models::Mesh mesh = models::uv_sphere(64, 32);
  SurfaceFrame frame;
  int size = 96;
  SphereScene() {
    scene::CameraSpec spec;
    spec.orthographic = true;
    frame.camera = scene::fit_camera(mesh.bounds(), spec, 1.0);
    frame.light_direction = scene::paper_light_direction(frame.camera);
  }
};

ImageF render(const SphereScene& scene, const GpuMesh& gpu, const Program& program, const AnyParams* params,
              scene::ColorFormat format) {
  RenderTarget target({scene.size, scene.size, format, scene::DepthFormat::d24, 1});
  target.bind_for_drawing();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (params) {
    draw_model(program, gpu, scene.frame, *params);
  } else {
    draw_surface(program, gpu, scene.frame);
  }
  return format == scene::ColorFormat::rgba8 ? to_float(target.read_8bit()) : target.read_float();
}

bool interior(const ImageF& normals, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int px = x + dx, py = y + dy;
      if (px < 0 || py < 0 || px >= normals.width || py >= normals.height) return false;
      if (normals.at(px, py, 3) != 1.0f) return false;
    }
  }
  return true;
}

TEST_F(GlLightingTwins, SphereThroughTheSurfacePassMatchesCpuAtEveryInteriorPixel) {
  const SphereScene scene;
  const GpuMesh gpu(scene.mesh);
  const Program normal_program = build_surface_program({"harness/render/shaders/normal_probe.glsl", false});
  const ImageF normals = render(scene, gpu, normal_program, nullptr, scene::ColorFormat::rgba32f);
  const Vec3 l = as_double(glm::vec3(scene.frame.light_direction));
  const Vec3 v = as_double(glm::vec3(-scene.frame.camera.gaze));
  int pixels = 0;
  for (const TwinCase& c : twin_cases()) {
    const Program program = build_model_program(c.params);
    for (scene::ColorFormat format : {scene::ColorFormat::rgba32f, scene::ColorFormat::rgba8}) {
      const ImageF image = render(scene, gpu, program, &c.params, format);
      WorstError worst;
      pixels = 0;
      for (int y = 0; y < scene.size; ++y) {
        for (int x = 0; x < scene.size; ++x) {
          if (!interior(normals, x, y)) continue;
          ++pixels;
          const Vec3 n(normals.at(x, y, 0), normals.at(x, y, 1), normals.at(x, y, 2));
          const Color cpu = lighting::shade(c.params, n, l, v);
          const Color got(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
          worst.update(max_channel_error(got, cpu), "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") " +
                                                        describe("n", glm::vec3(n)));
        }
      }
      // RGBA8: each stored value is rounded (0.5/255) and the CPU value is
      // not, plus float slack. The highlight pass of two_light is looser:
      // its lights pass is stored rounded, its source is rounded to 8 bits
      // before blending and the blend's result is rounded again: 1.5/255.
      const bool blended = lighting::model_needs(c.params).highlight_pass;
      const double bound = format == scene::ColorFormat::rgba8 ? (blended ? 1.5 : 1.0) / 255.0 : 1e-5;
      std::printf("[sphere %s] %-24s worst %.3g at %s\n", scene::to_string(format), c.label.c_str(), worst.error,
                  worst.where.c_str());
      EXPECT_LE(worst.error, bound) << c.label << " " << scene::to_string(format) << " at " << worst.where;
    }
  }
  // scene::fit_camera frames the bounding sphere of the bounding box (radius
  // sqrt(3) for the unit sphere) with a margin: the disc's radius in pixels
  // is size/2 / (margin*sqrt(3)); interior pixels lose about two rings.
  const double disc = scene.size / 2.0 / (scene::CameraSpec{}.margin * std::sqrt(3.0));
  EXPECT_GT(pixels, 0.9 * std::numbers::pi * (disc - 2.0) * (disc - 2.0));
}

TEST_F(GlLightingTwins, PerVertexPassGivesTheCpuValueOnConstantNormalQuads) {
  // With one normal at all vertices, Gouraud interpolation of equal colours
  // is exact, so every pixel must equal the CPU value at that normal.
  models::Mesh quad;
  quad.name = "quad";
  quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  // An orthographic view down -z slightly inside the quad, so it covers
  // every pixel.
  SurfaceFrame frame;
  frame.camera.orthographic = true;
  frame.camera.eye = glm::dvec3(0.0, 0.0, 2.0);
  frame.camera.gaze = glm::dvec3(0.0, 0.0, -1.0);
  frame.camera.view = glm::lookAt(frame.camera.eye, glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0));
  frame.camera.projection = glm::ortho(-0.9, 0.9, -0.9, 0.9, 0.1, 10.0);
  const Vec3 light = glm::normalize(Vec3(0.6, 0.7, 0.2));
  for (const TwinCase& c : twin_cases()) {
    const Program program = build_model_program(c.params, {.per_vertex = true});
    WorstError worst;
    for (const Vec3& n : lighting::testing::sphere_directions(12)) {
      quad.normals.assign(4, glm::vec3(n));
      const GpuMesh gpu(quad);
      frame.light_direction = light;
      RenderTarget target({8, 8, scene::ColorFormat::rgba32f, scene::DepthFormat::d24, 1});
      target.bind_for_drawing();
      glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      draw_model(program, gpu, frame, c.params);
      const ImageF image = target.read_float();
      const Color cpu = lighting::shade(c.params, as_double(glm::vec3(n)), as_double(glm::vec3(light)),
                                        as_double(glm::vec3(-frame.camera.gaze)));
      for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
          ASSERT_EQ(image.at(x, y, 3), 1.0f) << "quad does not cover pixel " << x << "," << y;
          const Color got(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
          worst.update(max_channel_error(got, cpu), describe("n", glm::vec3(n)));
        }
      }
    }
    std::printf("[per-vertex] %-24s worst %.3g at %s\n", c.label.c_str(), worst.error, worst.where.c_str());
    EXPECT_LE(worst.error, 1e-5) << c.label << " at " << worst.where;
  }
}

TEST_F(GlLightingTwins, TwoLightPerVertexErrorIsMeasurableAndWithinTheTessellationBound) {
  const SphereScene scene;
  const GpuMesh gpu(scene.mesh);
  lighting::TwoLightParams p;
  p.ks = 0.0;
  const AnyParams per_pixel = p;
  p.per_vertex = true;
  const AnyParams per_vertex = p;
  const ImageF a = render(scene, gpu, build_model_program(per_pixel), &per_pixel, scene::ColorFormat::rgba32f);
  const ImageF b = render(scene, gpu, build_model_program(per_vertex), &per_vertex, scene::ColorFormat::rgba32f);
  double worst = 0.0;
  for (int y = 0; y < scene.size; ++y) {
    for (int x = 0; x < scene.size; ++x) {
      if (a.at(x, y, 3) != 1.0f) continue;
      for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(double(a.at(x, y, ch)) - double(b.at(x, y, ch))));
    }
  }
  // Both are ambient + (w-c)/2 * x, linear in x; per vertex x is
  // interpolated, i.e. x = L * x_pixel with L the length of the
  // interpolated normal. Vertex normals of one triangle lie within
  // D = 2pi/64 + pi/32 of each other, so L >= cos(D) and the error is at
  // most max|w-c|/2 * (1 - cos D).
  const lighting::GoochParams g = lighting::as_gooch(p);
  const Color half = 0.5 * glm::abs(lighting::gooch_warm(g) - lighting::gooch_cool(g));
  const double spread = 2.0 * std::numbers::pi / 64.0 + std::numbers::pi / 32.0;
  const double bound = std::max({half.x, half.y, half.z}) * (1.0 - std::cos(spread));
  std::printf("[two_light] per-vertex vs per-pixel worst %.3g (bound %.3g)\n", worst, bound);
  EXPECT_GT(worst, 1e-4);
  EXPECT_LE(worst, bound + 1e-5);
}

// The face-normal fallback is compiled in only for meshes whose normals can
// vanish; where they cannot, leaving it out must change no pixel, in either
// projection. Per pixel the images are bit-identical; per vertex the variant
// without it skips dividing by the interpolated weight, which is 1 at every
// vertex but not always exactly 1 between them (perspective-correct
// interpolation rounds), so values may move by float rounding.
TEST_F(GlLightingTwins, LeavingOutTheFaceNormalFallbackChangesNoPixelWhereNormalsCannotVanish) {
  SphereScene scene;
  ASSERT_FALSE(models::interpolated_normals_can_vanish(scene.mesh));
  const GpuMesh gpu(scene.mesh);
  lighting::TwoLightParams two;
  two.per_vertex = true;
  const std::vector<AnyParams> models{lighting::GoochParams{}, lighting::PhongParams{}, AnyParams(two)};
  for (bool orthographic : {true, false}) {
    scene::CameraSpec spec;
    spec.orthographic = orthographic;
    scene.frame.camera = scene::fit_camera(scene.mesh.bounds(), spec, 1.0);
    scene.frame.light_direction = scene::paper_light_direction(scene.frame.camera);
    for (const AnyParams& params : models) {
      const std::string label =
          std::string(lighting::model_name(params)) + (orthographic ? ", orthographic" : ", perspective");
      const ImageF with = render(scene, gpu, build_model_program(params, {.face_normal_fallback = true}), &params,
                                 scene::ColorFormat::rgba32f);
      const ImageF without = render(scene, gpu, build_model_program(params, {.face_normal_fallback = false}), &params,
                                    scene::ColorFormat::rgba32f);
      ASSERT_EQ(with.pixels.size(), without.pixels.size());
      std::size_t differ = 0, covered = 0;
      double worst = 0.0;
      for (std::size_t i = 0; i < with.pixels.size(); ++i) {
        differ += with.pixels[i] != without.pixels[i];
        worst = std::max(worst, std::abs(double(with.pixels[i]) - double(without.pixels[i])));
      }
      for (int y = 0; y < scene.size; ++y) {
        for (int x = 0; x < scene.size; ++x) covered += with.at(x, y, 3) == 1.0f;
      }
      EXPECT_GT(covered, std::size_t(scene.size * scene.size / 8)) << label;  // the sphere is there
      if (lighting::model_needs(params).per_vertex) {
        EXPECT_LE(worst, 1e-6) << label << ": " << differ << " values differ";
      } else {
        EXPECT_EQ(differ, 0u) << label << ": worst " << worst;
      }
    }
  }
}

}  // namespace
}  // namespace gooch::render
