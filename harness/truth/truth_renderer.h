#pragma once
// The ground truth for any case: an independent CPU renderer, in
// double precision, of what the GL passes draw. It shades with the CPU twins
// of the lighting models (SIG98 section 4, eqs. 1-3; lighting/*.h) and draws
// the ITI section 3 edge lines (creases, silhouettes, boundaries) analytically,
// so a GL image can be diffed against numbers that share none of GL's
// single-precision rasterisation, interpolation or line code.
//
// Geometry: Intel Embree 3 finds the first triangle a camera ray meets
// (rtcIntersect8 packets of neighbouring samples, rows spread over threads); the hit
// is then re-intersected in double (Moller-Trumbore on the double-converted,
// model-transformed vertices) and the vertex normals interpolated in double.
// An analytic sphere can stand beside (or instead of) the mesh, so that a
// tessellated sphere's error can be split into tessellation error and shading
// error.
//
// Conventions shared with GL (keep in step with harness/render and the GL line pass):
// - Pixels: top-left origin; pixel (x, y) spans [x, x+1) x [y, y+1) and a sample
//   at (px, py) has NDC (2*px/W - 1, 1 - 2*py/H). The ray runs from the near
//   plane point to the far plane point, both unprojected through
//   inverse(projection * view), so geometry outside [near, far] is clipped as GL clips it.
// - No face culling and no normal flipping: the first hit is shaded with its
//   interpolated normal as it is, as surface.frag does with the depth test on.
// - v: unit vector from the hit to camera.eye (perspective) or -camera.gaze
//   (orthographic); l: the given light direction (unit, towards the light).
// - Colours are the shader's values, unclamped: whatever clamping a model
//   does is its own, as in the GLSL twins (a float render target keeps them
//   too). No transfer function: display values, as surface.frag without
//   SRGB_OUTPUT. render() rounds the double result to float once, at the end.
// - Supersampling: spp = n*n samples on a regular n x n grid in each pixel
//   (centres of the n x n sub-cells; spp = 1 is exactly the pixel centre), or a
//   jittered one (one uniform random sample per sub-cell from std::mt19937
//   seeded per row, read through core's unit_random as the metal stripes are,
//   so the image depends neither on the thread count nor on the standard
//   library);
//   the pixel is their box-filtered mean, as an MSAA resolve averages its samples.
//   RGB and alpha are both means: a surface or line sample has alpha 1, a miss
//   has the background's colour and alpha.
// - Edge lines, coverage: a line of width w pixels covers a sample whose
//   screen-space distance in pixels from the projected 2D segment is <= w/2 (a
//   capsule with round caps). Segments are clipped to the near and far planes
//   first. A covered sample takes the line colour in place of the surface
//   colour when the line is visible there (LineVisibility below).
// - Edge lines, visibility: compared in linear view depth (distance along the
//   gaze), with a bias of depth_bias * (camera.far_plane - camera.near_plane),
//   as harness/render/line_pass.h does. The line's depth is that of its point
//   nearest the sample, found by interpolating window depth linearly in
//   screen space (it is affine along a projected segment, as GL interpolates
//   gl_FragCoord.z) and unprojecting.

#include <array>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/image/image.h"
#include "harness/scene/camera.h"
#include "harness/scene/target_spec.h"
#include "lighting/vectors.h"
#include "models/mesh.h"

namespace gooch::truth {

// A lighting model's CPU twin with its parameters bound, e.g.
// [&](auto& n, auto& l, auto& v) { return lighting::lambert(params, n, l, v); }.
// Called from several threads at once: it must not write shared state.
using Shader =
    std::function<lighting::Color(const lighting::Vec3& n, const lighting::Vec3& l, const lighting::Vec3& v)>;

// An exact sphere in model space; the scene's model matrix applies to it as to
// the mesh (a non-uniform scale makes it an exact ellipsoid). Normal: (p - c)/r
// in model space, carried to world space by the normal matrix.
struct AnalyticSphere {
  glm::dvec3 center{0.0};
  double radius = 1.0;
};

// How far, as a fraction of the camera's far - near range in linear view
// depth, a line may lie behind the surface and still show; the GL line pass's
// default (LineStyle::depth_bias in harness/render/line_pass.h). It keeps a
// line that lies on its own surface (a crease, a boundary) from hiding
// behind it through rounding of the re-intersection.
inline constexpr double default_line_depth_bias = 0.004;

// Which surface a covered sample's line point is tested against.
enum class LineVisibility {
  // The surface along the ray through the line's point nearest the sample
  // (that point's own screen position): a line shows unless something lies
  // in front of the line itself, so silhouette lines keep their inner half,
  // which overhangs surface nearer than the edge. The exact form of the GL
  // line pass's test, which takes the farthest depth-buffer value in the 3x3
  // pixels around that point's pixel (and so shows hidden lines within about
  // a pixel of an occluding outline where this does not).
  segment_point,
  // The surface at the sample itself: a line is hidden wherever the surface
  // under the sample is nearer, so half of a silhouette line (the half over
  // the object) disappears on a curved surface. A plain depth test.
  sample,
};

// Edge segments, in model space (the scene's model matrix is applied, as to the
// mesh). Widths in pixels. Drawn in ITI's order: creases, then silhouettes,
// then boundaries; with one colour for all, the order does not change the image.
struct TruthLines {
  std::vector<std::array<glm::dvec3, 2>> creases, silhouettes, boundaries;
  double crease_width = 1.0, silhouette_width = 1.0, boundary_width = 1.0;
  glm::dvec3 color{0.0};
  double depth_bias = default_line_depth_bias;
  LineVisibility visibility = LineVisibility::segment_point;

