#pragma once
// The offscreen render target: a framebuffer object with a colour and an
// optional depth attachment, multisampled or not. With samples > 1 drawing
// goes to multisample renderbuffers and resolve() blits them into a
// single-sample framebuffer (a box filter over the samples, which is what the
// ground truth's supersampling imitates); readback always reads the resolved
// image, flipped to a top-left origin.

#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"
#include "harness/image/image.h"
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
  // Multisample: blit to the single-sample framebuffer. No-op at 1 sample.
  void resolve() const;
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
  gl::Renderbuffer resolve_color_, multisample_color_, depth_;
  int allocated_samples_ = 0;
};

}  // namespace gooch::render
