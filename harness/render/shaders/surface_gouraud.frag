#version 330 core
// Per-vertex (Gouraud) fragment stage: writes the interpolated colour, or
// shades with the face normal where no vertex had a usable normal (see
// surface_gouraud.vert).
#include "harness/render/shaders/output_encoding.glsl"
#include "lighting/vectors.glsl"
#include "MODEL"
#include "harness/render/shaders/surface_normal.glsl"

in vec3 v_weighted_color;
in float v_weight;
#ifdef FACE_NORMAL_FALLBACK
in vec3 v_position;
in vec3 v_towards_eye;

uniform vec3 u_light_direction;
#endif

out vec4 frag_color;

void main() {
#ifdef FACE_NORMAL_FALLBACK
  // Derivatives outside the branch: dFdx is undefined in non-uniform control flow.
  vec3 v = surface_view(v_towards_eye);
  vec3 face = surface_normal(vec3(0.0), v_position, v);
  vec3 c = v_weight > 1e-6 ? v_weighted_color / v_weight : shade(face, u_light_direction, v);
#else
  // Every vertex normal is usable (the mesh's normals cannot vanish), so
  // every vertex has weight 1 and the colour needs no division.
  vec3 c = v_weighted_color;
#endif
  frag_color = vec4(encode_output(c), 1.0);
}
