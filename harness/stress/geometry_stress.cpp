#include "harness/stress/geometry_stress.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>

#include "harness/core/printf_text.h"
#include "harness/gl/gl.h"
#include "harness/scene/camera.h"
#include "harness/render/gpu_mesh.h"
#include "harness/render/lighting_binding.h"
#include "harness/render/render_target.h"
#include "harness/render/surface_pass.h"
#include "harness/stress/lighting_stress.h"
#include "models/procedural.h"

namespace gooch::stress {

using lighting::AnyParams;
using lighting::Color;
using scene::Camera;
using scene::DepthFormat;
using namespace gooch::gl;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Scene {
  const models::Mesh* mesh = nullptr;
  glm::dmat4 model{1.0};
  Camera camera;
  glm::dvec3 light{0.0, 0.0, 1.0};
  AnyParams params;
  bool per_vertex = false;
  bool normal_probe = false;  // shade with normal_probe.glsl: the image holds each pixel's normal
  int width = 96, height = 96;
  DepthFormat depth = DepthFormat::d24;
};

std::string pixel_text(int x, int y) { return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")"; }

class Renderer {
 public:
  ImageF draw(const Scene& s) {
    const render::Program& program = this->program(s);
    const render::GpuMesh gpu(*s.mesh);
    render::RenderTarget target({s.width, s.height, scene::ColorFormat::rgba32f, s.depth, 1});
    target.bind_for_drawing();
    glDisable(GL_BLEND);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(s.camera.reversed_depth ? 0.0 : 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const render::SurfaceFrame frame{s.model, s.camera, s.light};
    if (s.normal_probe) {
      render::draw_surface(program, gpu, frame);
    } else {
      render::draw_model(program, gpu, frame, s.params);
    }
    return read_and_restore(target);
  }

  // Draws several meshes, in order, into one target (the depth cases).
  ImageF draw_all(const std::vector<Scene>& scenes) {
    const Scene& s0 = scenes.front();
    render::RenderTarget target({s0.width, s0.height, scene::ColorFormat::rgba32f, s0.depth, 1});
    target.bind_for_drawing();
    glDisable(GL_BLEND);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(s0.camera.reversed_depth ? 0.0 : 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const Scene& s : scenes) {
      const render::GpuMesh gpu(*s.mesh);
      render::draw_model(program(s), gpu, render::SurfaceFrame{s.model, s.camera, s.light}, s.params);
    }
    return read_and_restore(target);
  }

 private:
  // Reads the target back, then returns to the GL defaults the other passes assume.
  static ImageF read_and_restore(const render::RenderTarget& target) {
    ImageF image = target.read_float();
    render::apply_depth_convention(false);
    glClearDepth(1.0);
    glDepthFunc(GL_LESS);
    check_errors("stress render");
    return image;
  }

  const render::Program& program(const Scene& s) {
    if (s.normal_probe) {
      if (!normal_probe_) {
        normal_probe_ = std::make_unique<render::Program>(
            render::build_surface_program({"harness/render/shaders/normal_probe.glsl", false}));
      }
      return *normal_probe_;
    }
    const render::ModelProgramOptions options{.per_vertex = s.per_vertex};
    auto& p = programs_[render::model_program_key(s.params, options)];
    if (!p) p = std::make_unique<render::Program>(render::build_model_program(s.params, options));
    return *p;
  }
  std::map<render::ModelProgramKey, std::unique_ptr<render::Program>> programs_;
  std::unique_ptr<render::Program> normal_probe_;
};

// NaN, Inf or a value outside [0, 1] in any channel (colour results only;
// the normal probe's images hold signed normals and are checked for
// finiteness alone).
void scan(const ImageF& image, WorstError& worst, double tolerance, bool signed_values = false) {
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < image.channels; ++c) {
        const float value = image.at(x, y, c);
        double e = 0.0;
        if (!std::isfinite(value)) {
          e = std::numeric_limits<double>::infinity();
        } else if (!signed_values) {
          e = std::max(0.0, std::max(-double(value), double(value) - 1.0));
          if (e > 0.0) e += tolerance;  // any range violation fails
        }
        if (e > 0.0) worst.update_lazy(e, tolerance, [&] { return pixel_text(x, y) + " channel " + std::to_string(c); });
      }
    }
  }
}

