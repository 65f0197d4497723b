#include "harness/render/fullscreen_draw.h"

#include <iterator>

namespace gooch::render {

using namespace gooch::gl;

void draw_fullscreen(const FullscreenDraw& d) {
  GLint program = 0, vertex_array = 0, texture = 0, active_texture = 0;
  GLint polygon_mode[2] = {GL_FILL, GL_FILL};
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
  glGetIntegerv(GL_POLYGON_MODE, polygon_mode);
  const GLenum switches[] = {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST,
                             GL_POLYGON_OFFSET_FILL};
  GLboolean was_enabled[std::size(switches)];
  for (std::size_t i = 0; i < std::size(switches); ++i) {
    was_enabled[i] = glIsEnabled(switches[i]);
    glDisable(switches[i]);
  }
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &texture);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.framebuffer);
  glViewport(0, 0, d.width, d.height);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, d.samples);
  d.program->use();
  d.program->set(d.sampler, 0);
  glBindVertexArray(d.vertex_array);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  // Names deleted while bound (a program deleted in use stays current) are not bound again.
  glBindVertexArray(glIsVertexArray(GLuint(vertex_array)) ? GLuint(vertex_array) : 0);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, glIsTexture(GLuint(texture)) ? GLuint(texture) : 0);
  glActiveTexture(GLenum(active_texture));
  glUseProgram(glIsProgram(GLuint(program)) ? GLuint(program) : 0);
  glPolygonMode(GL_FRONT_AND_BACK, GLenum(polygon_mode[0]));
  for (std::size_t i = 0; i < std::size(switches); ++i) {
    if (was_enabled[i]) {
      glEnable(switches[i]);
    } else {
      glDisable(switches[i]);
    }
  }
}

}  // namespace gooch::render
