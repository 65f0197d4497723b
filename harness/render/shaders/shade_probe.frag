#version 330 core
// The shade probe (harness/render/shade_probe.h): one lighting model's GLSL
// shade() (aliased "MODEL") on inputs read from float textures, one texel a
// case, written to an RGBA32F target so that NaN and Inf survive to be
// counted. With GUARD_INPUTS every vector first goes through the guard the
// surface passes apply (safe_normalize, fallback +z; CPU twin: guarded_shade()
// in harness/stress/shading_inputs.h); without it the inputs are used as given.
#include "lighting/vectors.glsl"
#include "MODEL"

uniform sampler2D u_normals;
uniform sampler2D u_lights;
uniform sampler2D u_views;

out vec4 frag_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 n = texelFetch(u_normals, p, 0).xyz;
  vec3 l = texelFetch(u_lights, p, 0).xyz;
  vec3 v = texelFetch(u_views, p, 0).xyz;
#ifdef GUARD_INPUTS
  vec3 z = vec3(0.0, 0.0, 1.0);
  n = safe_normalize(n, z);
  l = safe_normalize(l, z);
  v = safe_normalize(v, z);
#endif
  frag_color = vec4(shade(n, l, v), 1.0);
}
