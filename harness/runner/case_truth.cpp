#include "harness/runner/case_truth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <type_traits>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/core/printf_text.h"
#include "harness/image_io/image_io.h"
#include "harness/runner/case_hash.h"
#include "harness/runner/case_renderer.h"
#include "harness/truth/truth_renderer.h"
#include "lighting/colour.h"
#include "lighting/highlight.h"
#include "lighting/models.h"

namespace gooch::runner {

namespace fs = std::filesystem;

namespace {

std::vector<std::array<glm::dvec3, 2>> to_double(const std::vector<models::Segment>& segments) {
  std::vector<std::array<glm::dvec3, 2>> out;
  out.reserve(segments.size());
  for (const models::Segment& s : segments) out.push_back({glm::dvec3(s.a), glm::dvec3(s.b)});
  return out;
}

}  // namespace

truth::TruthOptions case_truth_options(const suite::CaseSpec& spec, const TruthSettings& settings) {
  truth::TruthOptions options;
  options.width = spec.width;
  options.height = spec.height;
  options.spp = settings.spp;
  if (auto it = settings.sample_positions.find(spec.samples); it != settings.sample_positions.end()) {
    options.sample_positions = it->second;
  }
  options.background = spec.background;
  return options;
}

void check_truth_budget(const suite::CaseSpec& spec, const TruthSettings& settings) {
  const truth::TruthOptions o = case_truth_options(spec, settings);
  const long long samples = o.sample_positions.empty() ? o.spp : static_cast<long long>(o.sample_positions.size());
  if (const std::string why = truth::truth_budget_error(o.width, o.height, samples); !why.empty()) {
    throw Error(ExitCode::unsupported, "case " + spec.name + ": the ground truth would take " + why);
  }
}

void check_truth_caps(const char* option, int spp, const std::vector<const suite::CaseSpec*>& cases) {
  if (spp > truth::kMaxTruthSpp) {
    throw Error(ExitCode::unsupported, std::string(option) + " " + std::to_string(spp) + ": above the cap of " +
                                           std::to_string(truth::kMaxTruthSpp) + " samples a pixel (32x32)");
  }
  TruthSettings settings;
  settings.spp = spp;
  if (spp == 0) {
    for (int n : {1, 2, 4}) settings.sample_positions[n].assign(std::size_t(n), glm::dvec2(0.5));
  }
  for (const suite::CaseSpec* c : cases) check_truth_budget(*c, settings);
}

TruthInputs truth_inputs(const suite::CaseSpec& spec, const models::Mesh& mesh, const TruthSettings& settings) {
  TruthInputs in;
  in.spec = spec;
  in.spec.name.clear();
  in.spec.caption.clear();
  in.spec.reference.clear();
  in.spec.tolerance = {};
  in.spec.truth_tolerance = {};
  in.spec.shader.reset();  // the truth renders the model the shader is judged against, whatever draws it in GL
  in.mesh = &mesh;
  in.options = case_truth_options(spec, settings);
  in.options.threads = 0;
  in.analytic_sphere = settings.analytic_sphere;
  return in;
}

std::string truth_cache_key(const suite::CaseSpec& spec, const models::Mesh& mesh, const TruthSettings& settings) {
  return hash_fields(truth_inputs(spec, mesh, settings));
}

namespace {

// The truth scene of a case: its mesh (or the analytic sphere) and its lines.
truth::TruthScene case_scene(const suite::CaseSpec& spec, const models::Mesh& mesh,
                             const models::EdgeClassification* edges, const TruthSettings& settings,
                             const CaseView& view) {
  truth::TruthScene scene;
  scene.mesh = &mesh;
  scene.model = view.model;
  if (settings.analytic_sphere) {
    if (spec.model.procedural != "sphere" && spec.model.procedural != "uv_sphere" &&
        spec.model.procedural != "icosphere") {
      throw Error(ExitCode::usage, "case " + spec.name + ": an analytic sphere needs a sphere model, not " +
                                       spec.model.describe());
    }
    scene.mesh = nullptr;
    scene.sphere = truth::AnalyticSphere{};
  }
  const RenderPlan plan = plan_case(spec);
  if (plan.lines()) {
    if (!edges) throw Error(ExitCode::internal, "case " + spec.name + ": truth needs the edge classification");
    const models::EdgeSegments s = case_lines(spec, *edges, view);
    scene.lines.creases = to_double(s.creases);
    scene.lines.silhouettes = to_double(s.silhouettes);
    scene.lines.boundaries = to_double(s.boundaries);
    scene.lines.crease_width = spec.edges.crease_width;
    scene.lines.silhouette_width = spec.edges.silhouette_width;
    scene.lines.boundary_width = spec.edges.boundary_width;
    scene.lines.color = spec.edges.color;
  }
  return scene;
}

// A truth image of the case through the cache: `suffix` names the kind
// (".exr" the truth, ".regions.exr" the region map).
ImageF cached_truth(const suite::CaseSpec& spec, const models::Mesh& mesh, const TruthSettings& settings,
                    const std::string& suffix, const std::function<ImageF()>& render, const std::string& note) {
  fs::path cached;
  if (!settings.cache_dir.empty()) {
    cached = output_file(settings.cache_dir, spec.name, "-" + truth_cache_key(spec, mesh, settings) + suffix);
    if (input_exists(cached)) {
      // A cache file that cannot be read or holds another size (cut by a
      // killed run, edited by hand) is traced again and rewritten, not taken
      // for the case's error on every later run.
      try {
        ImageF image = read_image(cached.string());
        if (image.width == spec.width && image.height == spec.height) return image;
      } catch (const Error& e) {
        if (e.code() != ExitCode::input) throw;
      }
    }
  }
  ImageF image = render();
  if (!cached.empty()) {
    std::error_code ec;
    fs::create_directories(settings.cache_dir, ec);
    WriteOptions w;
    w.depth = PixelDepth::f32;
    w.metadata["gooch:truth"] = note;
    if (!ec) write_image(cached.string(), image, w);
  }
  return image;
}

// The model's highlight parameters, where it has them.
bool highlight_parameters(const lighting::AnyParams& params, double& ks, double& exponent) {
  lighting::AnyParams copy = params;
  int found = 0;
  lighting::visit_fields(copy, [&](const char* field, auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
      if (std::string(field) == "ks") ks = value, ++found;
      if (std::string(field) == "exponent") exponent = value, ++found;
    }
  });
  return found == 2 && ks > 0.0;
}

}  // namespace

