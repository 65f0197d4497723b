#include "harness/render/shade_probe.h"

#include <algorithm>

#include "harness/core/error.h"
#include "harness/render/lighting_binding.h"
#include "harness/render/render_target.h"
#include "harness/render/shader_source.h"

namespace gooch::render {

using namespace gooch::gl;

ShadeProbe::ShadeProbe() {
  for (gl::Texture& t : textures_) t = gl::Texture::create();
  vao_ = gl::VertexArray::create();
  check_errors("creating the shade probe");
}

const Program& ShadeProbe::program(const lighting::AnyParams& params, ProbeInputs mode) {
  const lighting::ModelInfo& info = lighting::model_info(params);
  const bool guarded = mode == ProbeInputs::guarded;
  const std::string name = std::string(guarded ? "shade_probe_guarded[" : "shade_probe[") +
                           std::string(info.glsl_file) + "]";
  auto it = programs_.find(name);
  if (it == programs_.end()) {
    const std::map<std::string, std::string> aliases{{"MODEL", std::string(info.glsl_file)}};
    std::vector<std::string> defines;
    if (guarded) defines.emplace_back("GUARD_INPUTS");
    Program built({name, compose_shader("harness/render/shaders/shade_probe.vert"), "",
                   compose_shader("harness/render/shaders/shade_probe.frag", defines, aliases)});
    require_model_uniforms(built, params);
    it = programs_.emplace(name, std::move(built)).first;
  }
  return it->second;
}

std::vector<glm::vec4> ShadeProbe::evaluate(const lighting::AnyParams& params, std::span<const ShadeInput> inputs,
                                            ProbeInputs mode) {
  const Program& prog = program(params, mode);
  bind_model_params(prog, params);
  set_two_light_pass(prog, params, 0);  // both terms in one evaluation, as the CPU twin
  if (inputs.empty()) return {};

  const int count = int(inputs.size());
  const int width = std::min(count, 1024);
  const int height = (count + width - 1) / width;
  const std::size_t texels = std::size_t(width) * std::size_t(height);
  std::vector<glm::vec4> values[3];
  for (auto& v : values) v.assign(texels, glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    values[0][i] = glm::vec4(inputs[i].n, 0.0f);
    values[1][i] = glm::vec4(inputs[i].l, 0.0f);
    values[2][i] = glm::vec4(inputs[i].v, 0.0f);
  }
  const char* samplers[3] = {"u_normals", "u_lights", "u_views"};
  for (int t = 0; t < 3; ++t) {
    glActiveTexture(GLenum(GL_TEXTURE0 + t));
    glBindTexture(GL_TEXTURE_2D, textures_[t].id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, values[t].data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    prog.set_if_active(samplers[t], t);  // a model that ignores v (Lambert) leaves u_views unread
  }
  check_errors("uploading the shade probe inputs");

  const RenderTarget target({width, height, scene::ColorFormat::rgba32f, scene::DepthFormat::none, 1});
  target.bind_for_drawing();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  check_errors(("drawing " + prog.name()).c_str());
  const ImageF image = target.read_float();
  for (int t = 2; t >= 0; --t) {
    glActiveTexture(GLenum(GL_TEXTURE0 + t));
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  // Readback is top-left; input texel (x, y) is GL row y from the bottom.
  std::vector<glm::vec4> out(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const int x = int(i % std::size_t(width)), y = height - 1 - int(i / std::size_t(width));
    out[i] = {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2), image.at(x, y, 3)};
  }
  return out;
}

}  // namespace gooch::render
