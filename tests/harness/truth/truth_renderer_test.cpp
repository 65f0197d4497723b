// Tests of the ground-truth renderer (harness/truth/truth_renderer.h): every
// expected value is derived here from the renderer's documented conventions
// (pixel -> ray mapping, capsule coverage, regular sample grid), not copied
// from its output.
#include "harness/truth/truth_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/portable_random.h"
#include "lighting/lambert.h"
#include "models/procedural.h"

namespace gooch::truth {
namespace {

// A box whose bounding sphere (fit_camera's fit) is the unit sphere: half-size 1/sqrt(3).
const models::Bounds unit_sphere_bounds{glm::vec3(-0.57735027f), glm::vec3(0.57735027f)};

// The pixel-centre ray, written out from the documented mapping: NDC
// (2*px/W - 1, 1 - 2*py/H) unprojected at z = -1 and z = +1.
struct TestRay {
  glm::dvec3 near_point, far_point;
};
TestRay pixel_centre_ray(const scene::Camera& camera, int width, int height, int x, int y) {
  const glm::dmat4 unproject = glm::inverse(camera.projection * camera.view);
  const double nx = (2.0 * x + 1.0) / width - 1.0, ny = 1.0 - (2.0 * y + 1.0) / height;
  const glm::dvec4 a = unproject * glm::dvec4(nx, ny, -1.0, 1.0), b = unproject * glm::dvec4(nx, ny, 1.0, 1.0);
  return {glm::dvec3(a) / a.w, glm::dvec3(b) / b.w};
}

// Geometric ray-sphere test on the unit direction: the closest approach of the
// ray to the centre, then back along the ray by the half chord.
std::optional<glm::dvec3> hit_sphere(const TestRay& ray, const glm::dvec3& centre, double radius) {
  const double length = glm::length(ray.far_point - ray.near_point);
  const glm::dvec3 d = (ray.far_point - ray.near_point) / length;
  const double along = glm::dot(centre - ray.near_point, d);
  const glm::dvec3 closest = ray.near_point + along * d;
  const double miss2 = glm::dot(closest - centre, closest - centre);
  if (miss2 > radius * radius) return std::nullopt;
  const double t = along - std::sqrt(radius * radius - miss2);
  if (t < 0.0 || t > length) return std::nullopt;
  return ray.near_point + t * d;
}

Shader lambert_shader(const lighting::LambertParams& p) {
  return [p](const lighting::Vec3& n, const lighting::Vec3& l, const lighting::Vec3& v) {
    return lighting::lambert(p, n, l, v);
  };
}

// Checks every pixel centre of an analytic-sphere render against the sphere
// intersected and shaded here.
void expect_sphere_matches_lambert(const scene::Camera& camera, const glm::dmat4& model, const glm::dvec3& centre,
                                   double radius) {
  const int width = 48, height = 40;
  TruthScene scene;
  scene.model = model;
  scene.sphere = AnalyticSphere{};
  const TruthRenderer renderer(scene);
  const lighting::LambertParams params{lighting::Color(0.8, 0.6, 0.4), 0.15};
  const lighting::Vec3 light = scene::paper_light_direction(camera);
  TruthOptions options;
  options.width = width;
  options.height = height;
  options.spp = 1;
  options.background = glm::dvec4(0.1, 0.2, 0.3, 1.0);
  const ImageD image = renderer.render_double(camera, light, lambert_shader(params), options);

  int hits = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const TestRay ray = pixel_centre_ray(camera, width, height, x, y);
      const auto p = hit_sphere(ray, centre, radius);
      glm::dvec3 expected = glm::dvec3(options.background);
      if (p) {
        ++hits;
        const glm::dvec3 n = (*p - centre) / radius;
        const glm::dvec3 v = camera.orthographic ? -camera.gaze : glm::normalize(camera.eye - *p);
        expected = lighting::lambert(params, n, light, v);
      }
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(image.at(x, y, c), expected[c], 1e-12) << "pixel " << x << "," << y;
      ASSERT_EQ(image.at(x, y, 3), 1.0);
    }
  }
  // The fitted view shows the whole sphere with a margin: hits and misses both.
  EXPECT_GT(hits, width * height / 4);
  EXPECT_LT(hits, width * height);
}

TEST(TruthSphere, AnalyticSphereMatchesLambertAtPixelCentresPerspective) {
  scene::CameraSpec spec;
  spec.view_direction = glm::dvec3(-0.3, -0.2, -1.0);
  const scene::Camera camera = scene::fit_camera(unit_sphere_bounds, spec, 48.0 / 40.0);
  expect_sphere_matches_lambert(camera, glm::dmat4(1.0), glm::dvec3(0.0), 1.0);
}

