#include "harness/render/surface_pass.h"

#include <glm/gtc/matrix_transform.hpp>

#include "harness/core/error.h"
#include "harness/render/shader_source.h"

namespace gooch::render {

using namespace gooch::gl;

namespace {

// glClipControl is core in GL 4.5 (and GL_ARB_clip_control before it). The
// pointer comes from the current context's table; an older context must also
// list the extension, since GetProcAddress may return a stub for anything.
PFNGLCLIPCONTROLPROC clip_control_function() {
  if (!glClipControl) return nullptr;
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor >= 45) return glClipControl;
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (name && std::string(name) == "GL_ARB_clip_control") return glClipControl;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> surface_defines(const SurfaceVariant& variant) {
  std::vector<std::string> defines;
  if (variant.srgb_output) defines.emplace_back("SRGB_OUTPUT");
  if (variant.face_normal_fallback) defines.emplace_back("FACE_NORMAL_FALLBACK");
  return defines;
}

Program build_surface_program(const SurfaceVariant& variant) {
  const std::vector<std::string> defines = surface_defines(variant);
  const std::map<std::string, std::string> aliases{{"MODEL", variant.model_file}};
  return Program({"surface[" + variant.model_file + "]", compose_shader("harness/render/shaders/surface.vert"), "",
                  compose_shader("harness/render/shaders/surface.frag", defines, aliases)});
}

std::string back_faces_seen_reason(bool closed_outward, const models::Bounds& object_bounds, const glm::dmat4& model,
                                   const scene::Camera& camera) {
  if (!closed_outward) return "the mesh is not closed and wound outward";
  // A zero determinant (a flattened model) is refused with the mirrors.
  if (!(glm::determinant(glm::dmat3(model)) > 0.0)) return "the model transform mirrors it";
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner((i & 1) ? object_bounds.max.x : object_bounds.min.x,
                            (i & 2) ? object_bounds.max.y : object_bounds.min.y,
                            (i & 4) ? object_bounds.max.z : object_bounds.min.z);
    // View space looks down -z: in front of the near plane is z < -near.
    if (!((camera.view * model * glm::dvec4(corner, 1.0)).z < -camera.near_plane)) {
      return "its bounding box crosses the near plane";
    }
  }
  return "";
}

bool back_faces_hidden(bool closed_outward, const models::Bounds& object_bounds, const glm::dmat4& model,
                       const scene::Camera& camera) {
  return back_faces_seen_reason(closed_outward, object_bounds, model, camera).empty();
}

bool reversed_depth_available() { return clip_control_function() != nullptr; }

void apply_depth_convention(bool reversed) {
  const PFNGLCLIPCONTROLPROC clip_control = clip_control_function();
  if (!clip_control) {
    if (reversed) {
      throw Error(ExitCode::unsupported, "reversed depth needs glClipControl (GL 4.5 or GL_ARB_clip_control)");
    }
    return;
  }
  clip_control(GL_LOWER_LEFT, reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
  check_errors("glClipControl");
}

void draw_surface(const Program& program, const GpuMesh& mesh, const SurfaceFrame& frame) {
  program.use();
  // Camera-relative (see the header): the world is moved so the eye sits at
  // the origin, in double, before anything becomes float; what is left of
  // the view is a rotation. Shading stays in world orientation.
  const glm::dmat4 to_eye_origin = glm::translate(glm::dmat4(1.0), -frame.camera.eye);
  program.set("u_model", glm::mat4(to_eye_origin * frame.model));
  // The bench's constant-colour floor reads no normal.
  program.set_if_active("u_normal_matrix", glm::mat3(glm::transpose(glm::inverse(glm::dmat3(frame.model)))));
  program.set("u_view_projection",
              glm::mat4(frame.camera.projection * frame.camera.view * glm::translate(glm::dmat4(1.0), frame.camera.eye)));
  // What a variant may not read either: the light (the normal probe) and the view
  // (a model that ignores v lets the compiler drop the eye direction).
  program.set_if_active("u_light_direction", glm::vec3(frame.light_direction));
  program.set_if_active("u_gaze", glm::vec3(frame.camera.gaze));
  program.set_if_active("u_orthographic", frame.camera.orthographic);
  apply_depth_convention(frame.camera.reversed_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(frame.camera.reversed_depth ? GL_GREATER : GL_LESS);
  if (frame.cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  }
  mesh.draw();
  glDisable(GL_CULL_FACE);
  check_errors(("drawing " + program.name()).c_str());
}

}  // namespace gooch::render