bool covered(const ImageF& image, int x, int y) { return image.at(x, y, 3) == 1.0f; }

// Covered, and so are its 8 neighbours, all with the same normal: away from
// silhouettes and face boundaries, where a sample may land on either side.
bool interior(const ImageF& normals, int x, int y, bool same_normal) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int px = x + dx, py = y + dy;
      if (px < 0 || py < 0 || px >= normals.width || py >= normals.height || !covered(normals, px, py)) return false;
      if (same_normal) {
        for (int c = 0; c < 3; ++c) {
          if (std::abs(normals.at(px, py, c) - normals.at(x, y, c)) > 1e-4f) return false;
        }
      }
    }
  }
  return true;
}

glm::dvec3 pixel_vec(const ImageF& image, int x, int y) {
  return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

// GL against the CPU at every interior pixel, with the normal the pass
// shaded it with (from a normal-probe render of the same scene) and an
// orthographic view. Error as in lighting_stress.h: the max-channel
// difference, or the excess over the CPU's neighbourhood where it exceeds
// the tolerance.
std::uint64_t compare_with_cpu(const ImageF& image, const ImageF& normals, const Scene& s, bool same_normal,
                               double tolerance, WorstError& worst) {
  const glm::dvec3 l = glm::dvec3(glm::vec3(s.light)), v = glm::dvec3(glm::vec3(-s.camera.gaze));
  SampleSource nudges(7);
  std::uint64_t pixels = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!interior(normals, x, y, same_normal)) continue;
      ++pixels;
      const glm::dvec3 n = pixel_vec(normals, x, y), g = pixel_vec(image, x, y);
      const glm::dvec3 d = glm::abs(g - guarded_shade(s.params, n, l, v));
      double e = std::max({d.x, d.y, d.z});
      if (e > tolerance) e = neighbourhood_excess(s.params, n, l, v, g, nudges);
      worst.update_lazy(e, tolerance, [&] { return pixel_text(x, y); });
    }
  }
  return pixels;
}

Camera orthographic_camera(const models::Mesh& mesh, const glm::dvec3& view_direction) {
  scene::CameraSpec spec;
  spec.orthographic = true;
  spec.view_direction = view_direction;
  return scene::fit_camera(mesh.bounds(), spec, 1.0);
}

// The unit-scale camera moved and scaled with the model, in double: eye and
// target follow x -> offset + scale*x, the projection's planes scale.
Camera transformed_camera(const Camera& unit, const models::Bounds& bounds, const glm::dvec3& offset, double scale) {
  Camera c = unit;
  c.eye = offset + scale * unit.eye;
  c.view = glm::lookAt(c.eye, offset + scale * glm::dvec3(bounds.center()), unit.up);
  c.near_plane = scale * unit.near_plane;
  c.far_plane = scale * unit.far_plane;
  c.projection = glm::perspective(glm::radians(scene::CameraSpec{}.fov_y_degrees), 1.0, c.near_plane, c.far_plane);
  return c;
}