TEST(TruthSphere, AnalyticSphereMatchesLambertAtPixelCentresOrthographicWithModelMatrix) {
  scene::CameraSpec spec;
  spec.orthographic = true;
  const scene::Camera camera = scene::fit_camera(unit_sphere_bounds, spec, 48.0 / 40.0);
  // The model matrix applies to the sphere: a uniformly scaled, moved sphere.
  const glm::dvec3 centre(0.2, -0.1, 0.05);
  const glm::dmat4 model = glm::scale(glm::translate(glm::dmat4(1.0), centre), glm::dvec3(0.7));
  expect_sphere_matches_lambert(camera, model, centre, 0.7);
}

TEST(TruthSphere, TessellatedSphereConvergesToAnalyticSphere) {
  const int size = 64;
  scene::CameraSpec spec;
  spec.view_direction = glm::dvec3(-0.2, 0.5, -1.0);  // off the poles, so fans and bands both show
  const scene::Camera camera = scene::fit_camera(unit_sphere_bounds, spec, 1.0);
  const lighting::Vec3 light = scene::paper_light_direction(camera);
  const Shader shader = lambert_shader(lighting::LambertParams{});
  TruthOptions options;
  options.width = options.height = size;
  options.spp = 4;
  options.threads = 2;
  options.background = glm::dvec4(1.0, 1.0, 1.0, 0.0);  // alpha = coverage
  TruthScene analytic_scene;
  analytic_scene.sphere = AnalyticSphere{};
  const ImageD reference = TruthRenderer(analytic_scene).render_double(camera, light, shader, options);

  // Two errors, kept apart: shading over pixels both images cover fully
  // (chord positions and interpolated normals), and coverage (the inscribed
  // polygon's outline against the circle's), whose sample counts step.
  std::vector<double> shading, coverage;
  for (const int segments : {6, 12, 24, 48, 96}) {
    const models::Mesh mesh = models::uv_sphere(segments, segments / 2);
    TruthScene scene;
    scene.mesh = &mesh;
    const ImageD image = TruthRenderer(scene).render_double(camera, light, shader, options);
    double sum2 = 0.0, coverage_difference = 0.0;
    int interior = 0;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        coverage_difference += std::abs(image.at(x, y, 3) - reference.at(x, y, 3));
        if (image.at(x, y, 3) != 1.0 || reference.at(x, y, 3) != 1.0) continue;
        ++interior;
        for (int c = 0; c < 3; ++c) sum2 += std::pow(image.at(x, y, c) - reference.at(x, y, c), 2);
      }
    }
    ASSERT_GT(interior, size * size / 3);
    shading.push_back(std::sqrt(sum2 / (3.0 * interior)));
    coverage.push_back(coverage_difference);
  }
  std::ostringstream trace;
  trace << "shading RMS:";
  for (const double e : shading) trace << ' ' << e;
  trace << "; coverage difference (pixels):";
  for (const double e : coverage) trace << ' ' << e;
  SCOPED_TRACE(trace.str());
  for (std::size_t i = 1; i < shading.size(); ++i) {
    // Chord and normal-interpolation errors are O(h^2) in the edge length h:
    // halving h should quarter the error; demand at least half that rate.
    EXPECT_LT(shading[i], 0.5 * shading[i - 1]) << "level " << i;
    EXPECT_LE(coverage[i], coverage[i - 1]) << "level " << i;
  }
  EXPECT_LT(coverage.back(), coverage.front());
}

// An orthographic camera whose world units are pixels: world (X, Y) lands at
// pixel position (X, -Y), so segments can be placed on exact pixel positions.
scene::Camera pixel_camera(int width, int height) {
  scene::Camera c;
  c.orthographic = true;
  c.eye = glm::dvec3(0.0, 0.0, 10.0);
  c.gaze = glm::dvec3(0.0, 0.0, -1.0);
  c.near_plane = 1.0;
  c.far_plane = 20.0;
  c.view = glm::lookAt(c.eye, glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0));
  c.projection = glm::ortho(0.0, double(width), -double(height), 0.0, c.near_plane, c.far_plane);
  return c;
}

std::array<glm::dvec3, 2> pixel_segment(glm::dvec2 a, glm::dvec2 b, double z = 0.0) {
  return {glm::dvec3(a.x, -a.y, z), glm::dvec3(b.x, -b.y, z)};
}

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double s = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + s * ab));
}

