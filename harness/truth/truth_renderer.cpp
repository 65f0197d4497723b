#include "harness/truth/truth_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>

#include "harness/core/error.h"
#include "harness/core/parallel_for.h"
#include "harness/core/portable_random.h"
#include "harness/truth/embree_scene.h"

namespace gooch::truth {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

struct SurfaceHit {
  double t = std::numeric_limits<double>::infinity();  // ray parameter, near plane 0, far plane 1
  glm::dvec3 normal{0.0};                              // world space, unit
};

// One edge segment projected to the image: pixel coordinates (top-left
// origin) and window depths of its end points, after clipping to near/far.
struct ScreenSegment {
  glm::dvec2 a{0.0}, b{0.0};
  double depth_a = 0.0, depth_b = 0.0;
  double half_width = 0.0;
};

// Edge segments binned into square tiles of pixels, so a sample tests only
// the segments whose capsules can reach its tile.
struct LineBins {
  static constexpr int tile = 16;
  int tiles_x = 0, tiles_y = 0;
  std::vector<ScreenSegment> segments;            // in drawing order: creases, silhouettes, boundaries
  std::vector<std::vector<std::uint32_t>> lists;  // per tile, indices into segments, ascending
  const std::vector<std::uint32_t>& at(int x, int y) const {
    return lists[std::size_t(y / tile) * std::size_t(tiles_x) + std::size_t(x / tile)];
  }
};

// Clips the homogeneous segment c0-c1 to near (z >= -w) and far (z <= w), as
// GL's clipper does; false when nothing is left.
bool clip_near_far(glm::dvec4& c0, glm::dvec4& c1) {
  double t0 = 0.0, t1 = 1.0;
  const auto clip_plane = [&](double f0, double f1) {  // keep where f >= 0
    if (f0 < 0.0 && f1 < 0.0) return false;
    if (f0 < 0.0) t0 = std::max(t0, f0 / (f0 - f1));
    if (f1 < 0.0) t1 = std::min(t1, f0 / (f0 - f1));
    return t0 <= t1;
  };
  if (!clip_plane(c0.z + c0.w, c1.z + c1.w) || !clip_plane(c0.w - c0.z, c1.w - c1.z)) return false;
  const glm::dvec4 d = c1 - c0;
  const glm::dvec4 a = c0 + t0 * d, b = c0 + t1 * d;
  c0 = a;
  c1 = b;
  return c0.w > 0.0 && c1.w > 0.0;
}

glm::dvec3 to_window(const glm::dvec4& clip, int width, int height) {
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height, 0.5 * ndc.z + 0.5};
}

double distance_squared_to_line(const glm::dvec2& p, const ScreenSegment& s) {
  const glm::dvec2 ab = s.b - s.a;
  const double len2 = glm::dot(ab, ab);
  if (!(len2 > 0.0)) return glm::dot(p - s.a, p - s.a);
  const double cross = ab.x * (p.y - s.a.y) - ab.y * (p.x - s.a.x);
  return cross * cross / len2;
}

LineBins bin_lines(const TruthLines& lines, const glm::dmat4& model, const glm::dmat4& view_projection, int width,
                   int height) {
  LineBins bins;
  bins.tiles_x = (width + LineBins::tile - 1) / LineBins::tile;
  bins.tiles_y = (height + LineBins::tile - 1) / LineBins::tile;
  bins.lists.resize(std::size_t(bins.tiles_x) * std::size_t(bins.tiles_y));
  const glm::dmat4 to_clip = view_projection * model;
  const auto add = [&](const std::vector<std::array<glm::dvec3, 2>>& set, double line_width) {
    if (!(line_width > 0.0)) return;
    for (const auto& segment : set) {
      glm::dvec4 c0 = to_clip * glm::dvec4(segment[0], 1.0), c1 = to_clip * glm::dvec4(segment[1], 1.0);
      if (!clip_near_far(c0, c1)) continue;
      const glm::dvec3 w0 = to_window(c0, width, height), w1 = to_window(c1, width, height);
      const ScreenSegment s{glm::dvec2(w0), glm::dvec2(w1), w0.z, w1.z, 0.5 * line_width};
      // Tiles the capsule's bounding box overlaps, then only those whose
      // bounding circle lies within reach of the segment's line (long
      // diagonals would otherwise fill their whole box).
      const glm::dvec2 lo = glm::min(s.a, s.b) - s.half_width, hi = glm::max(s.a, s.b) + s.half_width;
      if (hi.x < 0.0 || hi.y < 0.0 || lo.x > width || lo.y > height) continue;
      const int tx0 = std::clamp(int(std::floor(lo.x / LineBins::tile)), 0, bins.tiles_x - 1);
      const int tx1 = std::clamp(int(std::floor(hi.x / LineBins::tile)), 0, bins.tiles_x - 1);
      const int ty0 = std::clamp(int(std::floor(lo.y / LineBins::tile)), 0, bins.tiles_y - 1);
      const int ty1 = std::clamp(int(std::floor(hi.y / LineBins::tile)), 0, bins.tiles_y - 1);
      const double reach = s.half_width + LineBins::tile * 0.7072;  // > half the tile's diagonal
      const auto index = std::uint32_t(bins.segments.size());
      bins.segments.push_back(s);
      for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
          const glm::dvec2 centre((tx + 0.5) * LineBins::tile, (ty + 0.5) * LineBins::tile);
          if (distance_squared_to_line(centre, s) > reach * reach) continue;
          bins.lists[std::size_t(ty) * std::size_t(bins.tiles_x) + std::size_t(tx)].push_back(index);
        }
      }
    }
  };
  add(lines.creases, lines.crease_width);
  add(lines.silhouettes, lines.silhouette_width);
  add(lines.boundaries, lines.boundary_width);
  return bins;
}

