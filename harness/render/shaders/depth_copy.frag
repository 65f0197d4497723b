#version 330 core
// The line pass's copy of the surface depth (harness/render/line_pass.h):
// each pixel's sample 0 of the multisample depth, which is the sample Mesa's
// depth blit keeps (u_simple_shaders.c, util_make_fs_blit_msaa_depth, run
// without per-sample shading), so the copy's values are the blit's.
uniform sampler2DMS u_depth_samples;

void main() { gl_FragDepth = texelFetch(u_depth_samples, ivec2(gl_FragCoord.xy), 0).r; }