const Shader unused_shader = [](const lighting::Vec3&, const lighting::Vec3&, const lighting::Vec3&) {
  return lighting::Color(0.5);
};

TEST(TruthLineCoverage, SegmentCoversPixelCentresWithinHalfWidthOnly) {
  const int width = 40, height = 32;
  const glm::dvec2 a(6.3, 5.2), b(33.1, 24.9);
  const double line_width = 3.4;
  TruthScene scene;
  scene.lines.silhouettes.push_back(pixel_segment(a, b));
  scene.lines.silhouette_width = line_width;
  TruthOptions options;
  options.width = width;
  options.height = height;
  options.spp = 1;
  const ImageD image = TruthRenderer(scene).render_double(pixel_camera(width, height), glm::dvec3(0.0, 0.0, 1.0),
                                                          unused_shader, options);
  int covered = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double d = distance_to_segment(glm::dvec2(x + 0.5, y + 0.5), a, b);
      ASSERT_GT(std::abs(d - 0.5 * line_width), 1e-9) << "test layout puts a pixel centre on the edge";
      const double expected = d <= 0.5 * line_width ? 0.0 : 1.0;  // black line on white
      covered += d <= 0.5 * line_width;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(image.at(x, y, c), expected) << "pixel " << x << "," << y << " d=" << d;
    }
  }
  EXPECT_GT(covered, 60);  // about length * width = 34 * 3.4 pixels
}