ImageF render_case_truth(const suite::CaseSpec& spec, const models::Mesh& mesh,
                         const models::EdgeClassification* edges, const TruthSettings& settings) {
  const truth::TruthOptions options = case_truth_options(spec, settings);
  const std::string note =
      options.sample_positions.empty() ? "spp " + std::to_string(settings.spp) : "GL sample positions";
  return cached_truth(spec, mesh, settings, ".exr", [&] {
    const CaseView view = case_view(spec, mesh);
    const truth::TruthScene scene = case_scene(spec, mesh, edges, settings, view);
    const lighting::AnyParams params = spec.lighting;
    const bool srgb = spec.srgb_output;
    const truth::Shader shader = [params, srgb](const lighting::Vec3& n, const lighting::Vec3& l,
                                                const lighting::Vec3& v) {
      lighting::Color c = lighting::shade(params, n, l, v);
      if (srgb) c = {lighting::srgb_encode(c.x), lighting::srgb_encode(c.y), lighting::srgb_encode(c.z)};
      return c;
    };
    const truth::TruthRenderer renderer(scene);
    return renderer.render(view.camera, view.light, shader, options);
  }, note);
}

ImageF render_case_regions(const suite::CaseSpec& spec, const models::Mesh& mesh,
                           const models::EdgeClassification* edges, const TruthSettings& settings) {
  return cached_truth(spec, mesh, settings, ".regions.exr", [&] {
    const CaseView view = case_view(spec, mesh);
    truth::TruthScene scene = case_scene(spec, mesh, edges, settings, view);
    scene.lines.color = glm::dvec3(double(TruthRegion::lines));
    double ks = 0.0, exponent = 0.0;
    const bool highlights = highlight_parameters(spec.lighting, ks, exponent);
    const truth::Shader classify = [highlights, ks, exponent](const lighting::Vec3& n, const lighting::Vec3& l,
                                                              const lighting::Vec3& v) {
      TruthRegion r = glm::dot(n, l) > 0.0 ? TruthRegion::lit : TruthRegion::dark;
      if (highlights && ks * lighting::phong_highlight(n, l, v, exponent) >= 1.0 / 255.0) r = TruthRegion::highlight;
      if (glm::dot(n, v) < kSilhouetteCosine) r = TruthRegion::silhouette;
      return lighting::Color(double(r));
    };
    truth::TruthOptions options = case_truth_options(spec, settings);
    options.sample_positions = {glm::dvec2(0.5, 0.5)};  // the pixel's centre: one class a pixel
    options.background = glm::dvec4(double(TruthRegion::background), 0.0, 0.0, 0.0);
    const truth::TruthRenderer renderer(scene);
    return renderer.render(view.camera, view.light, classify, options);
  }, "region map: TruthRegion in red, one sample at each pixel's centre");
}

