#include "harness/render/lighting_binding.h"

#include <algorithm>
#include <map>
#include <string>

#include "harness/core/error.h"
#include "harness/render/render_target.h"
#include "harness/render/shader_source.h"
#include "harness/render/uniforms.h"

namespace gooch::render {

using namespace gooch::gl;

namespace {

std::map<std::string, std::string> model_alias(const lighting::AnyParams& params) {
  return {{"MODEL", std::string(lighting::model_info(params).glsl_file)}};
}

// A float RGB texture of `values`, width x height texels (rows from GL's
// bottom row up), sampled with texelFetch only.
GLuint upload_texture(const std::vector<glm::vec3>& values, int width, int height) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, width, height, 0, GL_RGB, GL_FLOAT, values.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  check_errors("glTexImage2D (shade probe inputs)");
  return texture;
}

}  // namespace

Program build_model_program(const lighting::AnyParams& params, const ModelProgramOptions& options) {
  const lighting::ModelInfo& info = lighting::model_info(params);
  const SurfaceVariant variant{std::string(info.glsl_file), options.srgb_output, options.face_normal_fallback};
  if (!options.per_vertex && !lighting::model_needs(params).per_vertex) return build_surface_program(variant);
  const std::vector<std::string> defines = surface_defines(variant);
  const auto aliases = model_alias(params);
  return Program({"surface_gouraud[" + std::string(info.glsl_file) + "]",
                  compose_shader("harness/render/shaders/surface_gouraud.vert", defines, aliases), "",
                  compose_shader("harness/render/shaders/surface_gouraud.frag", defines, aliases)});
}

void bind_model_params(const Program& program, const lighting::AnyParams& params) {
  program.use();
  const std::string block(lighting::model_info(params).uniform_block);
  std::visit([&](const auto& p) { set_params(program, block, p); }, params);
  if (const auto* metal = std::get_if<lighting::MetalParams>(&params)) {
    const std::vector<double> table = lighting::metal_stripe_table(*metal);
    std::vector<float> values(table.begin(), table.end());
    program.set("metal_stripes", values.data(), int(values.size()));
  }
  // The probe and the first surface pass want the lights (1) or both terms
  // (0); draw_model switches to the highlight pass (2) itself.
  program.set("two_light_pass", lighting::model_needs(params).highlight_pass ? 1 : 0);
  check_errors(("setting the parameters of " + program.name()).c_str());
}

void draw_model(const Program& program, const GpuMesh& mesh, const SurfaceFrame& frame,
                const lighting::AnyParams& params) {
  bind_model_params(program, params);
  draw_surface(program, mesh, frame);
  if (!lighting::model_needs(params).highlight_pass) return;
  // draw_surface left every frame uniform set on the program; only the pass changes.
  program.set("two_light_pass", 2);
  glEnable(GL_DEPTH_TEST);
  // The same program gives the same depths (GLSL invariance within a
  // program); reversed depth (camera.h) flips the comparison.
  glDepthFunc(frame.camera.reversed_depth ? GL_GEQUAL : GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE_MINUS_DST_COLOR, GL_ONE);
  mesh.draw();
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(frame.camera.reversed_depth ? GL_GREATER : GL_LESS);
  program.set("two_light_pass", 1);
  check_errors(("drawing the highlight pass of " + program.name()).c_str());
}

std::vector<glm::vec3> shade_on_gpu(const lighting::AnyParams& params, std::span<const ShadeInput> inputs) {
  if (inputs.empty()) return {};
  const int count = int(inputs.size());
  const int width = std::min(count, 256);
  const int height = (count + width - 1) / width;
  std::vector<glm::vec3> normals(size_t(width) * size_t(height), glm::vec3(0.0f, 0.0f, 1.0f));
  std::vector<glm::vec3> lights = normals, views = normals;
  for (size_t i = 0; i < inputs.size(); ++i) {
    normals[i] = inputs[i].n;
    lights[i] = inputs[i].l;
    views[i] = inputs[i].v;
  }

  const auto aliases = model_alias(params);
  const Program program({"shade_probe[" + std::string(lighting::model_info(params).glsl_file) + "]",
                         compose_shader("harness/render/shaders/shade_probe.vert"), "",
                         compose_shader("harness/render/shaders/shade_probe.frag", {}, aliases)});
  bind_model_params(program, params);
  program.set("two_light_pass", 0);

  RenderTarget target({width, height, scene::ColorFormat::rgba32f, scene::DepthFormat::none, 1});
  const GLuint textures[3] = {upload_texture(normals, width, height), upload_texture(lights, width, height),
                              upload_texture(views, width, height)};
  const char* samplers[3] = {"u_normals", "u_lights", "u_views"};
  for (int i = 0; i < 3; ++i) {
    glActiveTexture(GLenum(GL_TEXTURE0 + i));
    glBindTexture(GL_TEXTURE_2D, textures[i]);
    program.set(samplers[i], i);
  }
  // Core profiles draw only with a vertex array bound, even an empty one.
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  target.bind_for_drawing();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  check_errors(("drawing " + program.name()).c_str());
  const ImageF image = target.read_float();
  glDeleteVertexArrays(1, &vao);
  glDeleteTextures(3, textures);
  glActiveTexture(GL_TEXTURE0);

  // Readback is top-left; texel (x, y) of the inputs is GL row y from the bottom.
  std::vector<glm::vec3> out(inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    const int x = int(i) % width, y = height - 1 - int(i) / width;
    out[i] = {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
  }
  return out;
}

}  // namespace gooch::render
