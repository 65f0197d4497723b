#version 330 core
// The MSAA resolve as a draw (harness/render/render_target.h): the mean of
// a pixel's SAMPLES samples (a define: the loop unrolls to fetches of
// constant samples), summed in sample order from zero and then scaled by
// 1/n, the very operations of Mesa's resolve blit (u_simple_shaders.c,
// util_make_fs_msaa_resolve), so the resolved bytes are the blit's.
uniform sampler2DMS u_samples;
out vec4 color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < SAMPLES; ++i) sum += texelFetch(u_samples, pixel, i);
  color = sum * (1.0 / float(SAMPLES));
}
