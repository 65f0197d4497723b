#include "harness/render/line_pass.h"


#include <iterator>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/profile.h"
#include "harness/render/shader_source.h"

namespace gooch::render {

using namespace gooch::gl;

namespace {

// The line program's stages as this context takes them: GLSL 4.00 for
// gl_SamplePosition (per-sample shading), or, on a GL 3.3 context without
// ARB_sample_shading (Mesa's softpipe), GLSL 3.30 testing the pixel centre,
// which is the one sample of a single-sampled target; the suite runner does
// not draw lines into a multisampled target there (lines_need_sample_shading).
std::string line_stage(const char* path, bool multisample_depth = false) {
  std::vector<std::string> defines;
  if (multisample_depth) defines.emplace_back("GOOCH_DEPTH_MULTISAMPLE");
  if (!lines_have_sample_shading()) {
    defines.emplace_back("GOOCH_PIXEL_CENTRE_ONLY");
    std::string text = compose_shader(path, defines);
    const std::string v400 = "#version 400 core", v330 = "#version 330 core";
    if (const std::size_t at = text.find(v400); at != std::string::npos) text.replace(at, v400.size(), v330);
    return text;
  }
  return compose_shader(path, defines);
}

ProgramSources line_program(bool multisample_depth) {
  return {multisample_depth ? "lines (multisample depth)" : "lines",
          line_stage("harness/render/shaders/lines.vert", multisample_depth),
          line_stage("harness/render/shaders/lines.geom", multisample_depth),
          line_stage("harness/render/shaders/lines.frag", multisample_depth)};
}

// What is attached at `attachment` of the framebuffer bound for reading.
struct Attachment {
  GLint type = GL_NONE;  // GL_NONE, GL_TEXTURE or GL_RENDERBUFFER
  GLint name = 0;
};
Attachment read_attachment(GLenum attachment) {
  Attachment a;
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                                        &a.type);
  if (a.type != GL_NONE) {
    glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                          &a.name);
  }
  return a;
}

}  // namespace

bool lines_have_sample_shading() {
  GLint major = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  return major >= 4;
}

LinePass::LinePass() : program_(line_program(false)) {
  vao_ = gl::VertexArray::create();
  vertices_ = gl::Buffer::create();
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  check_errors("creating the line pass");
}

void LinePass::copy_depth(const scene::TargetSpec& target) {
  GLint bound = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  if (!depth_texture_ || depth_width_ != target.width || depth_height_ != target.height ||
      depth_format_ != target.depth) {
    depth_fbo_.reset();
    depth_texture_.reset();
    depth_width_ = depth_height_ = 0;
    // Blits of depth need identical formats on both sides.
    const GLenum internal = target.depth == scene::DepthFormat::d32f ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24;
    depth_texture_ = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D, depth_texture_.id());
    glTexStorage2D(GL_TEXTURE_2D, 1, internal, target.width, target.height);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    depth_fbo_ = gl::Framebuffer::create();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, depth_fbo_.id());
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture_.id(), 0);
    glDrawBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw Error(ExitCode::unsupported,
                  "glCheckFramebufferStatus(line pass depth copy): " + gl::framebuffer_status_name(status));
    }
    depth_width_ = target.width;
    depth_height_ = target.height;
    depth_format_ = target.depth;
  }
  // A multisample depth is resolved to one of each pixel's samples (Mesa's
  // blit keeps sample 0); the 3x3 window in the test absorbs the difference
  // between samples.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(bound));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, depth_fbo_.id());
  glBlitFramebuffer(0, 0, target.width, target.height, 0, 0, target.width, target.height, GL_DEPTH_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(bound));
  check_errors("line pass: copying the surface depth");
}

