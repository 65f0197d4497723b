#pragma once
// The shading pass: draws a mesh with one lighting model's GLSL twin into
// the bound render target, depth-tested.
//
// Camera-relative transforms: the matrices are composed in double on the
// CPU and only eye-relative ones are sent as float: u_model is
// translate(-eye) * model (world orientation, the eye at the origin) and
// u_view_projection is projection * view * translate(eye), a rotation and
// the projection. A model 1e6 units from the origin is then as precise as
// one at the origin: float never holds a world position, whose ulp at 1e6
// (0.06) would be far coarser than the model. Shading stays in world
// orientation (normals, light and gaze as before), with v from the
// eye-relative position.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "harness/scene/camera.h"
#include "harness/render/gpu_mesh.h"
#include "models/mesh.h"
#include "harness/render/program.h"

namespace gooch::render {

struct SurfaceVariant {
  std::string model_file;  // e.g. "lighting/lambert.glsl"
  bool srgb_output = false;
  // Shade a vanishing interpolated normal with the face normal (see
  // surface_normal.glsl). Leave it on unless the mesh is known not to need
  // it: !models::interpolated_normals_can_vanish(mesh).
  bool face_normal_fallback = true;
};

// The preprocessor defines the variant's options set in its shaders
// (SRGB_OUTPUT, FACE_NORMAL_FALLBACK); the Gouraud programs
// (lighting_binding.h) take the same.
std::vector<std::string> surface_defines(const SurfaceVariant& variant);

// Builds the program of a per-pixel surface variant.
Program build_surface_program(const SurfaceVariant& variant);

struct SurfaceFrame {
  glm::dmat4 model{1.0};
  scene::Camera camera;
  glm::dvec3 light_direction{0.0, 0.0, 1.0};  // unit, towards the light (world space)
  // Back faces culled in the surface passes: only where none can be seen
  // (a closed mesh wound outward, seen from outside its box, an unmirrored
  // model matrix: back_faces_hidden), so the image is the same while
  // llvmpipe sets up and rasterises half the triangles (a 5.1M-triangle
  // closed mesh: README, "CAD-sized meshes").
  bool cull_back_faces = false;
};

// Whether no back face of a mesh can be seen in a frame: the mesh is closed
// and consistently wound outward (`closed_outward`: MeshSanity's
// orientation_known() and not wound_inward()), its whole bounding box lies
// beyond the near plane (every ray, perspective or orthographic, starts
// outside the surface and no clipped hole opens it; a front face hides the
// back faces behind it, and the far plane clips those no sooner than it),
// and `model` does not mirror (a mirror turns outward faces clockwise on
// screen).
bool back_faces_hidden(bool closed_outward, const models::Bounds& object_bounds, const glm::dmat4& model,
                       const scene::Camera& camera);
// Why back faces may be seen (the first of back_faces_hidden's conditions
// that fails: "the mesh is not closed and wound outward", "the model
// transform mirrors it", "its bounding box crosses the near plane"), or ""
// where back_faces_hidden is true: `gooch render --explain` says it.
std::string back_faces_seen_reason(bool closed_outward, const models::Bounds& object_bounds, const glm::dmat4& model,
                                   const scene::Camera& camera);

// Sets the frame's uniforms on `program` (in use) and draws the mesh. A
// camera with reversed_depth draws with clip control ZERO_TO_ONE and
// GL_GREATER (the caller clears depth to 0, preferably of a d32f target);
// any other camera restores the GL default (NEGATIVE_ONE_TO_ONE, GL_LESS).
// Throws gooch::Error(ExitCode::unsupported) for a reversed-depth camera
// where reversed_depth_available() is false.
void draw_surface(const Program& program, const GpuMesh& mesh, const SurfaceFrame& frame);

// Whether the current context has glClipControl (GL 4.5 or
// ARB_clip_control), which reversed depth needs.
bool reversed_depth_available();
// Sets clip control for the convention: ZERO_TO_ONE when reversed, the GL
// default otherwise (a no-op where clip control is unavailable and not needed).
void apply_depth_convention(bool reversed);

}  // namespace gooch::render