// A square of surface at z = 0 over pixels [8, 24) x [8, 24), facing the camera.
models::Mesh square_in_pixels() {
  models::Mesh m;
  m.name = "square";
  m.positions = {{8.0f, -8.0f, 0.0f}, {8.0f, -24.0f, 0.0f}, {24.0f, -24.0f, 0.0f}, {24.0f, -8.0f, 0.0f}};
  m.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST(TruthLineCoverage, SegmentBehindSurfaceIsHiddenAndOnOrInFrontIsShown) {
  const int width = 32, height = 32;
  const models::Mesh square = square_in_pixels();
  const lighting::Color surface(0.25, 0.5, 0.75);
  const Shader flat = [&](const lighting::Vec3&, const lighting::Vec3&, const lighting::Vec3&) { return surface; };
  TruthOptions options;
  options.width = width;
  options.height = height;
  options.spp = 1;
  // Three horizontal lines across the whole image at rows 12, 16 and 20: one
  // unit behind the square, on it, and one unit in front of it. The camera's
  // depth range is 19 units, so "behind by one" is 1/19 of it, far beyond
  // default_line_depth_bias; "on it" is 0, within it. Both visibility rules
  // agree here: the square is flat.
  TruthScene scene;
  scene.mesh = &square;
  scene.lines.boundaries = {pixel_segment({-5.0, 12.5}, {40.0, 12.5}, -1.0),
                            pixel_segment({-5.0, 16.5}, {40.0, 16.5}, 0.0),
                            pixel_segment({-5.0, 20.5}, {40.0, 20.5}, 1.0)};
  scene.lines.boundary_width = 0.8;
  for (const LineVisibility visibility : {LineVisibility::segment_point, LineVisibility::sample}) {
    scene.lines.visibility = visibility;
    SCOPED_TRACE(visibility == LineVisibility::sample ? "sample" : "segment_point");
    const ImageD image =
        TruthRenderer(scene).render_double(pixel_camera(width, height), glm::dvec3(0.0, 0.0, 1.0), flat, options);
    for (int x = 0; x < width; ++x) {
      const bool on_square = x >= 8 && x < 24;
      // Behind: hidden by the square, drawn where only background is behind it.
      EXPECT_EQ(image.at(x, 12, 0), on_square ? surface.x : 0.0) << "x=" << x;
      EXPECT_EQ(image.at(x, 16, 0), 0.0) << "x=" << x;
      EXPECT_EQ(image.at(x, 20, 0), 0.0) << "x=" << x;
      // Rows without a line: the square or the background.
      EXPECT_EQ(image.at(x, 14, 2), on_square ? surface.z : 1.0) << "x=" << x;
    }
  }
}

TEST(TruthLineCoverage, SilhouetteKeepsItsInnerHalfOnlyWhenTestedAtTheSegmentPoint) {
  const int size = 40;
  const double radius = 12.0, line_width = 3.0;
  const glm::dvec2 centre(20.0, 20.0);  // pixel position of the sphere's centre
  // An orthographic view of a sphere flattened to half depth by the model
  // matrix (so it fits between pixel_camera's near and far planes): its
  // silhouette is still the circle of `radius` facing the camera. Drawn as a
  // polygon circumscribed about that circle, so every segment point lies on
  // or just outside the surface.
  const int sides = 64;
  const double corner = radius / std::cos(std::acos(-1.0) / sides);
  TruthScene scene;
  scene.sphere = AnalyticSphere{glm::dvec3(centre.x, -centre.y, 0.0), radius};
  scene.model = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.0, 0.5));
  for (int i = 0; i < sides; ++i) {
    const double a0 = 2.0 * std::acos(-1.0) * i / sides, a1 = 2.0 * std::acos(-1.0) * (i + 1) / sides;
    scene.lines.silhouettes.push_back(pixel_segment(centre + corner * glm::dvec2(std::cos(a0), std::sin(a0)),
                                                    centre + corner * glm::dvec2(std::cos(a1), std::sin(a1))));
  }
  scene.lines.silhouette_width = line_width;
  const lighting::Color surface(0.5, 0.5, 0.5);
  const Shader flat = [&](const lighting::Vec3&, const lighting::Vec3&, const lighting::Vec3&) { return surface; };
  TruthOptions options;
  options.width = options.height = size;
  options.spp = 1;
  for (const LineVisibility visibility : {LineVisibility::segment_point, LineVisibility::sample}) {
    scene.lines.visibility = visibility;
    SCOPED_TRACE(visibility == LineVisibility::sample ? "sample" : "segment_point");
    const ImageD image =
        TruthRenderer(scene).render_double(pixel_camera(size, size), glm::dvec3(0.0, 0.0, 1.0), flat, options);
    int inner = 0, outer = 0;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        // Distance of the pixel centre from the circle; the polygon stays
        // within corner - radius (0.015 px) of it, far inside these margins.
        const double r = glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre) - radius;
        if (r > 0.2 && r < 0.5 * line_width - 0.2) {
          ++outer;  // over the background: shown by both rules
          EXPECT_EQ(image.at(x, y, 0), 0.0) << x << "," << y;
        } else if (r < -0.2 && r > -0.5 * line_width + 0.2) {
          // Over the sphere, whose surface there is nearer than the edge by
          // sqrt(radius^2 - (radius + r)^2) / 2 >= 1.0, far beyond the bias.
          ++inner;
          EXPECT_EQ(image.at(x, y, 0), visibility == LineVisibility::segment_point ? 0.0 : surface.x) << x << "," << y;
        } else if (r < -0.5 * line_width - 0.2) {
          EXPECT_EQ(image.at(x, y, 0), surface.x) << x << "," << y;  // inside, off the line
        }
      }
    }
    // Both bands are annuli 1.1 px wide, of area about 2 pi 12 * 1.1 = 83 pixels.
    EXPECT_GT(inner, 60);
    EXPECT_GT(outer, 60);
  }
}

TEST(TruthLineCoverage, SupersamplingGivesFractionalCoverageAtEdges) {
  const int width = 24, height = 8;
  // A vertical line at x = 10.2, one pixel wide: it covers x in [9.7, 10.7],
  // so column 9 is partly, column 10 mostly covered.
  const double line_x = 10.2, line_width = 1.0;
  TruthScene scene;
  scene.lines.creases.push_back(pixel_segment({line_x, -10.0}, {line_x, 20.0}));
  scene.lines.crease_width = line_width;
  TruthOptions options;
  options.width = width;
  options.height = height;
  options.spp = 16;
  // A transparent background: alpha is the coverage, as an MSAA resolve averages it.
  options.background = glm::dvec4(1.0, 1.0, 1.0, 0.0);
  const ImageD image = TruthRenderer(scene).render_double(pixel_camera(width, height), glm::dvec3(0.0, 0.0, 1.0),
                                                          unused_shader, options);
  int fractional = 0;
  for (int x = 0; x < width; ++x) {
    // The documented regular grid: sub-cell centres x + (i + 0.5)/4.
    int covered = 0;
    for (int i = 0; i < 4; ++i) covered += std::abs(x + (i + 0.5) / 4.0 - line_x) <= 0.5 * line_width;
    const double expected = 1.0 - covered / 4.0;
    fractional += expected > 0.0 && expected < 1.0;
    for (int y = 0; y < height; ++y) {
      ASSERT_NEAR(image.at(x, y, 1), expected, 1e-15) << "x=" << x;
      ASSERT_NEAR(image.at(x, y, 3), covered / 4.0, 1e-15) << "x=" << x;
    }
  }
  EXPECT_EQ(fractional, 2);
  EXPECT_NEAR(image.at(9, 3, 0), 0.75, 1e-15);   // one of four columns covered
  EXPECT_NEAR(image.at(10, 3, 0), 0.25, 1e-15);  // three of four
}