void check_options(const TruthOptions& o) {
  const auto fail = [](const std::string& what) { throw Error(ExitCode::input, "truth renderer: " + what); };
  if (o.width <= 0 || o.height <= 0) {
    fail("TruthOptions.width and .height must be positive (got " + std::to_string(o.width) + "x" +
         std::to_string(o.height) + ")");
  }
  for (const glm::dvec2& p : o.sample_positions) {
    if (!(p.x >= 0.0 && p.x < 1.0 && p.y >= 0.0 && p.y < 1.0)) fail("TruthOptions.sample_positions must lie in [0,1)^2");
  }
  const int n = int(std::lround(std::sqrt(double(o.spp))));
  if (o.sample_positions.empty() && (o.spp < 1 || n * n != o.spp)) {
    fail("TruthOptions.spp must be a perfect square n*n >= 1 (got " + std::to_string(o.spp) + ")");
  }
  if (o.threads < 0) fail("TruthOptions.threads must be >= 0 (got " + std::to_string(o.threads) + ")");
  const long long samples = o.sample_positions.empty() ? o.spp : static_cast<long long>(o.sample_positions.size());
  if (const std::string why = truth_budget_error(o.width, o.height, samples); !why.empty()) {
    throw Error(ExitCode::unsupported, "truth renderer: " + why);
  }
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(o.background[c])) fail("TruthOptions.background must be finite");
}

}  // namespace

std::string truth_budget_error(int width, int height, long long samples) {
  if (samples > kMaxTruthSpp) {
    return std::to_string(samples) + " samples a pixel is above the cap of " + std::to_string(kMaxTruthSpp) + " (32x32)";
  }
  const long long total = static_cast<long long>(width) * height * samples;
  if (total > scene::kMaxImageSamples) {
    return std::to_string(width) + "x" + std::to_string(height) + " pixels x " + std::to_string(samples) +
           " samples = " + std::to_string(total) + " samples, above the cap of " +
           std::to_string(scene::kMaxImageSamples) + " for one image (about a minute of tracing)";
  }
  return "";
}

CameraRay camera_ray(const glm::dmat4& inverse_view_projection, int width, int height, double px, double py) {
  const double x = 2.0 * px / width - 1.0, y = 1.0 - 2.0 * py / height;
  const glm::dvec4 near_h = inverse_view_projection * glm::dvec4(x, y, -1.0, 1.0);
  const glm::dvec4 far_h = inverse_view_projection * glm::dvec4(x, y, 1.0, 1.0);
  const glm::dvec3 near_point = glm::dvec3(near_h) / near_h.w, far_point = glm::dvec3(far_h) / far_h.w;
  return {near_point, far_point - near_point};
}

