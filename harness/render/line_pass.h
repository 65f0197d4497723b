#pragma once
// The edge-line pass of technical illustration (ITI section 3): black lines
// of a width in pixels over the shaded surface, bold silhouettes and
// boundaries, thinner creases, drawn in ITI's order: creases, then
// silhouettes over them, then boundaries last.
//
// Width does not depend on glLineWidth (core profiles may clamp it to 1): a
// geometry shader expands each segment to a screen-space quad of half-width
// w/2 + 1 px, extended by the same amount past both ends, and the fragment
// stage keeps exactly the sample points whose screen distance to the
// projected 2D segment is <= w/2 (a capsule with round caps, so polyline
// corners leave no gaps). This coverage rule is shared with the ground-truth
// renderer; keep the two identical.
//
// MSAA: the fragment stage reads gl_SamplePosition, which makes GL shade
// every sample (sample shading), so the capsule test is made per sample
// point and a 4x target gets the same antialiased coverage as the ground
// truth's 4-sample supersampling, not a per-pixel all-or-nothing.
//
// Visibility: lines are not depth-tested by GL. Each covered sample tests
// the surface depth of the bound framebuffer: a multisample depth texture
// (RenderTarget's) is read in place at each pixel's sample 0, the lines then
// drawn into a framebuffer that has the surface's colour and no depth
// attachment, so that nothing sampled is also attached; any other depth
// attachment (a renderbuffer, a single-sample target) is first copied to a
// texture by a blit, which keeps sample 0 too. Each covered sample tests the
// point of the segment
// nearest to it: visible when its linear view depth minus `depth_bias`
// (a fraction of the camera's far - near range) is no farther than the
// farthest surface depth in the 3x3 pixels around that point's pixel. Testing
// the segment point rather than the fragment keeps the inner half of a
// silhouette line, which lies over surface that is nearer than the edge; the
// bias and the 3x3 window stop a line lying on its own surface (a crease, a
// coplanar edge) from z-fighting. Hidden edges behind other surfaces stay
// hidden except within about one pixel of an occluding outline.

#include <glm/glm.hpp>
#include <optional>

#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"
#include "harness/scene/camera.h"
#include "harness/render/program.h"
#include "harness/render/render_target.h"
#include "models/edge_extraction.h"

namespace gooch::render {

struct LineStyle {
  float silhouette_width = 3.0f;  // pixels
  float boundary_width = 3.0f;
  float crease_width = 1.5f;
  glm::vec3 color{0.0f};
  double depth_bias = 0.004;      // fraction of (far - near), in linear view depth
};

// Whether the current context shades per sample (GL 4.0): the line pass's
// coverage test then runs at each MSAA sample; without (GL 3.3, Mesa's
// softpipe) it tests the pixel centre, which is right only single-sampled.
bool lines_have_sample_shading();

class LinePass {
 public:
  // Its programs, vertex array, buffer, the depth copy's texture and
  // framebuffer and the colour-only framebuffer are owned from their
  // creation. Move-only.
  LinePass();

  // Draws into the framebuffer bound for drawing (the render target after the
  // surface pass: its depth is the surface to test against), whose size and
  // depth format `target` gives. Segments are in the mesh's object space,
  // placed by `model`. With target.depth == none every line is drawn.
  // Returns the draw calls it issued: one a class with segments and a width,
  // none when there is nothing to draw.
  int draw(const models::EdgeSegments& lines, const scene::Camera& camera, const glm::dmat4& model, const scene::TargetSpec& target,
            const LineStyle& style);
  // Where the last draw read the surface depth it tested against.
  enum class DepthSource {
    none,                  // no depth test (or nothing drawn)
    multisample_in_place,  // the bound framebuffer's multisample depth texture, sample 0
    copy,                  // depth_copy(), blitted from the bound framebuffer
  };
  DepthSource last_depth_source() const { return last_depth_source_; }
  // The copy of the surface depth that the last draw with DepthSource::copy
  // tested against (a single-sample depth texture).
  const gl::Texture& depth_copy() const { return depth_texture_; }

 private:
  void copy_depth(const scene::TargetSpec& target);
  // The multisample depth texture of `surface_framebuffer` to read in place,
  // with color_only_fbo_ set up to draw into its colour, or 0 when its depth
  // is not a multisample texture (then it is copied). Reading in place costs
  // no pass: the copy by a full-screen draw was about 2.5 ms of llvmpipe's
  // CPU time a case at 384x384, 4x (more than the lines themselves).
  GLuint multisample_depth_in_place(GLuint surface_framebuffer);
  Program program_;                            // lines against the copy (sampler2D)
  std::optional<Program> multisample_program_;  // lines against the multisample depth (sampler2DMS), made on first use
  gl::Framebuffer color_only_fbo_;  // the surface's colour attached again at every draw
  DepthSource last_depth_source_ = DepthSource::none;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Texture depth_texture_;
  gl::Framebuffer depth_fbo_;
  int depth_width_ = 0, depth_height_ = 0;
  scene::DepthFormat depth_format_ = scene::DepthFormat::none;
};

}  // namespace gooch::render
