#include "harness/render/render_target.h"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <new>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/profile.h"
#include "harness/render/shader_source.h"

namespace gooch::render {

using namespace gooch::gl;

namespace {

GLenum color_internal(scene::ColorFormat f) {
  switch (f) {
    case scene::ColorFormat::rgba8: return GL_RGBA8;
    case scene::ColorFormat::rgba16f: return GL_RGBA16F;
    case scene::ColorFormat::rgba32f: return GL_RGBA32F;
  }
  return GL_RGBA8;
}
GLenum depth_internal(scene::DepthFormat f) { return f == scene::DepthFormat::d32f ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24; }

void check_complete(const char* which) {
  const GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (s != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(ExitCode::unsupported, std::string("glCheckFramebufferStatus(") + which + "): " +
                                           gl::framebuffer_status_name(s));
  }
}

gl::Renderbuffer make_renderbuffer(GLenum internal, int samples, int w, int h, const char* what) {
  gl::Renderbuffer rb = gl::Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, internal, w, h);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, internal, w, h);
  }
  check_errors(what);
  return rb;
}

// One triangle over the viewport of `framebuffer` (shaders/resolve.vert: the
// triangle comes from gl_VertexID, so `vertex_array` is an empty one),
// `program` reading `samples` (a multisample texture) through unit 0 as
// u_samples, with depth test, blending, culling, scissor, stencil and polygon
// offset off and polygons filled; then the program, vertex array, unit 0's
// multisample texture, the active unit, the polygon mode and those switches
// are put back. The framebuffer and viewport are the caller's to set again.
void draw_resolve(const Program& program, GLuint samples, GLuint framebuffer, int width, int height,
                  GLuint vertex_array) {
  GLint bound_program = 0, bound_vertex_array = 0, texture = 0, active_texture = 0;
  GLint polygon_mode[2] = {GL_FILL, GL_FILL};
  glGetIntegerv(GL_CURRENT_PROGRAM, &bound_program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &bound_vertex_array);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
  glGetIntegerv(GL_POLYGON_MODE, polygon_mode);
  const GLenum switches[] = {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST,
                             GL_POLYGON_OFFSET_FILL};
  GLboolean was_enabled[std::size(switches)];
  for (std::size_t i = 0; i < std::size(switches); ++i) {
    was_enabled[i] = glIsEnabled(switches[i]);
    glDisable(switches[i]);
  }
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &texture);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, samples);
  program.use();
  program.set("u_samples", 0);
  glBindVertexArray(vertex_array);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  // Names deleted while bound (a program deleted in use stays current) are not bound again.
  glBindVertexArray(glIsVertexArray(GLuint(bound_vertex_array)) ? GLuint(bound_vertex_array) : 0);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, glIsTexture(GLuint(texture)) ? GLuint(texture) : 0);
  glActiveTexture(GLenum(active_texture));
  glUseProgram(glIsProgram(GLuint(bound_program)) ? GLuint(bound_program) : 0);
  glPolygonMode(GL_FRONT_AND_BACK, GLenum(polygon_mode[0]));
  for (std::size_t i = 0; i < std::size(switches); ++i) {
    if (was_enabled[i]) {
      glEnable(switches[i]);
    } else {
      glDisable(switches[i]);
    }
  }
}

}  // namespace

void validate_target_spec(const scene::TargetSpec& spec) {
  GLint max_samples = 0, max_rb = 0, max_vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
  const int limit = std::min({scene::kMaxTargetSize, int(max_rb), int(max_vp[0]), int(max_vp[1])});
  if (spec.width < 1 || spec.height < 1 || spec.width > limit || spec.height > limit) {
    throw Error(ExitCode::unsupported, "render target " + std::to_string(spec.width) + "x" +
                                           std::to_string(spec.height) + " is outside 1x1.." + std::to_string(limit) +
                                           "x" + std::to_string(limit) + " (the limit of gooch and this GL: " +
                                           "GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_rb) + ")");
  }
  if (spec.samples != 1 && spec.samples != 2 && spec.samples != 4) {
    throw Error(ExitCode::unsupported,
                "MSAA sample count " + std::to_string(spec.samples) + " is not supported: expected 1, 2 or 4");
  }
  if (spec.samples > max_samples) {
    throw Error(ExitCode::unsupported, "MSAA sample count " + std::to_string(spec.samples) +
                                           " exceeds GL_MAX_SAMPLES = " + std::to_string(max_samples) +
                                           " on this device");
  }
}

