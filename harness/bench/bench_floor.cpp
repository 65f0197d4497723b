#include "harness/bench/bench_floor.h"

#include "harness/gl/gl.h"
#include "harness/render/shader_source.h"
#include "harness/render/surface_pass.h"
#include "harness/runner/case_renderer.h"

namespace gooch::bench {

using namespace gooch::gl;

namespace {

void clear(const render::RenderTarget& t, const suite::CaseSpec& spec) {
  t.bind_for_drawing();
  glDisable(GL_BLEND);
  glClearColor(float(spec.background.x), float(spec.background.y), float(spec.background.z),
               float(spec.background.w));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

}  // namespace

FloorRenderer::FloorRenderer()
    : constant_({"bench_constant", render::compose_shader("harness/render/shaders/surface.vert"), "",
                 render::compose_shader("harness/bench/constant.frag")}) {}

std::function<void()> FloorRenderer::constant_frame(const suite::CaseSpec& spec, const models::Mesh& mesh) {
  const render::GpuMesh& gpu = upload(spec.model, mesh);
  render::RenderTarget& t = target(spec);
  const runner::CaseView view = runner::case_view(spec, mesh);
  render::SurfaceFrame frame;
  frame.model = view.model;
  frame.camera = view.camera;
  frame.light_direction = view.light;
  // Back faces culled as the case renderer culls them, or the floor would
  // rasterise twice the triangles the case does.
  frame.cull_back_faces = render::back_faces_hidden(mesh.closed_outward, mesh.bounds(), view.model, view.camera);
  const bool second_pass = runner::plan_case(spec).highlight_pass;
  return [this, &gpu, &t, spec, frame, second_pass] {
    clear(t, spec);
    constant_.use();
    constant_.set("u_color", glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    render::draw_surface(constant_, gpu, frame);
    if (second_pass) {
      // draw_model's highlight pass, the same calls.
      constant_.set("u_color", glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
      render::draw_highlight_blend(gpu, frame);
    }
    const ImageF image = t.read_float();
    check_errors("constant-colour floor frame");
  };
}

std::function<void()> FloorRenderer::clear_frame(const suite::CaseSpec& spec) {
  render::RenderTarget& t = target(spec);
  return [&t, spec] {
    clear(t, spec);
    const ImageF image = t.read_float();
    check_errors("clear-only floor frame");
  };
}

const render::GpuMesh& FloorRenderer::upload(const suite::ModelSpec& model, const models::Mesh& mesh) {
  auto& slot = meshes_[model.describe()];
  if (!slot) slot = std::make_unique<render::GpuMesh>(mesh);
  return *slot;
}

render::RenderTarget& FloorRenderer::target(const suite::CaseSpec& spec) {
  // The target the case renders into, as its render plan allocates it.
  const scene::TargetSpec want = runner::plan_case(spec).target;
  if (!target_ || target_->spec() != want) {
    target_.reset();
    target_ = std::make_unique<render::RenderTarget>(want);
  }
  return *target_;
}

}  // namespace gooch::bench
