#include "harness/scene/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "harness/core/error.h"
#include "lighting/vectors.h"

namespace gooch::scene {

Camera fit_camera(const models::Bounds& bounds, const CameraSpec& spec, double aspect, double radius_override) {
  Camera c;
  c.orthographic = spec.orthographic;
  c.gaze = lighting::safe_normalize(spec.view_direction, glm::dvec3(0.0, 0.0, -1.0));
  glm::dvec3 up = spec.up;
  if (std::abs(glm::dot(lighting::safe_normalize(up), c.gaze)) > 0.999) up = glm::dvec3(0.0, 0.0, 1.0);
  if (std::abs(glm::dot(up, c.gaze)) > 0.999 * glm::length(up)) up = glm::dvec3(1.0, 0.0, 0.0);
  c.right = glm::normalize(glm::cross(c.gaze, up));
  c.up = glm::cross(c.right, c.gaze);

  const glm::dvec3 center = glm::dvec3(bounds.center());
  const double radius =
      std::max(1e-30, radius_override > 0.0 ? radius_override : double(bounds.radius())) * spec.margin;
  const double half_fov = 0.5 * spec.fov_y_degrees * 3.14159265358979323846 / 180.0;
  // Distance at which the sphere fits the narrower of the two view angles.
  const double fit = std::min(half_fov, std::atan(std::tan(half_fov) * aspect));
  const double distance = spec.orthographic ? 3.0 * radius : radius / std::sin(fit);
  c.eye = center - c.gaze * distance;
  c.view = glm::lookAt(c.eye, center, c.up);
  c.near_plane = std::max(distance - radius * 1.5, distance * 1e-3);
  c.far_plane = distance + radius * 1.5;
  if (spec.orthographic) {
    const double h = radius, w = radius;
    const double hx = aspect >= 1.0 ? w * aspect : w, hy = aspect >= 1.0 ? h : h / aspect;
    c.projection = glm::ortho(-hx, hx, -hy, hy, c.near_plane, c.far_plane);
  } else {
    c.projection = glm::perspective(2.0 * half_fov, aspect, c.near_plane, c.far_plane);
  }
  return c;
}

Camera with_reversed_depth(Camera camera) {
  if (camera.reversed_depth) return camera;
  glm::dmat4 flip(1.0);  // column-major: clip z' = -0.5*z + 0.5*w
  flip[2][2] = -0.5;
  flip[3][2] = 0.5;
  camera.projection = flip * camera.projection;
  camera.reversed_depth = true;
  return camera;
}

glm::dvec3 paper_light_direction(const Camera& camera) { return glm::normalize(camera.right + camera.up); }

}  // namespace gooch::scene