RenderTarget::RenderTarget(const scene::TargetSpec& spec) : spec_(spec) {
  validate_target_spec(spec);
  check_errors("before creating the render target");
  const GLenum color = color_internal(spec.color);
  resolve_fbo_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
  resolve_color_ = make_renderbuffer(color, 1, spec.width, spec.height, "glRenderbufferStorage(colour)");
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_.id());
  if (spec.samples > 1) {
    multisample_fbo_ = gl::Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, multisample_fbo_.id());
    multisample_color_ = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, multisample_color_.id());
    glTexStorage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, spec.samples, color, spec.width, spec.height, GL_TRUE);
    check_errors("glTexStorage2DMultisample(colour)");
    glGetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &allocated_samples_);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, multisample_color_.id(),
                           0);
  } else {
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_.id());
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &allocated_samples_);
  }
  if (spec.depth != scene::DepthFormat::none && spec.samples > 1) {
    multisample_depth_ = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, multisample_depth_.id());
    glTexStorage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, spec.samples, depth_internal(spec.depth), spec.width,
                              spec.height, GL_TRUE);
    check_errors("glTexStorage2DMultisample(depth)");
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, multisample_depth_.id(), 0);
  } else if (spec.depth != scene::DepthFormat::none) {
    depth_ = make_renderbuffer(depth_internal(spec.depth), spec.samples, spec.width, spec.height,
                               "glRenderbufferStorage(depth)");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  }
  check_complete(spec.samples > 1 ? "multisample framebuffer" : "framebuffer");
  if (spec.samples > 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
    check_complete("resolve framebuffer");
  }
  check_errors("creating the render target");
}

void RenderTarget::bind_for_drawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer());
  glViewport(0, 0, spec_.width, spec_.height);
}

void RenderTarget::resolve() const {
  if (spec_.samples <= 1) return;
  if (!resolve_program_) {
    // Over the samples GL allocated, which may be more than asked (llvmpipe: 4 for 2).
    const profile::Scope timed(profile::Stage::program_compile);
    resolve_program_.emplace(ProgramSources{"resolve", compose_shader("harness/render/shaders/resolve.vert"), "",
                                            compose_shader("harness/render/shaders/resolve.frag",
                                                           {"SAMPLES " + std::to_string(allocated_samples_)})});
    resolve_vertices_ = gl::VertexArray::create();
  }
  draw_resolve(*resolve_program_, multisample_color_.id(), resolve_fbo_.id(), spec_.width, spec_.height,
               resolve_vertices_.id());
  check_errors("MSAA resolve (a draw)");
}

void RenderTarget::resolve_by_blit() const {
  if (spec_.samples <= 1) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, multisample_fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
  glBlitFramebuffer(0, 0, spec_.width, spec_.height, 0, 0, spec_.width, spec_.height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  check_errors("glBlitFramebuffer (MSAA resolve)");
}

void RenderTarget::read(GLenum type, void* out) const {
  {
    const profile::Scope timed(profile::Stage::resolve);
    resolve();
    if (profile::enabled()) glFinish();  // charge the flushed frame and the blit here, not to the read-back
  }
  const profile::Scope timed(profile::Stage::readback);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, spec_.width, spec_.height, GL_RGBA, type, out);
  check_errors("glReadPixels");
}

namespace {
template <typename T>
void flip_rows(ImageT<T>& img) {
  const size_t row = size_t(img.width) * size_t(img.channels);
  std::vector<T> tmp(row);
  for (int y = 0; y < img.height / 2; ++y) {
    T* a = &img.pixels[size_t(y) * row];
    T* b = &img.pixels[size_t(img.height - 1 - y) * row];
    std::memcpy(tmp.data(), a, row * sizeof(T));
    std::memcpy(a, b, row * sizeof(T));
    std::memcpy(b, tmp.data(), row * sizeof(T));
  }
}
}  // namespace

ImageF RenderTarget::read_float() const {
  // An 8-bit target is read as its bytes, each k as float(k) / 255 (to_float),
  // the very values a PNG of it reads back as: GL's own conversion (Mesa:
  // k * (1/255)) differs from that by an ulp for some k, so bless then check
  // would not be exact.
  if (spec_.color == scene::ColorFormat::rgba8) return to_float(read_8bit());
  ImageF img;
  const profile::Scope timed(profile::Stage::readback);
  try {
    img = ImageF(spec_.width, spec_.height, 4);
  } catch (const std::bad_alloc&) {
    throw Error(ExitCode::unsupported, "not enough memory to read back a " + std::to_string(spec_.width) + "x" +
                                           std::to_string(spec_.height) + " float image");
  }
  read(GL_FLOAT, img.pixels.data());
  flip_rows(img);
  return img;
}

Image8 RenderTarget::read_8bit() const {
  Image8 img(spec_.width, spec_.height, 4);
  read(GL_UNSIGNED_BYTE, img.pixels.data());
  flip_rows(img);
  return img;
}

}  // namespace gooch::render
