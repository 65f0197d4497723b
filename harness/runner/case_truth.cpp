#include "harness/runner/case_truth.h"

#include <cmath>
#include <cstdio>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/image_io/image_io.h"
#include "harness/runner/case_hash.h"
#include "harness/runner/case_renderer.h"
#include "harness/truth/truth_renderer.h"
#include "lighting/colour.h"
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

ImageF render_case_truth(const suite::CaseSpec& spec, const models::Mesh& mesh,
                         const models::EdgeClassification* edges, const TruthSettings& settings) {
  fs::path cached;
  if (!settings.cache_dir.empty()) {
    cached = output_file(settings.cache_dir, spec.name, "-" + truth_cache_key(spec, mesh, settings) + ".exr");
    if (input_exists(cached)) return read_image(cached.string());
  }
  const CaseView view = case_view(spec, mesh);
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
  const lighting::AnyParams params = spec.lighting;
  const bool srgb = spec.srgb_output;
  const truth::Shader shader = [params, srgb](const lighting::Vec3& n, const lighting::Vec3& l,
                                              const lighting::Vec3& v) {
    lighting::Color c = lighting::shade(params, n, l, v);
    if (srgb) c = {lighting::srgb_encode(c.x), lighting::srgb_encode(c.y), lighting::srgb_encode(c.z)};
    return c;
  };
  const truth::TruthOptions options = case_truth_options(spec, settings);
  const truth::TruthRenderer renderer(scene);
  ImageF image = renderer.render(view.camera, view.light, shader, options);
  if (!cached.empty()) {
    std::error_code ec;
    fs::create_directories(settings.cache_dir, ec);
    WriteOptions w;
    w.depth = PixelDepth::f32;
    w.metadata["gooch:truth"] = options.sample_positions.empty() ? "spp " + std::to_string(settings.spp)
                                                                 : "GL sample positions";
    if (!ec) write_image(cached.string(), image, w);
  }
  return image;
}

}  // namespace gooch::runner