std::optional<double> intersect_sphere(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& center,
                                       double radius) {
  const double a = glm::dot(direction, direction);
  if (!(a > 0.0)) return std::nullopt;
  const glm::dvec3 f = origin - center;
  const double b = glm::dot(f, direction);  // half of the textbook b
  const glm::dvec3 perpendicular = f - (b / a) * direction;
  const double discriminant = a * (radius * radius - glm::dot(perpendicular, perpendicular));
  if (discriminant < 0.0) return std::nullopt;
  const double c = glm::dot(f, f) - radius * radius;
  const double q = -b - std::copysign(std::sqrt(discriminant), b);
  double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 >= 0.0 && t0 <= 1.0) return t0;
  if (t1 >= 0.0 && t1 <= 1.0) return t1;
  return std::nullopt;
}

namespace detail {

struct TruthGeometry {
  glm::dmat4 model{1.0}, inverse_model{1.0};
  glm::dmat3 normal_matrix{1.0};
  double orientation = 1.0;           // sign of det(model): a mirroring model matrix flips world-space winding
  std::vector<glm::dvec3> positions;  // world space
  std::vector<glm::dvec3> normals;    // model space
  std::vector<std::uint32_t> indices;
  std::unique_ptr<EmbreeTriangleScene> embree;
  std::optional<AnalyticSphere> sphere;
  TruthLines lines;

  // The mesh hit in double on the triangle Embree's float search found.
  SurfaceHit refine_mesh_hit(const CameraRay& ray, const EmbreeHit& found) const {
    const std::size_t i = std::size_t(found.triangle) * 3;
    const glm::dvec3 &p0 = positions[indices[i]], &p1 = positions[indices[i + 1]], &p2 = positions[indices[i + 2]];
    // Moller-Trumbore in double (Moller and Trumbore, "Fast, Minimum Storage
    // Ray/Triangle Intersection", 1997); u, v weight vertices 1 and 2 as
    // Embree's do. Barycentrics in world space equal those in model space
    // (the map is affine), which is what GL's perspective-correct
    // interpolation of the vertex normals gives.
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    const glm::dvec3 pvec = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, pvec);
    double t = found.t, u = found.u, v = found.v;
    if (std::abs(det) > 1e-300 && std::isfinite(det)) {
      const glm::dvec3 tvec = ray.origin - p0, qvec = glm::cross(tvec, e1);
      u = glm::dot(tvec, pvec) / det;
      v = glm::dot(ray.direction, qvec) / det;
      t = glm::dot(e2, qvec) / det;
    }  // else a ray in the triangle's plane: keep Embree's numbers.
    const glm::dvec3 n =
        (1.0 - u - v) * normals[indices[i]] + u * normals[indices[i + 1]] + v * normals[indices[i + 2]];
    // N * cross(model edges) = cross(world edges) / det(model): the face normal
    // keeps the outward side under a mirroring model matrix.
    const glm::dvec3 face = orientation * glm::cross(e1, e2);
    SurfaceHit hit;
    hit.t = t;
    hit.normal = lighting::safe_normalize(normal_matrix * n, lighting::safe_normalize(face));
    return hit;
  }

  // The nearest of mesh and sphere for `mesh_hit`, Embree's answer for this ray.
  std::optional<SurfaceHit> nearest(const CameraRay& ray, const std::optional<EmbreeHit>& mesh_hit) const {
    std::optional<SurfaceHit> hit;
    if (mesh_hit) hit = refine_mesh_hit(ray, *mesh_hit);
    if (const auto s = intersect_analytic_sphere(ray); s && (!hit || s->t < hit->t)) hit = s;
    return hit;
  }

  // The same for a single ray Embree has not yet seen.
  std::optional<SurfaceHit> nearest(const CameraRay& ray) const {
    std::optional<EmbreeHit> mesh_hit;
    if (embree) mesh_hit = embree->intersect(glm::vec3(ray.origin), glm::vec3(ray.direction), 0.0f, 1.0f);
    return nearest(ray, mesh_hit);
  }

  std::optional<SurfaceHit> intersect_analytic_sphere(const CameraRay& ray) const {
    if (!sphere) return std::nullopt;
    const glm::dvec3 origin = glm::dvec3(inverse_model * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 direction = glm::dmat3(inverse_model) * ray.direction;
    const auto t = intersect_sphere(origin, direction, sphere->center, sphere->radius);
    if (!t) return std::nullopt;
    SurfaceHit hit;
    hit.t = *t;
    hit.normal =
        lighting::safe_normalize(normal_matrix * ((origin + *t * direction - sphere->center) / sphere->radius));
    return hit;
  }
};

}  // namespace detail

using detail::TruthGeometry;

