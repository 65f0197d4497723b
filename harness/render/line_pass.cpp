#include "harness/render/line_pass.h"


#include <iterator>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/profile.h"
#include "harness/render/fullscreen_draw.h"
#include "harness/render/shader_source.h"

namespace gooch::render {

using namespace gooch::gl;

namespace {

// The line program's stages as this context takes them: GLSL 4.00 for
// gl_SamplePosition (per-sample shading), or, on a GL 3.3 context without
// ARB_sample_shading (Mesa's softpipe), GLSL 3.30 testing the pixel centre,
// which is the one sample of a single-sampled target; the suite runner does
// not draw lines into a multisampled target there (lines_need_sample_shading).
std::string line_stage(const char* path) {
  if (!lines_have_sample_shading()) {
    std::string text = compose_shader(path, {"GOOCH_PIXEL_CENTRE_ONLY"});
    const std::string v400 = "#version 400 core", v330 = "#version 330 core";
    if (const std::size_t at = text.find(v400); at != std::string::npos) text.replace(at, v400.size(), v330);
    return text;
  }
  return compose_shader(path);
}

}  // namespace

bool lines_have_sample_shading() {
  GLint major = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  return major >= 4;
}

LinePass::LinePass()
    : program_({"lines", line_stage("harness/render/shaders/lines.vert"), line_stage("harness/render/shaders/lines.geom"),
                line_stage("harness/render/shaders/lines.frag")}) {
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
  // A multisample depth is resolved to one of each pixel's samples; the 3x3
  // window in the test absorbs the difference between samples.
  GLint type = GL_NONE, name = 0;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(bound));  // the surface's framebuffer (the draw binding moved above)
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type == GL_TEXTURE) {
    glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
  }
  if (type == GL_TEXTURE && target.samples > 1) {  // RenderTarget's multisample depth
    copy_depth_by_draw(GLuint(name), target);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(bound));
    check_errors("line pass: copying the surface depth (a draw)");
    return;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(bound));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, depth_fbo_.id());
  glBlitFramebuffer(0, 0, target.width, target.height, 0, 0, target.width, target.height, GL_DEPTH_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(bound));
  check_errors("line pass: copying the surface depth");
}

void LinePass::copy_depth_by_draw(GLuint multisample_depth, const scene::TargetSpec& target) {
  if (!copy_program_) {
    const profile::Scope timed(profile::Stage::program_compile);
    copy_program_.emplace(ProgramSources{"depth copy", compose_shader("harness/render/shaders/resolve.vert"), "",
                                         compose_shader("harness/render/shaders/depth_copy.frag")});
    copy_vertices_ = gl::VertexArray::create();
  }
  render::FullscreenDraw d;
  d.program = &*copy_program_;
  d.sampler = "u_depth_samples";
  d.samples = multisample_depth;
  d.framebuffer = depth_fbo_.id();
  d.width = target.width;
  d.height = target.height;
  d.vertex_array = copy_vertices_.id();
  d.write_depth = true;
  draw_fullscreen(d);
}

int LinePass::draw(const models::EdgeSegments& lines, const scene::Camera& camera, const glm::dmat4& model,
                    const scene::TargetSpec& target, const LineStyle& style) {
  if (lines.total() == 0) return 0;
  const bool depth_test = target.depth != scene::DepthFormat::none;
  if (depth_test) copy_depth(target);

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

  program_.use();
  program_.set("u_model_view_projection", glm::mat4(camera.projection * camera.view * model));
  program_.set("u_viewport", glm::vec2(float(target.width), float(target.height)));
  program_.set("u_color", style.color);
  program_.set("u_depth_test", depth_test);
  program_.set("u_orthographic", camera.orthographic);
  program_.set("u_near", float(camera.near_plane));
  program_.set("u_far", float(camera.far_plane));
  program_.set("u_bias", float(style.depth_bias * (camera.far_plane - camera.near_plane)));
  program_.set("u_depth", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, depth_test ? depth_texture_.id() : 0);

  glBindVertexArray(vao_.id());
  GLint first = 0;
  int draws = 0;
  const auto draw_class = [&](std::size_t count, float width) {
    if (count > 0 && width > 0.0f) {
      program_.set("u_half_width", 0.5f * width);
      glDrawArrays(GL_LINES, first, GLsizei(2 * count));
      ++draws;
    }
    first += GLint(2 * count);
  };
  draw_class(lines.creases.size(), style.crease_width);
  draw_class(lines.silhouettes.size(), style.silhouette_width);
  draw_class(lines.boundaries.size(), style.boundary_width);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);

  glDepthMask(depth_mask);
  if (depth_was_enabled) glEnable(GL_DEPTH_TEST);
  if (blend_was_enabled) glEnable(GL_BLEND);
  check_errors("drawing edge lines");
  return draws;
}

}  // namespace gooch::render
