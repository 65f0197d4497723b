#pragma once
// The offscreen render target: a framebuffer object with a colour and an
// optional depth attachment, multisampled or not. With samples > 1 drawing
// goes to multisample colour and depth textures, and resolve()
// draws the mean of each pixel's samples into a single-sample framebuffer (a
// box filter over the samples, which is what the ground truth's
// supersampling imitates); readback always reads the resolved image, flipped
// to a top-left origin.
//
// Why a draw and not glBlitFramebuffer: Mesa's resolve blit compiles its
// shader on first use in every process (llvmpipe keeps no disk cache of
// its blitter's shaders: 26-50 ms of each paper suite check), while this
// program comes from the shader cache; it does the blit's arithmetic, so
// the bytes are the same (tested against the blit,
// tests/harness/render/render_target_test.cpp).

#include <optional>

#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"
#include "harness/image/image.h"
#include "harness/render/program.h"
#include "harness/scene/target_spec.h"

namespace gooch::render {

// Throws gooch::Error(ExitCode::unsupported) for a spec that this context
// cannot make: a size outside 1..min(8192, GL limits), a sample count that is
// not 1, 2 or 4 or exceeds GL_MAX_SAMPLES.
void validate_target_spec(const scene::TargetSpec& spec);

class RenderTarget {
 public:
  // Every framebuffer and renderbuffer is owned from its creation: a spec GL
  // rejects half-way (an incomplete framebuffer) leaks nothing. Move-only.
  explicit RenderTarget(const scene::TargetSpec& spec);

  const scene::TargetSpec& spec() const { return spec_; }
  // The samples GL gave the storage draws go to (GL_RENDERBUFFER_SAMPLES of
  // the colour): 0 for single-sample storage, where there is no resolve.
  int allocated_samples() const { return allocated_samples_; }
  // Binds the framebuffer that draws go to, and sets the viewport.
  void bind_for_drawing() const;
  // Multisample: the mean of the samples into the single-sample framebuffer
  // (a draw; GL state it touches is restored). No-op at 1 sample.
  void resolve() const;
  // The same through glBlitFramebuffer, as Mesa resolves (for the test that
  // the two agree byte for byte).
  void resolve_by_blit() const;
  // Resolves, then reads back. Float readback of an RGBA8 target gives k/255.
  ImageF read_float() const;
  Image8 read_8bit() const;

 private:
  void read(GLenum type, void* out) const;
  // Where draws go: the multisample framebuffer, or at one sample the
  // resolved one itself.
  GLuint draw_framebuffer() const { return multisample_fbo_ ? multisample_fbo_.id() : resolve_fbo_.id(); }
  scene::TargetSpec spec_;
  gl::Framebuffer resolve_fbo_, multisample_fbo_;  // multisample_fbo_ only with samples > 1
  gl::Renderbuffer resolve_color_, depth_;  // depth_: at one sample
  // GL_TEXTURE_2D_MULTISAMPLE, samples > 1 only: textures, so that the
  // resolve and the line pass (render/line_pass.h) can fetch their samples.
  gl::Texture multisample_color_, multisample_depth_;
  // The resolve's program and its empty vertex array, made on first resolve.
  mutable std::optional<Program> resolve_program_;
  mutable gl::VertexArray resolve_vertices_;
  int allocated_samples_ = 0;
};

}  // namespace gooch::render