TruthRenderer::TruthRenderer(const TruthScene& scene) : geometry_(std::make_unique<TruthGeometry>()) {
  TruthGeometry& g = *geometry_;
  const auto fail = [](const std::string& what) { throw Error(ExitCode::input, "truth renderer: " + what); };
  if (!finite(scene.model)) fail("TruthScene.model has a non-finite entry");
  const double det = glm::determinant(glm::dmat3(scene.model));
  if (!(std::abs(det) > 1e-300))
    fail("TruthScene.model is singular (det of its 3x3 part is " + std::to_string(det) + ")");
  g.model = scene.model;
  g.inverse_model = glm::inverse(scene.model);
  g.normal_matrix = glm::transpose(glm::inverse(glm::dmat3(scene.model)));
  g.orientation = det > 0.0 ? 1.0 : -1.0;

  if (scene.mesh != nullptr) {
    const models::Mesh& mesh = *scene.mesh;
    const std::string label = "mesh '" + mesh.name + "'";
    if (mesh.normals.size() != mesh.positions.size()) {
      fail(label + ": " + std::to_string(mesh.normals.size()) + " normals for " +
           std::to_string(mesh.positions.size()) + " positions (expected one per position)");
    }
    if (mesh.indices.size() % 3 != 0) {
      fail(label + ": " + std::to_string(mesh.indices.size()) + " indices is not a multiple of 3");
    }
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
      if (mesh.indices[i] >= mesh.positions.size()) {
        fail(label + ": indices[" + std::to_string(i) + "] = " + std::to_string(mesh.indices[i]) +
             " is out of range (" + std::to_string(mesh.positions.size()) + " positions)");
      }
    }
    g.positions.reserve(mesh.positions.size());
    g.normals.reserve(mesh.normals.size());
    std::vector<glm::vec3> world_float;
    world_float.reserve(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::dvec3 p = glm::dvec3(scene.model * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0));
      if (!finite(p) || !finite(glm::dvec3(mesh.normals[i]))) {
        fail(label + ": vertex " + std::to_string(i) + " has a non-finite position or normal");
      }
      g.positions.push_back(p);
      g.normals.emplace_back(mesh.normals[i]);
      world_float.emplace_back(p);
    }
    g.indices = mesh.indices;
    if (!g.indices.empty()) g.embree = std::make_unique<EmbreeTriangleScene>(world_float, g.indices, label);
  }

  if (scene.sphere) {
    if (!(scene.sphere->radius > 0.0) || !std::isfinite(scene.sphere->radius) || !finite(scene.sphere->center)) {
      fail("TruthScene.sphere needs a finite centre and a positive radius (got radius " +
           std::to_string(scene.sphere->radius) + ")");
    }
    g.sphere = scene.sphere;
  }

  const TruthLines& lines = scene.lines;
  const auto check_width = [&](const char* field, double w) {
    if (!(w >= 0.0) || !std::isfinite(w)) fail(std::string("TruthLines.") + field + " must be finite and >= 0");
  };
  check_width("crease_width", lines.crease_width);
  check_width("silhouette_width", lines.silhouette_width);
  check_width("boundary_width", lines.boundary_width);
  if (!std::isfinite(lines.depth_bias)) fail("TruthLines.depth_bias must be finite");
  if (lines.visibility != LineVisibility::segment_point && lines.visibility != LineVisibility::sample) {
    fail("TruthLines.visibility is not a LineVisibility value");
  }
  if (!finite(lines.color)) fail("TruthLines.color must be finite");
  for (const auto* set : {&lines.creases, &lines.silhouettes, &lines.boundaries})
    for (const auto& s : *set)
      if (!finite(s[0]) || !finite(s[1])) fail("TruthLines: a segment has a non-finite end point");
  g.lines = lines;
}

TruthRenderer::~TruthRenderer() = default;
TruthRenderer::TruthRenderer(TruthRenderer&&) noexcept = default;
TruthRenderer& TruthRenderer::operator=(TruthRenderer&&) noexcept = default;

ImageF TruthRenderer::render(const scene::Camera& camera, const lighting::Vec3& light, const Shader& shader,
                             const TruthOptions& options) const {
  const ImageD exact = render_double(camera, light, shader, options);
  ImageF image(exact.width, exact.height, exact.channels);
  std::transform(exact.pixels.begin(), exact.pixels.end(), image.pixels.begin(), [](double v) { return float(v); });
  return image;
}

