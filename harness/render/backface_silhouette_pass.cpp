#include "harness/render/backface_silhouette_pass.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "harness/core/error.h"
#include "harness/render/shader_source.h"

namespace gooch::render {

using namespace gooch::gl;

LineWidthLimits query_line_width_limits() {
  LineWidthLimits l;
  GLfloat range[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  l.aliased_min = range[0], l.aliased_max = range[1];
  range[0] = range[1] = 1.0f;
  glGetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, range);
  l.smooth_min = range[0], l.smooth_max = range[1];
  check_errors("glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, GL_SMOOTH_LINE_WIDTH_RANGE)");
  return l;
}

float drawn_line_width(float requested, const LineWidthLimits& limits, int samples) {
  if (samples <= 1) {
    const float rounded = std::max(1.0f, std::round(requested));
    return std::clamp(rounded, limits.aliased_min, limits.aliased_max);
  }
  return std::clamp(requested, limits.smooth_min, limits.smooth_max);
}

float BackfaceSilhouettePass::offset_factor(scene::SilhouetteMethod method, float width) {
  switch (method) {
    case scene::SilhouetteMethod::backface_lines: return -0.5f * width;
    case scene::SilhouetteMethod::backface_offset: return -3.0f * width;
    case scene::SilhouetteMethod::exact: break;
  }
  return 0.0f;
}

BackfaceSilhouettePass::BackfaceSilhouettePass()
    : program_({"backface_silhouettes", compose_shader("harness/render/shaders/backface.vert"), "",
                compose_shader("harness/render/shaders/backface.frag")}) {}

int BackfaceSilhouettePass::draw(const GpuMesh& mesh, const SurfaceFrame& frame, const scene::TargetSpec& target,
                                 const BackfaceStyle& style) const {
  if (style.method == scene::SilhouetteMethod::exact) {
    throw Error(ExitCode::internal, "backface silhouette pass asked to draw the exact method");
  }
  if (style.width <= 0.0f) return 0;
  program_.use();
  const glm::dmat4 to_eye_origin = glm::translate(glm::dmat4(1.0), -frame.camera.eye);
  program_.set("u_model", glm::mat4(to_eye_origin * frame.model));
  program_.set("u_view_projection", glm::mat4(frame.camera.projection * frame.camera.view *
                                              glm::translate(glm::dmat4(1.0), frame.camera.eye)));
  program_.set("u_color", style.color);
  glViewport(0, 0, target.width, target.height);

  const bool reversed = frame.camera.reversed_depth;
  apply_depth_convention(reversed);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(reversed ? GL_GEQUAL : GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);  // counter-clockwise is front (GL's default), as every mesh here winds outward faces
  const float factor = offset_factor(style.method, style.width) * (reversed ? -1.0f : 1.0f);
  const float units = reversed ? 1.0f : -1.0f;
  const bool lines = style.method == scene::SilhouetteMethod::backface_lines;
  const GLenum offset_mode = lines ? GL_POLYGON_OFFSET_LINE : GL_POLYGON_OFFSET_FILL;
  glEnable(offset_mode);
  glPolygonOffset(factor, units);
  if (lines) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(style.width);
  }
  mesh.draw();

  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glLineWidth(1.0f);
  glPolygonOffset(0.0f, 0.0f);
  glDisable(offset_mode);
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  check_errors(lines ? "drawing back faces as lines (backface_lines)" : "drawing offset back faces (backface_offset)");
  return 1;
}

}  // namespace gooch::render