models::Mesh quad(double half, double z, const std::string& name) {
  models::Mesh m;
  m.name = name;
  const float h = float(half), zf = float(z);
  m.positions = {{-h, -h, zf}, {h, -h, zf}, {h, h, zf}, {-h, h, zf}};
  m.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

void scale_and_offset(Renderer& r, const GeometryStressOptions& o, std::vector<StressResult>& out) {
  const models::Mesh sphere = models::uv_sphere(48, 24);
  Scene base;
  base.mesh = &sphere;
  base.params = lighting::default_params("gooch");
  base.width = base.height = o.size;
  base.camera = scene::fit_camera(sphere.bounds(), scene::CameraSpec{}, 1.0);
  base.light = scene::paper_light_direction(base.camera);
  const ImageF reference = r.draw(base);
  const glm::dvec3 direction = glm::normalize(glm::dvec3(1.0, -2.0, 3.0));
  struct Placement {
    std::string name;
    double scale, offset;
  };
  const Placement placements[] = {{"scale.1e-4", 1e-4, 0.0},        {"scale.1e-2", 1e-2, 0.0},
                                  {"scale.1e2", 1e2, 0.0},          {"scale.1e5", 1e5, 0.0},
                                  {"offset.1e3", 1.0, 1e3},         {"offset.1e6", 1.0, 1e6},
                                  {"offset.1e6.scale.1e-2", 1e-2, 1e6}, {"offset.1e6.scale.1e5", 1e5, 1e6}};
  for (const Placement& p : placements) {
    Scene s = base;
    const glm::dvec3 offset = p.offset * direction;
    s.model = glm::translate(glm::dmat4(1.0), offset) * glm::scale(glm::dmat4(1.0), glm::dvec3(p.scale));
    s.camera = transformed_camera(base.camera, sphere.bounds(), offset, p.scale);
    const ImageF image = r.draw(s);
    WorstError worst;
    // Tolerance 1e-4: the same triangles seen through matrices that differ by
    // double rounding, composed into float: positions agree to ~1e-7
    // relative, normals exactly; the highlight (exponent 30) amplifies the
    // view vector's rounding about 30 times. Coverage may flip at a
    // silhouette pixel when sub-pixel snapping rounds the other way: up to
    // 1% of the silhouette's length (2*pi*r pixels) is allowed.
    const double tolerance = 1e-4;
    scan(image, worst, tolerance);
    int mismatched = 0, both = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const bool a = covered(reference, x, y), b = covered(image, x, y);
        if (a != b) ++mismatched;
        if (!a || !b) continue;
        ++both;
        const glm::dvec3 d = glm::abs(pixel_vec(image, x, y) - pixel_vec(reference, x, y));
        worst.update_lazy(std::max({d.x, d.y, d.z}), tolerance, [&] { return pixel_text(x, y); });
      }
    }
    const int allowed = int(0.01 * 2.0 * kPi * std::sqrt(double(both) / kPi)) + 1;
    if (mismatched > allowed) worst.update(1.0, tolerance, std::to_string(mismatched) + " pixels change coverage");
    out.push_back(make_result("geometry." + p.name, std::uint64_t(both), worst, tolerance,
                              std::to_string(mismatched) + " coverage flips (allowed " + std::to_string(allowed) + ")"));
  }
}