const char* region_name(TruthRegion r) {
  switch (r) {
    case TruthRegion::background: return "background";
    case TruthRegion::lit: return "lit side (l.n > 0)";
    case TruthRegion::dark: return "dark side (l.n <= 0)";
    case TruthRegion::highlight: return "highlight (ks (r.v)^p >= 1/255)";
    case TruthRegion::silhouette: return "silhouette (n.v < 0.15)";
    case TruthRegion::lines: return "edge lines";
  }
  return "?";
}

namespace {

TruthRegion region_at(const ImageF& regions, int x, int y) {
  const int r = int(std::lround(regions.at(x, y, 0)));
  return r >= 0 && r < kRegionCount ? TruthRegion(r) : TruthRegion::background;
}

}  // namespace

std::string failing_regions(const ImageF& regions, const ImageF& mask, const ImageF& actual, const ImageF& expected) {
  if (regions.width != mask.width || regions.height != mask.height || actual.width != mask.width ||
      actual.height != mask.height || expected.width != mask.width || expected.height != mask.height) {
    return "";
  }
  std::array<double, kRegionCount> count{}, error{};
  double total = 0.0, total_error = 0.0;
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      // error_mask: red (1, 0, 0) where a pixel fails after the shift test.
      if (!(mask.at(x, y, 0) > 0.5f && mask.at(x, y, 1) < 0.5f)) continue;
      double e = 0.0;
      for (int k = 0; k < 3; ++k) e = std::max(e, double(std::abs(actual.at(x, y, k) - expected.at(x, y, k))));
      const std::size_t r = std::size_t(region_at(regions, x, y));
      count[r] += 1.0;
      error[r] += e;
      total += 1.0;
      total_error += e;
    }
  }
  if (total == 0.0) return "";
  if (total_error <= 0.0) total_error = 1.0;
  std::vector<int> order(kRegionCount);
  for (int i = 0; i < kRegionCount; ++i) order[std::size_t(i)] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return error[std::size_t(a)] > error[std::size_t(b)]; });
  std::string out;
  for (int i : order) {
    const double pixels = 100.0 * count[std::size_t(i)] / total, share = 100.0 * error[std::size_t(i)] / total_error;
    if (pixels < 1.0 && share < 1.0 && !out.empty()) continue;
    if (out.empty()) {
      out += printf_text("fails on the %s: %.0f%% of failing pixels, %.0f%% of their error",
                         region_name(TruthRegion(i)), pixels, share);
    } else {
      out += printf_text("; %s %.0f%%, %.0f%%", region_name(TruthRegion(i)), pixels, share);
    }
  }
  return out;
}

ImageF region_colours(const ImageF& regions) {
  static const float colours[kRegionCount][3] = {
      {0.5f, 0.5f, 0.5f}, {0.95f, 0.7f, 0.2f}, {0.2f, 0.35f, 0.8f}, {1.0f, 1.0f, 1.0f}, {0.85f, 0.1f, 0.75f}, {0, 0, 0}};
  ImageF out(regions.width, regions.height, 4);
  for (int y = 0; y < regions.height; ++y) {
    for (int x = 0; x < regions.width; ++x) {
      const float* c = colours[int(region_at(regions, x, y))];
      for (int k = 0; k < 3; ++k) out.at(x, y, k) = c[k];
      out.at(x, y, 3) = 1.0f;
    }
  }
  return out;
}

}  // namespace gooch::runner