TEST(TruthLineCoverage, SegmentsAreClippedAtTheNearPlane) {
  const int width = 64, height = 48;
  scene::Camera camera;
  camera.eye = glm::dvec3(0.0, 0.0, 5.0);
  camera.gaze = glm::dvec3(0.0, 0.0, -1.0);
  camera.near_plane = 0.5;
  camera.far_plane = 20.0;
  camera.view = glm::lookAt(camera.eye, glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0));
  camera.projection = glm::perspective(glm::radians(40.0), double(width) / height, camera.near_plane, camera.far_plane);
  TruthOptions options;
  options.width = width;
  options.height = height;
  options.spp = 1;
  // From behind the eye (z = 10) to the origin plane, right of the axis.
  // Unclipped, the perspective divide would throw the end behind the eye to
  // the left half of the image; clipped, the line runs from the right edge of
  // the image to the projection of (0.5, 0, 0).
  TruthScene scene;
  scene.lines.silhouettes.push_back({glm::dvec3(0.5, 0.0, 10.0), glm::dvec3(0.5, 0.0, 0.0)});
  scene.lines.silhouette_width = 2.0;
  const ImageD image = TruthRenderer(scene).render_double(camera, glm::dvec3(0.0, 0.0, 1.0), unused_shader, options);
  const glm::dvec4 end = camera.projection * camera.view * glm::dvec4(0.5, 0.0, 0.0, 1.0);
  const double end_x = (end.x / end.w + 1.0) * 0.5 * width;  // pixel position of the near end
  ASSERT_GT(end_x, width / 2.0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (image.at(x, y, 0) != 0.0) continue;
      EXPECT_GE(x + 0.5, end_x - 1.0) << "covered left of the segment's visible end: " << x << "," << y;
      EXPECT_NEAR(y + 0.5, height / 2.0, 1.0) << x << "," << y;
    }
  }
  // The two middle rows' centres lie 0.5 from the line: covered from the end to the right edge.
  for (int x = int(std::ceil(end_x)); x < width; ++x) {
    EXPECT_EQ(image.at(x, height / 2 - 1, 0), 0.0) << "x=" << x;
    EXPECT_EQ(image.at(x, height / 2, 0), 0.0) << "x=" << x;
  }
}

