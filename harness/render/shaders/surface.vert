#version 330 core
// Shared vertex stage of every per-pixel lighting model: passes the
// world-space normal, the eye-relative position and the direction towards
// the eye on; the fragment stage renormalises. Camera-relative: u_model
// already has the eye at the origin (composed in double,
// harness/render/surface_pass.h), so no absolute world position is ever held
// in float.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 u_model;          // translate(-eye) * model
uniform mat3 u_normal_matrix;  // inverse transpose of the model's 3x3
uniform mat4 u_view_projection;  // projection * view * translate(eye)
uniform vec3 u_gaze;             // the view direction
uniform bool u_orthographic;

out vec3 v_normal;
out vec3 v_position;     // world orientation, relative to the eye
out vec3 v_towards_eye;  // -v_position, or -gaze for orthographic cameras

void main() {
  vec4 relative = u_model * vec4(position, 1.0);
  v_position = relative.xyz;
  v_towards_eye = u_orthographic ? -u_gaze : -relative.xyz;
  v_normal = u_normal_matrix * normal;
  gl_Position = u_view_projection * relative;
}
