#pragma once
// The real-time silhouettes of ITI (Gooch, Sloan, Gooch, Shirley, Riesenfeld,
// "Interactive Technical Illustration", I3D 1999, section 4.2 "hardware
// methods", after Rossignac and van Emmerik 1992 and Raskar and Cohen,
// "Image Precision Silhouette Edges", I3D 1999): the surface pass has filled
// the front faces and their depth; this second pass draws the mesh's BACK
// faces in the line colour, depth-tested against that depth (GL_LEQUAL, no
// depth writes) and pulled towards the eye with glPolygonOffset, so that
// only the back faces next to a silhouette get past the front faces. No edge
// is extracted on the CPU. Alternatives to the exact capsules of
// line_pass.h, chosen per case by `edges.method` (harness/scene/silhouette_method.h):
//
// - backface_lines: glPolygonMode(GL_LINE) with glLineWidth(w): each back
//   face's edges become w-wide lines; those on a silhouette edge show their
//   outer half over what lies behind, and the polygon offset (factor -w/2,
//   in units of the back face's own depth slope: GL offsets a line-mode
//   polygon by its polygon's slope) lifts the inner half over the front
//   faces, so the line straddles the silhouette as the exact capsule does.
//   Without the offset the inner half is lost (measured: 44% of the exact
//   coverage missed on the sphere; with -w/2, 0.2%). The width is GL's:
//   rounded to an integer without multisampling (aliased lines), and clamped
//   to the implementation's range, which GPUs may hold at 1 or a few pixels
//   (query_line_width_limits; the render plan reports a clamp).
// - backface_offset: back faces filled and pulled forward by glPolygonOffset
//   (factor -3w): Raskar and Cohen's translation. A back face meeting a front
//   face at a silhouette shows where the offset, f times its depth slope,
//   exceeds the depth between the two surfaces: d < f/2 pixels for flat faces
//   receding at equal slopes, d < f/4 on a smooth curved silhouette (both
//   surfaces recede as sqrt(d)), so f = 3w gives 0.75w to 1.5w. The line lies
//   inside the silhouette only (the exact capsule's outer half is never
//   drawn, so at least half its coverage is missed) and its width follows the
//   surface, not glLineWidth: it holds where GPUs clamp lines.
//
// What they cannot do, measured in tests/harness/runner/silhouette_methods_test.cpp
// and documented in README.md: they find silhouettes only (no creases, no
// boundaries: those come from the edge lists); an open mesh shows its back
// faces through its openings, and the pass paints every visible back face;
// the polygon offset that lifts a silhouette also lifts back faces that lie
// close behind a front face (thin walls).

#include <glm/glm.hpp>
#include <string>

#include "harness/render/gpu_mesh.h"
#include "harness/render/program.h"
#include "harness/render/surface_pass.h"
#include "harness/scene/silhouette_method.h"
#include "harness/scene/target_spec.h"

namespace gooch::render {

// GL's line width limits in the current context: GL_ALIASED_LINE_WIDTH_RANGE
// (lines without multisampling) and GL_SMOOTH_LINE_WIDTH_RANGE (antialiased
// lines, whose range GL applies to multisampled lines too).
struct LineWidthLimits {
  float aliased_min = 1.0f, aliased_max = 1.0f;
  float smooth_min = 1.0f, smooth_max = 1.0f;
};
LineWidthLimits query_line_width_limits();

// The width GL draws a requested glLineWidth at on a target with `samples`:
// with one sample aliased lines, rounded to the nearest integer (at least 1)
// and clamped to the aliased range; with more, the smooth range's clamp.
float drawn_line_width(float requested, const LineWidthLimits& limits, int samples);

struct BackfaceStyle {
  scene::SilhouetteMethod method = scene::SilhouetteMethod::backface_lines;
  float width = 3.0f;  // pixels
  glm::vec3 color{0.0f};
};

class BackfaceSilhouettePass {
 public:
  BackfaceSilhouettePass();

  // Draws the back faces of `mesh` into the bound framebuffer, whose depth
  // holds the surface pass of `frame` (same mesh, model and camera). Leaves
  // GL's polygon mode, culling, polygon offset, line width, depth function
  // and depth mask as GL's defaults. Returns the draw calls it issued (0
  // for a zero width).
  int draw(const GpuMesh& mesh, const SurfaceFrame& frame, const scene::TargetSpec& target,
           const BackfaceStyle& style) const;

  // The glPolygonOffset factor each method uses for a width (negative:
  // towards the eye; the sign flips for a reversed-depth camera).
  static float offset_factor(scene::SilhouetteMethod method, float width);

 private:
  Program program_;
};

}  // namespace gooch::render