TEST(TruthMesh, NormalMatrixAndFaceNormalFallback) {
  const int size = 32;
  models::Mesh square = square_in_pixels();
  const Shader normal_as_colour = [](const lighting::Vec3& n, const lighting::Vec3&, const lighting::Vec3&) {
    return n;
  };
  TruthOptions options;
  options.width = options.height = size;
  options.spp = 1;
  options.background = glm::dvec4(0.0);
  const scene::Camera camera = pixel_camera(size, size);

  // Tilted vertex normals under a non-uniform scale diag(1/2, 1, 1): the world
  // normal is its inverse transpose diag(2, 1, 1) times n, renormalised.
  const glm::dvec3 tilted = glm::normalize(glm::dvec3(1.0, 0.0, 1.0));
  square.normals.assign(4, glm::vec3(tilted));
  TruthScene scene;
  scene.mesh = &square;
  scene.model = glm::scale(glm::dmat4(1.0), glm::dvec3(0.5, 1.0, 1.0));
  const glm::dvec3 expected =
      glm::normalize(glm::dmat3(glm::dvec3(2.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(0.0, 0.0, 1.0)) *
                     glm::dvec3(glm::vec3(tilted)));
  const ImageD scaled =
      TruthRenderer(scene).render_double(camera, glm::dvec3(0.0, 0.0, 1.0), normal_as_colour, options);
  // The squeezed square spans pixel x in [4, 12).
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(scaled.at(7, 16, c), expected[c], 1e-12);
  EXPECT_EQ(scaled.at(20, 16, 3), 0.0);  // beyond the squeezed square: background

  // Zero vertex normals: the face normal, outward by the counter-clockwise winding.
  square.normals.assign(4, glm::vec3(0.0f));
  scene.model = glm::dmat4(1.0);
  const ImageD flat = TruthRenderer(scene).render_double(camera, glm::dvec3(0.0, 0.0, 1.0), normal_as_colour, options);
  EXPECT_EQ(flat.at(16, 16, 0), 0.0);
  EXPECT_EQ(flat.at(16, 16, 1), 0.0);
  EXPECT_EQ(flat.at(16, 16, 2), 1.0);
}

TEST(TruthSampling, JitteredRenderIsTheSameForAnyThreadCount) {
  TruthScene scene;
  scene.sphere = AnalyticSphere{};
  const scene::Camera camera = scene::fit_camera(unit_sphere_bounds, scene::CameraSpec{}, 1.0);
  const Shader shader = lambert_shader(lighting::LambertParams{});
  TruthOptions options;
  options.width = options.height = 24;
  options.spp = 4;
  options.jitter = true;
  options.threads = 1;
  const TruthRenderer renderer(scene);
  const ImageF one = renderer.render(camera, scene::paper_light_direction(camera), shader, options);
  options.threads = 3;
  const ImageF three = renderer.render(camera, scene::paper_light_direction(camera), shader, options);
  EXPECT_EQ(one.pixels, three.pixels);
  options.jitter = false;
  const ImageF regular = renderer.render(camera, scene::paper_light_direction(camera), shader, options);
  EXPECT_NE(one.pixels, regular.pixels);  // the jitter moved samples across the silhouette
}

// The jitter comes from std::mt19937 seeded per row through unit_random
// (harness/core/portable_random.h), whose outputs the standard fixes: the
// sample of each pixel is found again here from the engine alone. An
// orthographic view of the unit sphere down -z makes the hit normal's x, y
// the sample's world position, and the shader returns them as colour.
TEST(TruthSampling, JitterIsDrawnFromThePortableGenerator) {
  TruthScene scene;
  scene.sphere = AnalyticSphere{};
  scene::Camera camera;
  camera.orthographic = true;
  camera.eye = glm::dvec3(0.0, 0.0, 3.0);
  camera.gaze = glm::dvec3(0.0, 0.0, -1.0);
  camera.near_plane = 1.0;
  camera.far_plane = 5.0;
  camera.view = glm::lookAt(camera.eye, glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0));
  camera.projection = glm::ortho(-1.0, 1.0, -1.0, 1.0, camera.near_plane, camera.far_plane);
  const Shader position_as_colour = [](const lighting::Vec3& n, const lighting::Vec3&, const lighting::Vec3&) {
    return lighting::Color(n.x, n.y, 0.0);
  };
  TruthOptions options;
  options.width = options.height = 16;
  options.spp = 1;
  options.jitter = true;
  const ImageD image = TruthRenderer(scene).render_double(camera, glm::dvec3(0.0, 0.0, 1.0), position_as_colour, options);
  int checked = 0;
  for (int y = 4; y < 12; ++y) {
    std::mt19937 engine(std::uint32_t(y) * 2654435761u + 1u);
    for (int x = 0; x < 16; ++x) {
      const double px = x + unit_random(engine), py = y + unit_random(engine);
      const double wx = 2.0 * px / 16 - 1.0, wy = 1.0 - 2.0 * py / 16;
      if (wx * wx + wy * wy > 0.9) continue;  // off the sphere or close to its rim
      EXPECT_NEAR(image.at(x, y, 0), wx, 1e-12) << "pixel " << x << "," << y;
      EXPECT_NEAR(image.at(x, y, 1), wy, 1e-12) << "pixel " << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(TruthSampling, InvalidInputIsReportedWithTheField) {
  TruthScene scene;
  scene.sphere = AnalyticSphere{};
  const TruthRenderer renderer(scene);
  const scene::Camera camera = scene::fit_camera(unit_sphere_bounds, scene::CameraSpec{}, 1.0);
  TruthOptions options;
  options.width = options.height = 8;
  options.spp = 3;
  try {
    renderer.render(camera, glm::dvec3(0.0, 0.0, 1.0), unused_shader, options);
    FAIL() << "spp = 3 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("TruthOptions.spp"), std::string::npos) << e.what();
  }

  models::Mesh broken = square_in_pixels();
  broken.indices.back() = 9;
  TruthScene broken_scene;
  broken_scene.mesh = &broken;
  try {
    const TruthRenderer renderer_of_broken(broken_scene);
    FAIL() << "out-of-range index accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("indices[5]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("square"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gooch::truth