void depth_ratios(Renderer& r, const GeometryStressOptions& o, std::vector<StressResult>& out) {
  const bool reversed = render::reversed_depth_available();
  for (double ratio : {1e2, 1e4, 1e6}) {
    // Two quads filling the view at 0.5*far, 1e-5 apart in relative depth;
    // the far one (blue) is drawn first, so any blue pixel left is a depth
    // test that failed to resolve them (equal stored depths reject the near).
    const double near_plane = 1e-3, far_plane = near_plane * ratio, distance = 0.5 * far_plane;
    const double half = 2.0 * distance * std::tan(0.5 * glm::radians(30.0));
    const models::Mesh front = quad(half, -distance, "front quad");
    const models::Mesh back = quad(half * 1.1, -distance * (1.0 + 1e-5), "back quad");
    Camera camera;
    camera.view = glm::dmat4(1.0);
    camera.eye = glm::dvec3(0.0);
    camera.near_plane = near_plane;
    camera.far_plane = far_plane;
    camera.projection = glm::perspective(glm::radians(30.0), 1.0, near_plane, far_plane);
    lighting::SolidHighlightsParams red{Color(1.0, 0.0, 0.0), 0.0, 30.0}, blue{Color(0.0, 0.0, 1.0), 0.0, 30.0};
    const auto wrong_pixels = [&](const Camera& cam, DepthFormat depth, WorstError* worst) {
      std::vector<Scene> scenes(2);
      for (int i = 0; i < 2; ++i) {
        scenes[size_t(i)].mesh = i == 0 ? &back : &front;
        scenes[size_t(i)].camera = cam;
        scenes[size_t(i)].params = i == 0 ? AnyParams(blue) : AnyParams(red);
        scenes[size_t(i)].width = scenes[size_t(i)].height = o.size;
        scenes[size_t(i)].depth = depth;
      }
      const ImageF image = r.draw_all(scenes);
      int wrong = 0;
      if (worst) scan(image, *worst, 0.0);
      for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
          const glm::dvec3 d = glm::abs(pixel_vec(image, x, y) - glm::dvec3(1.0, 0.0, 0.0));
          const double e = std::max({d.x, d.y, d.z});
          if (e > 0.0) ++wrong;
          if (worst) worst->update_lazy(e, 0.0, [&] { return pixel_text(x, y); });
        }
      }
      return wrong;
    };
    WorstError worst;
    const int standard_wrong = wrong_pixels(camera, DepthFormat::d24, nullptr);
    std::string note = "standard d24 for comparison: " + std::to_string(standard_wrong) + " pixels wrong";
    if (reversed) {
      wrong_pixels(scene::with_reversed_depth(camera), DepthFormat::d32f, &worst);
      note = "reversed d32f, GL_GREATER; " + note;
    } else {
      wrong_pixels(camera, DepthFormat::d32f, &worst);
      note = "FALLBACK: no glClipControl, standard d32f; " + note;
    }
    const std::string name = printf_text("geometry.depth_ratio.1e%d", int(std::lround(std::log10(ratio))));
    StressResult result = make_result(name, std::uint64_t(o.size) * std::uint64_t(o.size), worst, 0.0, note);
    if (!reversed && result.status == Status::fail) result.status = Status::warn;
    out.push_back(result);
  }
}