  bool empty() const { return creases.empty() && silhouettes.empty() && boundaries.empty(); }
};

struct TruthScene {
  const models::Mesh* mesh = nullptr;  // optional; read by the constructor only
  glm::dmat4 model{1.0};
  std::optional<AnalyticSphere> sphere;
  TruthLines lines;
};

// The most samples a pixel the ground truth takes, 32 x 32: each row's
// samples are held at once (64 bytes each a thread), and the answer stops
// changing long before (16 already agrees with GL within 1/255 inside
// surfaces). Past it, or past scene::kMaxImageSamples for the whole image,
// render() throws gooch::Error(ExitCode::unsupported).
inline constexpr int kMaxTruthSpp = 1024;

// Why `width` x `height` pixels at `samples` a pixel is more than the ground
// truth takes (the two caps above), or "" when it is not.
std::string truth_budget_error(int width, int height, long long samples);

struct TruthOptions {
  int width = 0, height = 0;
  int spp = 16;         // samples per pixel: a perfect square n*n
  bool jitter = false;  // false: regular grid; true: one jittered sample per sub-cell
  // When not empty: exactly these sample offsets in every pixel, in [0,1)^2
  // with y down (image rows), instead of the n*n grid; spp is ignored. Used to
  // sample where a GL MSAA target does (GL_SAMPLE_POSITION), so coverage at
  // silhouettes is compared like for like.
  std::vector<glm::dvec2> sample_positions;
  glm::dvec4 background{1.0, 1.0, 1.0, 1.0};
  int threads = 0;  // 0: std::thread::hardware_concurrency(); the image does not depend on it

  // Every field, once (the truth cache key hashes them: harness/core/fields.h).
  template <typename F>
  void visit(F&& f) const {
    f("width", width);
    f("height", height);
    f("spp", spp);
    f("jitter", jitter);
    f("sample_positions", sample_positions);
    f("background", background);
    f("threads", threads);
  }
};

// How the jittered samples are drawn (row_sample_positions in
// truth_renderer.cpp), named so that a cache of truth images keys on it: a
// change of generator must not reuse images drawn with the old one.
inline constexpr const char* kTruthJitter = "std::mt19937 per row (y * 2654435761 + 1), unit_random";

// A camera ray: origin on the near plane, origin + direction on the far plane.
struct CameraRay {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
};

// The ray through the point (px, py) in pixels, top-left origin, of a
// width x height image (pixel centres at x + 0.5).
CameraRay camera_ray(const glm::dmat4& inverse_view_projection, int width, int height, double px, double py);

// The smallest root t in [0, 1] of |o + t*d - c| = r, if any. The discriminant
// is taken from the ray's perpendicular distance to the centre rather than as
// b^2 - 4ac, which cancels badly near the silhouette (Haines et al., "Precision
// Improvements for Ray/Sphere Intersection", Ray Tracing Gems, 2019, ch. 7).
std::optional<double> intersect_sphere(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& center,
                                       double radius);

using ImageD = ImageT<double>;

class EmbreeTriangleScene;
namespace detail {
struct TruthGeometry;  // the validated scene in world space, with its BVH (truth_renderer.cpp)
}  // namespace detail

class TruthRenderer {
 public:
  // Validates the scene (throws gooch::Error, ExitCode::input, naming the mesh
  // and field) and builds the Embree BVH once.
  explicit TruthRenderer(const TruthScene& scene);
  ~TruthRenderer();
  TruthRenderer(TruthRenderer&&) noexcept;
  TruthRenderer& operator=(TruthRenderer&&) noexcept;
  TruthRenderer(const TruthRenderer&) = delete;
  TruthRenderer& operator=(const TruthRenderer&) = delete;

  // An RGBA float image, row 0 at the top. `light`: unit, towards the light.
  ImageF render(const scene::Camera& camera, const lighting::Vec3& light, const Shader& shader,
                const TruthOptions& options) const;
  // The same in double, as computed: for comparisons finer than float's 6e-8.
  ImageD render_double(const scene::Camera& camera, const lighting::Vec3& light, const Shader& shader,
                       const TruthOptions& options) const;

 private:
  std::unique_ptr<detail::TruthGeometry> geometry_;
};

}  // namespace gooch::truth
