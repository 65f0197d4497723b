#pragma once
// Cameras fitted to a model's bounds, and the paper's default light: "up and
// to the right of the view, perpendicular to the gaze direction" (SIG98
// section 4.1), so that l.n spans [-1, 1] over the visible surface.

#include <glm/glm.hpp>

#include "models/mesh.h"

namespace gooch::scene {

struct CameraSpec {
  glm::dvec3 view_direction{0.0, 0.0, -1.0};  // the gaze, from the eye towards the model
  glm::dvec3 up{0.0, 1.0, 0.0};
  bool orthographic = false;
  double fov_y_degrees = 30.0;  // perspective only
  double margin = 1.08;         // fitted view is this much larger than the bounding sphere

  bool operator==(const CameraSpec&) const = default;
  // Every field, once (hashes of a case go through it: harness/core/fields.h).
  template <typename F>
  void visit(F&& f) const {
    f("view_direction", view_direction);
    f("up", up);
    f("orthographic", orthographic);
    f("fov_y_degrees", fov_y_degrees);
    f("margin", margin);
  }
};

struct Camera {
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  glm::dvec3 eye{0.0};
  glm::dvec3 gaze{0.0, 0.0, -1.0};  // unit
  glm::dvec3 right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};
  bool orthographic = false;
  double near_plane = 0.1, far_plane = 10.0;
  // Reversed depth: `projection` maps the near plane to window depth 1 and
  // the far plane to 0 under glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE),
  // for a float depth buffer cleared to 0 and tested with GL_GREATER (see
  // with_reversed_depth). False: the usual GL convention.
  bool reversed_depth = false;
};

// Fits a sphere around the centre of `bounds` into the view at `aspect`
// (width/height): of `radius` when given (e.g. the farthest vertex, which
// frames a model tighter than its box), else the box's circumscribed sphere.
Camera fit_camera(const models::Bounds& bounds, const CameraSpec& spec, double aspect, double radius = -1.0);

// The camera with reversed depth. Float depth has its precision near 0, and
// perspective depth crowds towards 1 at a distance; reversing puts the two
// together, so near/far ratios of 1e6 still resolve. The new clip z is
// 0.5*(w - z): with clip control ZERO_TO_ONE the window depth is
// 1 - (z_ndc + 1)/2, i.e. near -> 1, far -> 0. The product is formed in
// double here, so its z row (n/(f-n), f*n/(f-n) for a perspective camera)
// reaches the shader without the cancellation the shader would suffer.
Camera with_reversed_depth(Camera camera);

// The SIG98 light: unit vector towards the light, up-right in the view and
// perpendicular to the gaze.
glm::dvec3 paper_light_direction(const Camera& camera);

}  // namespace gooch::scene