// Orthographic views of constant-normal geometry: every covered pixel has
// one (n, l, v), so it must be the CPU's value within 1e-5 (float vs double).
void constant_normal_cases(Renderer& r, const GeometryStressOptions& o, std::vector<StressResult>& out) {
  models::Mesh plane = quad(1.0, 0.0, "plane");
  for (glm::vec3& p : plane.positions) p = glm::vec3(p.x, 0.0f, p.y);  // the xz plane, normal +y
  for (glm::vec3& n : plane.normals) n = glm::vec3(0.0f, 1.0f, 0.0f);
  // Slivers: 1e-3..1e-7 wide triangles across the view, a zero-area
  // triangle with a repeated index and a collinear one.
  models::Mesh slivers;
  slivers.name = "slivers";
  for (int i = 0; i < 5; ++i) {
    const float w = std::pow(10.0f, -3.0f - float(i)), y0 = -0.8f + 0.4f * float(i);
    const auto base = std::uint32_t(slivers.positions.size());
    slivers.positions.insert(slivers.positions.end(), {{-1.0f, y0, 0.0f}, {1.0f, y0 + 0.1f, 0.0f}, {1.0f, y0 + 0.1f + w, 0.0f}});
    slivers.indices.insert(slivers.indices.end(), {base, base + 1, base + 2, base, base, base + 1});
  }
  {
    const auto base = std::uint32_t(slivers.positions.size());
    slivers.positions.insert(slivers.positions.end(), {{-1.0f, 0.9f, 0.0f}, {0.0f, 0.9f, 0.0f}, {1.0f, 0.9f, 0.0f}});
    slivers.indices.insert(slivers.indices.end(), {base, base + 1, base + 2});
  }
  slivers.normals.assign(slivers.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));

  struct View {
    std::string name;
    const models::Mesh* mesh;
    glm::dvec3 direction;
  };
  std::vector<View> views;
  for (double degrees : {1.0, 0.1, 0.01}) {
    const double a = glm::radians(degrees);
    const std::string name = printf_text("geometry.grazing.%gdeg", degrees);
    views.push_back({name, &plane, {0.0, -std::sin(a), -std::cos(a)}});
  }
  views.push_back({"geometry.slivers", &slivers, {0.0, 0.0, -1.0}});
  for (const View& view : views) {
    WorstError worst;
    std::uint64_t pixels = 0;
    const double tolerance = 1e-5;
    for (bool per_vertex : {false, true}) {
      Scene s;
      s.mesh = view.mesh;
      s.params = lighting::default_params("gooch");
      s.per_vertex = per_vertex;
      s.width = s.height = o.size;
      s.camera = orthographic_camera(*view.mesh, view.direction);
      s.light = scene::paper_light_direction(s.camera);
      const ImageF image = r.draw(s);
      scan(image, worst, tolerance);
      const glm::dvec3 n(view.mesh->normals[0]), l(glm::vec3(s.light)), v(glm::vec3(-s.camera.gaze));
      const Color expected = guarded_shade(s.params, n, l, v);
      for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
          if (!covered(image, x, y)) continue;
          ++pixels;
          const glm::dvec3 d = glm::abs(pixel_vec(image, x, y) - expected);
          worst.update_lazy(std::max({d.x, d.y, d.z}), tolerance,
                            [&] { return pixel_text(x, y) + (per_vertex ? " per vertex" : " per pixel"); });
        }
      }
    }
    out.push_back(make_result(view.name, pixels, worst, tolerance, "per pixel and per vertex; covered pixels"));
  }
}

// A cube with every vertex normal zero: both passes must shade each face
// with its face normal. The normals come from a render with the true ones.
void zero_normals(Renderer& r, const GeometryStressOptions& o, std::vector<StressResult>& out) {
  const models::Mesh cube = models::cube(1);
  models::Mesh zero = cube;
  zero.name = "cube with zero normals";
  for (glm::vec3& n : zero.normals) n = glm::vec3(0.0f);
  for (bool per_vertex : {false, true}) {
    Scene s;
    s.mesh = &cube;
    s.normal_probe = true;
    s.width = s.height = o.size;
    s.camera = orthographic_camera(cube, {-1.0, -0.7, -0.5});
    s.light = scene::paper_light_direction(s.camera);
    const ImageF normals = r.draw(s);
    s.normal_probe = false;
    s.mesh = &zero;
    s.per_vertex = per_vertex;
    s.params = lighting::default_params("gooch");
    const ImageF image = r.draw(s);
    WorstError worst;
    // 1e-4: the face normal is a cross product of screen derivatives of
    // float positions, good to ~1e-6, which the highlight (exponent 30)
    // amplifies; the true normal is exact.
    const double tolerance = 1e-4;
    scan(normals, worst, tolerance, true);
    scan(image, worst, tolerance);
    const std::uint64_t pixels = compare_with_cpu(image, normals, s, true, tolerance, worst);
    out.push_back(make_result(per_vertex ? "geometry.zero_normals.per_vertex" : "geometry.zero_normals.per_pixel", pixels,
                              worst, tolerance, "face-normal fallback against the true face normals"));
  }
}

