#include "harness/render/lighting_binding.h"

#include <algorithm>
#include <map>
#include <string>

#include "harness/core/error.h"
#include "harness/render/shader_source.h"
#include "harness/render/uniforms.h"

namespace gooch::render {

using namespace gooch::gl;

namespace {

std::map<std::string, std::string> model_alias(const lighting::AnyParams& params) {
  return {{"MODEL", std::string(lighting::model_info(params).glsl_file)}};
}

}  // namespace

ModelProgramKey model_program_key(const lighting::AnyParams& params, const ModelProgramOptions& options) {
  ModelProgramKey key{std::string(lighting::model_info(params).glsl_file), options};
  key.options.per_vertex = options.per_vertex || lighting::model_needs(params).per_vertex;
  return key;
}

Program build_model_program(const lighting::AnyParams& params, const ModelProgramOptions& requested) {
  const lighting::ModelInfo& info = lighting::model_info(params);
  const ModelProgramOptions options = model_program_key(params, requested).options;
  const SurfaceVariant variant{std::string(info.glsl_file), options.srgb_output, options.face_normal_fallback};
  Program program = [&] {
    if (!options.per_vertex) return build_surface_program(variant);
    const std::vector<std::string> defines = surface_defines(variant);
    const auto aliases = model_alias(params);
    return Program({"surface_gouraud[" + std::string(info.glsl_file) + "]",
                    compose_shader("harness/render/shaders/surface_gouraud.vert", defines, aliases), "",
                    compose_shader("harness/render/shaders/surface_gouraud.frag", defines, aliases)});
  }();
  require_model_uniforms(program, params);
  return program;
}

void require_model_uniforms(const Program& program, const lighting::AnyParams& params) {
  const lighting::ModelInfo& info = lighting::model_info(params);
  const std::span<const std::string_view> cpu_only = lighting::cpu_only_fields(params);
  std::string missing;
  for (const std::string& field : lighting::field_names(params)) {
    if (std::find(cpu_only.begin(), cpu_only.end(), field) != cpu_only.end()) continue;
    const std::string uniform = std::string(info.uniform_block) + "." + field;
    if (!program.is_active(uniform)) missing += (missing.empty() ? "" : ", ") + uniform;
  }
  if (lighting::model_needs(params).stripe_table && !program.is_active("metal_stripes")) {
    missing += (missing.empty() ? "" : ", ") + std::string("metal_stripes");
  }
  if (!missing.empty()) {
    throw Error(ExitCode::internal, "program '" + program.name() + "' does not read " + missing + " of " +
                                        std::string(info.glsl_file) + ": a field of the " +
                                        std::string(info.name) + " parameters renamed on one side only?");
  }
}

void set_two_light_pass(const Program& program, const lighting::AnyParams& params, int pass) {
  if (std::holds_alternative<lighting::TwoLightParams>(params)) program.set("two_light_pass", pass);
}

int bind_model_params(const Program& program, const lighting::AnyParams& params) {
  program.use();
  const std::string block(lighting::model_info(params).uniform_block);
  std::visit([&](const auto& p) { set_params(program, block, p, lighting::cpu_only_fields(params)); }, params);
  int stripe_entries = 0;
  if (const auto* metal = std::get_if<lighting::MetalParams>(&params)) {
    const std::vector<double> table = lighting::metal_stripe_table(*metal);
    std::vector<float> values(table.begin(), table.end());
    program.set("metal_stripes", values.data(), int(values.size()));
    stripe_entries = int(values.size());
  }
  // The first surface pass wants the lights (1), or both terms (0) where no
  // highlight pass follows; draw_model switches to the highlight pass (2)
  // itself, the shade probe to both terms.
  set_two_light_pass(program, params, lighting::model_needs(params).highlight_pass ? 1 : 0);
  check_errors(("setting the parameters of " + program.name()).c_str());
  return stripe_entries;
}

ModelDraw draw_model(const Program& program, const GpuMesh& mesh, const SurfaceFrame& frame,
                     const lighting::AnyParams& params) {
  ModelDraw done;
  done.stripe_entries = bind_model_params(program, params);
  draw_surface(program, mesh, frame);
  ++done.mesh_draws;
  if (!lighting::model_needs(params).highlight_pass) return done;
  // draw_surface left every frame uniform set on the program; only the pass changes.
  program.set("two_light_pass", 2);
  draw_highlight_blend(mesh, frame);
  ++done.mesh_draws;
  program.set("two_light_pass", 1);
  check_errors(("drawing the highlight pass of " + program.name()).c_str());
  return done;
}

void draw_highlight_blend(const GpuMesh& mesh, const SurfaceFrame& frame) {
  glEnable(GL_DEPTH_TEST);
  // The same program gives the same depths (GLSL invariance within a
  // program); reversed depth (camera.h) flips the comparison.
  glDepthFunc(frame.camera.reversed_depth ? GL_GEQUAL : GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE_MINUS_DST_COLOR, GL_ONE);
  if (frame.cull_back_faces) glEnable(GL_CULL_FACE);  // as draw_surface: no back face can be seen
  mesh.draw();
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(frame.camera.reversed_depth ? GL_GREATER : GL_LESS);
}

}  // namespace gooch::render
