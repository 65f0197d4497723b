#version 400 core
// Capsule coverage and segment-point visibility of an edge line (see
// harness/render/line_pass.h for both rules and why).
flat in vec2 g_start;
flat in vec2 g_end;
flat in float g_start_depth;
flat in float g_end_depth;

uniform float u_half_width;   // pixels
uniform vec3 u_color;
uniform bool u_depth_test;
#ifdef GOOCH_DEPTH_MULTISAMPLE
uniform sampler2DMS u_depth;  // the surface's multisample window depth, read at sample 0
#else
uniform sampler2D u_depth;    // the surface's window depth, one texel a pixel
#endif
uniform bool u_orthographic;
uniform float u_near;
uniform float u_far;
uniform float u_bias;         // linear view depth units

out vec4 frag_color;

float linear_depth(float window_depth) {
  if (u_orthographic) return u_near + window_depth * (u_far - u_near);
  float z = window_depth * 2.0 - 1.0;
  return 2.0 * u_near * u_far / (u_far + u_near - z * (u_far - u_near));
}

void main() {
  // gl_SamplePosition turns on per-sample shading: the test is made at each
  // sample point (the pixel centre without MSAA). GL 3.3 has no per-sample
  // shading (softpipe): there the pass runs only single-sampled
  // (line_pass.h), where the one sample is the pixel centre.
#ifdef GOOCH_PIXEL_CENTRE_ONLY
  vec2 p = floor(gl_FragCoord.xy) + vec2(0.5);
#else
  vec2 p = floor(gl_FragCoord.xy) + gl_SamplePosition;
#endif
  vec2 d = g_end - g_start;
  float len2 = dot(d, d);
  float s = len2 > 0.0 ? clamp(dot(p - g_start, d) / len2, 0.0, 1.0) : 0.0;
  vec2 nearest = g_start + s * d;
  if (distance(p, nearest) > u_half_width) discard;
  if (u_depth_test) {
    float line_depth = linear_depth(mix(g_start_depth, g_end_depth, s));
#ifdef GOOCH_DEPTH_MULTISAMPLE
    ivec2 size = textureSize(u_depth);
#else
    ivec2 size = textureSize(u_depth, 0);
#endif
    ivec2 centre = ivec2(floor(nearest));
    float farthest = 0.0;
    for (int y = -1; y <= 1; ++y) {
      for (int x = -1; x <= 1; ++x) {
        ivec2 texel = clamp(centre + ivec2(x, y), ivec2(0), size - 1);
        farthest = max(farthest, texelFetch(u_depth, texel, 0).r);
      }
    }
    if (line_depth - u_bias > linear_depth(farthest)) discard;
  }
  frag_color = vec4(u_color, 1.0);
}
