#version 330 core
// Per-vertex (Gouraud) stage of any lighting model, as the fixed-function
// pipeline of SIG98 section 6 evaluated its lights: the model file (aliased
// "MODEL") is shaded at each vertex and the colour interpolated. Same
// uniforms as surface.vert/surface.frag (camera-relative), so
// draw_surface() drives both.
#include "lighting/vectors.glsl"
#include "MODEL"
#include "harness/render/shaders/surface_view.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 u_model;            // translate(-eye) * model
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;  // projection * view * translate(eye)
uniform vec3 u_light_direction;  // unit, towards the light
uniform vec3 u_gaze;             // the view direction
uniform bool u_orthographic;

// The colour is interpolated premultiplied by a weight that is 0 at a vertex
// without a usable normal, so such a vertex does not drag its neighbours
// towards an arbitrary colour; where no vertex has one (weight 0), the
// fragment stage shades with the face normal.
out vec3 v_weighted_color;
out float v_weight;
out vec3 v_position;
out vec3 v_towards_eye;  // as surface.vert

void main() {
  vec4 relative = u_model * vec4(position, 1.0);
  vec3 m = u_normal_matrix * normal;
  float len2 = dot(m, m);
  v_weight = usable_length2(len2) ? 1.0 : 0.0;
  vec3 n = safe_normalize(m, vec3(0.0, 0.0, 1.0));
  v_towards_eye = u_orthographic ? -u_gaze : -relative.xyz;
  vec3 v = surface_view(v_towards_eye);
  v_weighted_color = v_weight * shade(n, u_light_direction, v);
  v_position = relative.xyz;
  gl_Position = u_view_projection * relative;
}
