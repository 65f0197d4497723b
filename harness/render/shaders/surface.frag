#version 330 core
// Shared fragment stage of every per-pixel lighting model: the model file
// (aliased as "MODEL" by the renderer) defines vec3 shade(n, l, v).
//
// Kept lean for llvmpipe, the renderer of CI: Mesa 22.3 loads every uniform
// a fragment shader reads through a bounds-checked 8-lane gather (the lane 0
// of a fragment batch may be inactive, gallivm/lp_bld_nir_soa.c
// invocation_0_must_be_active), while interpolated inputs cost almost
// nothing (measured with `gooch bench`). So the camera reaches this stage as
// the interpolated v_towards_eye, and the face-normal fallback (a cross
// product and a normalisation a pixel) is compiled in only for meshes that
// need it (FACE_NORMAL_FALLBACK).
#include "lighting/vectors.glsl"
#include "MODEL"
#include "harness/render/shaders/surface_normal.glsl"

in vec3 v_normal;
in vec3 v_towards_eye;
#ifdef FACE_NORMAL_FALLBACK
in vec3 v_position;
#endif

uniform vec3 u_light_direction;  // unit, towards the light

out vec4 frag_color;

// Display values by default, as the paper shades them; SRGB_OUTPUT encodes
// linear shading with the sRGB transfer function (IEC 61966-2-1).
vec3 encode_output(vec3 c) {
#ifdef SRGB_OUTPUT
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
#else
  return c;
#endif
}

void main() {
  vec3 v = surface_view(v_towards_eye);
#ifdef FACE_NORMAL_FALLBACK
  vec3 n = surface_normal(v_normal, v_position, v);
#else
  vec3 n = safe_normalize(v_normal, v);  // never taken: the mesh's normals cannot vanish
#endif
  frag_color = vec4(encode_output(shade(n, u_light_direction, v)), 1.0);
}