GLuint LinePass::multisample_depth_in_place(GLuint surface_framebuffer) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, surface_framebuffer);
  const Attachment depth = read_attachment(GL_DEPTH_ATTACHMENT);
  if (depth.type != GL_TEXTURE) return 0;
  // GL_SAMPLES of the draw framebuffer, which is the surface's here (GL 3.3
  // has no glGetFramebufferParameteriv).
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  if (samples <= 1) return 0;
  const Attachment color = read_attachment(GL_COLOR_ATTACHMENT0);
  if (color.type == GL_NONE) return 0;
  if (!color_only_fbo_) color_only_fbo_ = gl::Framebuffer::create();
  // Attached at every draw, not when the name changes: a target deleted and
  // made again may get the same names (GL reuses them), and an attachment
  // kept would then still hold the deleted texture.
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, color_only_fbo_.id());
  if (color.type == GL_TEXTURE) {
    glFramebufferTexture(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GLuint(color.name), 0);
  } else {
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, GLuint(color.name));
  }
  const GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, surface_framebuffer);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(ExitCode::unsupported,
                "glCheckFramebufferStatus(line pass colour without depth): " + gl::framebuffer_status_name(status));
  }
  if (!multisample_program_) {
    const profile::Scope timed(profile::Stage::program_compile);
    multisample_program_.emplace(line_program(true));
  }
  return GLuint(depth.name);
}

int LinePass::draw(const models::EdgeSegments& lines, const scene::Camera& camera, const glm::dmat4& model,
                    const scene::TargetSpec& target, const LineStyle& style) {
  if (lines.total() == 0) return 0;
  const bool depth_test = target.depth != scene::DepthFormat::none;
  GLint surface_framebuffer = 0, read_framebuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &surface_framebuffer);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer);
  // The surface's depth: a multisample depth texture is read in place while
  // the lines go into a framebuffer with its colour and no depth (so nothing
  // drawn is also sampled); any other depth attachment is copied first.
  GLuint in_place = 0;
  last_depth_source_ = DepthSource::none;
  if (depth_test) {
    in_place = multisample_depth_in_place(GLuint(surface_framebuffer));
    if (in_place) {
      last_depth_source_ = DepthSource::multisample_in_place;
    } else {
      copy_depth(target);
      last_depth_source_ = DepthSource::copy;
    }
  }
  const Program& program = in_place ? *multisample_program_ : program_;
  const GLenum depth_binding = in_place ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;

  // ITI's order: creases, silhouettes over them, boundaries last.
  std::vector<glm::vec3> points;
  points.reserve(2 * lines.total());
  for (const auto* list : {&lines.creases, &lines.silhouettes, &lines.boundaries}) {
    for (const models::Segment& s : *list) points.insert(points.end(), {s.a, s.b});
  }
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * sizeof(glm::vec3)), points.data(), GL_STREAM_DRAW);

  GLboolean depth_was_enabled = glIsEnabled(GL_DEPTH_TEST), blend_was_enabled = glIsEnabled(GL_BLEND);
  GLboolean depth_mask = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDepthMask(GL_FALSE);
  glViewport(0, 0, target.width, target.height);

  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, in_place ? color_only_fbo_.id() : GLuint(surface_framebuffer));
  program.use();
  program.set("u_model_view_projection", glm::mat4(camera.projection * camera.view * model));
  program.set("u_viewport", glm::vec2(float(target.width), float(target.height)));
  program.set("u_color", style.color);
  program.set("u_depth_test", depth_test);
  program.set("u_orthographic", camera.orthographic);
  program.set("u_near", float(camera.near_plane));
  program.set("u_far", float(camera.far_plane));
  program.set("u_bias", float(style.depth_bias * (camera.far_plane - camera.near_plane)));
  program.set("u_depth", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(depth_binding, in_place ? in_place : depth_test ? depth_texture_.id() : 0);

  glBindVertexArray(vao_.id());
  GLint first = 0;
  int draws = 0;
  const auto draw_class = [&](std::size_t count, float width) {
    if (count > 0 && width > 0.0f) {
      program.set("u_half_width", 0.5f * width);
      glDrawArrays(GL_LINES, first, GLsizei(2 * count));
      ++draws;
    }
    first += GLint(2 * count);
  };
  draw_class(lines.creases.size(), style.crease_width);
  draw_class(lines.silhouettes.size(), style.silhouette_width);
  draw_class(lines.boundaries.size(), style.boundary_width);
  glBindVertexArray(0);
  glBindTexture(depth_binding, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(surface_framebuffer));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_framebuffer));

  glDepthMask(depth_mask);
  if (depth_was_enabled) glEnable(GL_DEPTH_TEST);
  if (blend_was_enabled) glEnable(GL_BLEND);
  check_errors("drawing edge lines");
  return draws;
}

}  // namespace gooch::render