// Sphere renders checked against the CPU pixel by pixel (normals from the
// normal probe): highlight exponents over their whole range, and metal with
// the milling axis at the viewer (the pole in the middle of the image) or
// across it (poles on the silhouette).
void sphere_cases(Renderer& r, const GeometryStressOptions& o, std::vector<StressResult>& out) {
  const models::Mesh sphere = models::uv_sphere(48, 24);
  Scene s;
  s.mesh = &sphere;
  s.normal_probe = true;
  s.width = s.height = o.size;
  s.camera = orthographic_camera(sphere, {0.0, 0.0, -1.0});
  s.light = scene::paper_light_direction(s.camera);
  const ImageF normals = r.draw(s);
  s.normal_probe = false;
  std::vector<std::pair<std::string, AnyParams>> cases;
  for (double e : {0.0, 1e-3, 0.5, 1.0, 1e4}) {
    lighting::PhongParams p;
    p.exponent = e;
    p.kd = Color(0.5);
    const std::string name = printf_text("geometry.exponent.%g", e);
    cases.emplace_back(name, p);
  }
  for (int variant : {lighting::metal_sig98, lighting::metal_iti}) {
    for (const auto& [label, axis] : {std::pair<const char*, glm::dvec3>{"view_axis", {0.0, 0.0, 1.0}},
                                      std::pair<const char*, glm::dvec3>{"up_axis", {0.0, 1.0, 0.0}}}) {
      lighting::MetalParams m;
      m.variant = variant;
      m.axis = axis;
      cases.emplace_back(std::string("geometry.metal_poles.") + (variant == lighting::metal_iti ? "iti." : "sig98.") + label,
                         m);
    }
  }
  for (const auto& [name, params] : cases) {
    s.params = params;
    const ImageF image = r.draw(s);
    WorstError worst;
    const double tolerance = agreement_tolerance(params);
    scan(normals, worst, tolerance, true);
    scan(image, worst, tolerance);
    const std::uint64_t pixels = compare_with_cpu(image, normals, s, false, tolerance, worst);
    out.push_back(make_result(name, pixels, worst, tolerance, "interior pixels against the CPU"));
  }
}

void target_sizes(Renderer& r, const GeometryStressOptions& o, std::vector<StressResult>& out) {
  const models::Mesh sphere = models::uv_sphere(48, 24);
  std::vector<int> sizes = {1};
  if (o.large_target) sizes.push_back(4096);
  for (int size : sizes) {
    Scene s;
    s.mesh = &sphere;
    s.params = lighting::default_params("lambert");
    s.width = s.height = size;
    s.camera = orthographic_camera(sphere, {0.0, 0.0, -1.0});
    s.light = scene::paper_light_direction(s.camera);
    const ImageF image = r.draw(s);
    WorstError worst;
    // The middle pixel looks at the sphere's +z pole, a vertex with normal
    // +z: 1e-4 for 1x1 (its centre is the pole), 2e-3 for 4096 (the pixel
    // centre is half a pixel, 1/4096 of the radius, off it).
    const double tolerance = size == 1 ? 1e-4 : 2e-3;
    scan(image, worst, tolerance);
    const int m = size / 2;
    const glm::dvec3 expected = guarded_shade(s.params, {0.0, 0.0, 1.0}, glm::dvec3(glm::vec3(s.light)), {0.0, 0.0, 1.0});
    const glm::dvec3 d = glm::abs(pixel_vec(image, m, m) - expected);
    worst.update(covered(image, m, m) ? std::max({d.x, d.y, d.z}) : 1.0, tolerance, pixel_text(m, m));
    out.push_back(make_result("geometry.target." + std::to_string(size) + "x" + std::to_string(size),
                              std::uint64_t(size) * std::uint64_t(size), worst, tolerance,
                              "whole target scanned; middle pixel against the CPU"));
  }
}

}  // namespace

std::vector<StressResult> stress_geometry(const GeometryStressOptions& options) {
  Renderer r;
  std::vector<StressResult> out;
  scale_and_offset(r, options, out);
  depth_ratios(r, options, out);
  constant_normal_cases(r, options, out);
  zero_normals(r, options, out);
  sphere_cases(r, options, out);
  target_sizes(r, options, out);
  return out;
}

}  // namespace gooch::stress