namespace {

// What every row of one render shares; read-only once made.
struct Frame {
  const TruthGeometry& g;
  const scene::Camera& camera;
  const lighting::Vec3& light;
  const Shader& shader;
  const TruthOptions& options;
  int width = 0, height = 0;
  glm::dmat4 inverse_view_projection{1.0};
  LineBins bins;
  double line_bias = 0.0;  // in linear view depth
  int spp = 1;             // samples a pixel
  int grid = 1;            // n of the n x n grid (1 with custom sample positions)

  // Linear view depth: distance along the gaze from the eye's plane, as the
  // GL line pass linearises its depths.
  double view_depth(const glm::dvec3& p) const { return glm::dot(p - camera.eye, camera.gaze); }
};

Frame make_frame(const TruthGeometry& g, const scene::Camera& camera, const lighting::Vec3& light, const Shader& shader,
                 const TruthOptions& options) {
  const glm::dmat4 view_projection = camera.projection * camera.view;
  Frame f{g, camera, light, shader, options, options.width, options.height, glm::dmat4(1.0), LineBins{}, 0.0, 1, 1};
  f.inverse_view_projection = glm::inverse(view_projection);
  if (!finite(f.inverse_view_projection)) {
    throw Error(ExitCode::input, "truth renderer: the camera's projection * view is not invertible");
  }
  f.bins = bin_lines(g.lines, g.model, view_projection, f.width, f.height);
  f.line_bias = g.lines.depth_bias * (camera.far_plane - camera.near_plane);
  const bool custom = !options.sample_positions.empty();
  f.spp = custom ? int(options.sample_positions.size()) : options.spp;
  f.grid = custom ? 1 : int(std::lround(std::sqrt(double(f.spp))));
  return f;
}

// Where the samples of row y lie, in pixels (top-left origin), pixel by
// pixel: the given offsets, the centres of an n x n grid, or one jittered
// point in each grid cell. The jitter is drawn from std::mt19937 seeded by
// the row alone (the same image for any thread count) through unit_random,
// whose output the C++ standard fixes (std::uniform_real_distribution's it
// does not).
void row_sample_positions(const Frame& f, int y, std::vector<glm::dvec2>& positions) {
  std::size_t k = 0;
  if (!f.options.sample_positions.empty()) {
    for (int x = 0; x < f.width; ++x) {
      for (const glm::dvec2& offset : f.options.sample_positions) positions[k++] = glm::dvec2(x + offset.x, y + offset.y);
    }
    return;
  }
  std::mt19937 random(std::uint32_t(y) * 2654435761u + 1u);
  const int n = f.grid;
  for (int x = 0; x < f.width; ++x) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double ox = f.options.jitter ? unit_random(random) : 0.5;
        const double oy = f.options.jitter ? unit_random(random) : 0.5;
        positions[k++] = glm::dvec2(x + (i + ox) / n, y + (j + oy) / n);
      }
    }
  }
}

// True when some visible line covers the sample at pixel position p of
// pixel (x, y); surface_depth: the view depth of the sample's surface
// (infinity for a miss), used by LineVisibility::sample.
bool line_covers(const Frame& f, const glm::dvec2& p, int x, int y, double surface_depth) {
  for (const std::uint32_t index : f.bins.at(x, y)) {
    const ScreenSegment& s = f.bins.segments[index];
    const glm::dvec2 ab = s.b - s.a;
    const double len2 = glm::dot(ab, ab);
    const double along = len2 > 0.0 ? std::clamp(glm::dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
    const glm::dvec2 closest = s.a + along * ab;
    if (glm::dot(p - closest, p - closest) > s.half_width * s.half_width) continue;
    // The segment's point under `closest`: its window depth is affine in
    // screen space; unprojecting gives the point itself.
    const double window_depth = s.depth_a + along * (s.depth_b - s.depth_a);
    const glm::dvec4 h = f.inverse_view_projection * glm::dvec4(2.0 * closest.x / f.width - 1.0,
                                                                1.0 - 2.0 * closest.y / f.height,
                                                                2.0 * window_depth - 1.0, 1.0);
    const double line_depth = f.view_depth(glm::dvec3(h) / h.w);
    double occluder_depth = surface_depth;
    if (f.g.lines.visibility == LineVisibility::segment_point) {
      // The surface along the ray through the segment point itself: exact,
      // where the GL pass looks at its depth buffer around that point.
      const CameraRay ray = camera_ray(f.inverse_view_projection, f.width, f.height, closest.x, closest.y);
      const auto hit = f.g.nearest(ray);
      occluder_depth = hit ? f.view_depth(ray.origin + hit->t * ray.direction) : std::numeric_limits<double>::infinity();
    }
    // One colour for every class: the first covering, visible line decides.
    if (line_depth - f.line_bias <= occluder_depth) return true;
  }
  return false;
}

// One sample, given its camera ray and Embree's answer for the mesh.
glm::dvec4 shade_sample(const Frame& f, int x, int y, const glm::dvec2& position, const CameraRay& ray,
                        const std::optional<EmbreeHit>& mesh_hit) {
  const std::optional<SurfaceHit> hit = f.g.nearest(ray, mesh_hit);
  const glm::dvec3 point = hit ? ray.origin + hit->t * ray.direction : glm::dvec3(0.0);
  if (!f.bins.segments.empty()) {
    const double depth = hit ? f.view_depth(point) : std::numeric_limits<double>::infinity();
    if (line_covers(f, position, x, y, depth)) return glm::dvec4(f.g.lines.color, 1.0);
  }
  if (!hit) return f.options.background;
  const glm::dvec3 v =
      f.camera.orthographic ? -f.camera.gaze : lighting::safe_normalize(f.camera.eye - point, -f.camera.gaze);
  return glm::dvec4(f.shader(hit->normal, f.light, v), 1.0);
}

// A thread's buffers for one row, made once per thread.
struct RowScratch {
  static constexpr int packet = EmbreeTriangleScene::packet_size;
  explicit RowScratch(const Frame& f)
      : positions(std::size_t(f.width) * std::size_t(f.spp)), rays(positions.size()), sums(std::size_t(f.width)) {}
  std::vector<glm::dvec2> positions;
  std::vector<CameraRay> rays;
  std::vector<glm::dvec4> sums;  // per pixel of the row
  std::array<glm::vec3, packet> origins{}, directions{};
  std::array<std::optional<EmbreeHit>, packet> mesh_hits{};
};

// Row y of the image: its samples, traced eight at a time (neighbours in a
// packet are coherent), shaded and box-filtered into their pixels.
void render_row(const Frame& f, int y, RowScratch& s, ImageD& image) {
  row_sample_positions(f, y, s.positions);
  for (std::size_t k = 0; k < s.positions.size(); ++k) {
    s.rays[k] = camera_ray(f.inverse_view_projection, f.width, f.height, s.positions[k].x, s.positions[k].y);
  }
  std::fill(s.sums.begin(), s.sums.end(), glm::dvec4(0.0));
  const std::size_t row_samples = s.positions.size();
  for (std::size_t first = 0; first < row_samples; first += RowScratch::packet) {
    const int count = int(std::min<std::size_t>(RowScratch::packet, row_samples - first));
    if (f.g.embree) {
      for (int q = 0; q < count; ++q) {
        s.origins[q] = glm::vec3(s.rays[first + q].origin);
        s.directions[q] = glm::vec3(s.rays[first + q].direction);
      }
      f.g.embree->intersect_packet(s.origins.data(), s.directions.data(), count, 0.0f, 1.0f, s.mesh_hits.data());
    }
    for (int q = 0; q < count; ++q) {
      const std::size_t sample = first + std::size_t(q);
      const int x = int(sample / std::size_t(f.spp));
      s.sums[std::size_t(x)] += shade_sample(f, x, y, s.positions[sample], s.rays[sample], s.mesh_hits[q]);
    }
  }
  const double inv_spp = 1.0 / f.spp;
  for (int x = 0; x < f.width; ++x) {
    const glm::dvec4 mean = s.sums[std::size_t(x)] * inv_spp;
    for (int c = 0; c < 4; ++c) image.at(x, y, c) = mean[c];
  }
}

}  // namespace

ImageD TruthRenderer::render_double(const scene::Camera& camera, const lighting::Vec3& light, const Shader& shader,
                                    const TruthOptions& options) const {
  check_options(options);
  if (!shader) throw Error(ExitCode::internal, "truth renderer: render() called without a shader");
  const Frame frame = make_frame(*geometry_, camera, light, shader, options);
  ImageD image(frame.width, frame.height, 4);
  const int threads = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
  parallel_for(
      frame.height, threads, [&] { return RowScratch(frame); },
      [&](RowScratch& scratch, int y) { render_row(frame, y, scratch, image); });
  return image;
}

}  // namespace gooch::truth
