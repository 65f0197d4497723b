#include "harness/bench/bench.h"

#include "harness/bench/bench_floor.h"
#include "harness/bench/bench_output.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <tuple>

#include "harness/compare/flip.h"
#include "harness/compare/image_compare.h"
#include "harness/compare/line_coverage.h"
#include "harness/core/error.h"
#include "harness/runner/case_truth.h"
#include "harness/suite/suite_file.h"
#include "lighting/models.h"
#include "models/edge_extraction.h"

namespace gooch::bench {

namespace {

struct Sweep {
  std::vector<int> resolutions, samples, tessellations;
  std::vector<scene::ColorFormat> formats;
};

Sweep sweep_values(bool quick) {
  if (quick) return {{32, 64}, {1, 4}, {2, 3}, {scene::ColorFormat::rgba8, scene::ColorFormat::rgba32f}};
  return {{256, 512, 1024},
          {1, 2, 4},
          {2, 3, 4, 5, 6},
          {scene::ColorFormat::rgba8, scene::ColorFormat::rgba16f, scene::ColorFormat::rgba32f}};
}

bool is_sphere(const suite::ModelSpec& m) {
  return m.procedural == "sphere" || m.procedural == "uv_sphere" || m.procedural == "icosphere";
}

void set_resolution(suite::CaseSpec& spec, int width) {
  // Keeps the case's aspect ratio; the suite's cases are square.
  const double aspect = double(spec.height) / double(spec.width);
  spec.height = std::max(1, int(std::lround(double(width) * aspect)));
  spec.width = width;
}

// The SIG98 section 6 approximation with the parameters of the exact model, and back.
lighting::TwoLightParams as_two_light(const lighting::GoochParams& g, bool per_vertex) {
  lighting::TwoLightParams t;
  t.kd = g.kd;
  t.b = g.b;
  t.y = g.y;
  t.alpha = g.alpha;
  t.beta = g.beta;
  t.ks = g.ks;
  t.exponent = g.exponent;
  t.per_vertex = per_vertex;
  return t;
}

// The exact model's parameters of a gooch or two_light case; false for any other model.
bool cool_to_warm_params(const lighting::AnyParams& p, lighting::GoochParams& out) {
  if (const auto* g = std::get_if<lighting::GoochParams>(&p)) {
    out = *g;
    return true;
  }
  if (const auto* t = std::get_if<lighting::TwoLightParams>(&p)) {
    out = lighting::as_gooch(*t);
    return true;
  }
  return false;
}

bool spec_per_vertex(const suite::CaseSpec& s) { return s.per_vertex || lighting::model_needs(s.lighting).per_vertex; }

// Everything that changes the rendered frame, for measuring shared knob values once.
std::string configuration_key(const suite::CaseSpec& s) {
  std::string key = s.name;
  for (const auto& [k, v] : s.describe()) key += "|" + k + "=" + v;
  return key;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Errors {
  double rms = 0, max_error = 0, flip_mean = 0;
};

// A case's edges off: the image its line coverage is recovered against.
suite::CaseSpec without_lines(const suite::CaseSpec& spec) {
  suite::CaseSpec s = spec;
  s.edges.silhouettes = s.edges.boundaries = s.edges.creases = false;
  return s;
}

Errors errors_against(const ImageF& actual, const ImageF& truth) {
  const compare::CompareResults r = compare::compare_images(actual, truth, compare::Tolerance{});
  if (r.size_mismatch) throw Error(ExitCode::internal, "bench: truth size differs: " + r.message);
  return {r.rms, r.max_error, compare::flip_mean(compare::flip_error_map(actual, truth))};
}

}  // namespace

int base_resolution(bool quick) { return quick ? 64 : 512; }
int truth_tessellation(bool quick) { return sweep_values(quick).tessellations.back(); }

std::vector<Configuration> sweep_case(const suite::CaseSpec& spec, bool quick) {
  const Sweep sweep = sweep_values(quick);
  suite::CaseSpec base = spec;
  set_resolution(base, base_resolution(quick));
  std::vector<Configuration> out;
  const auto add = [&](const std::string& knob, const std::string& value, const suite::CaseSpec& s) {
    out.push_back({spec.name, knob, value, s});
  };

  for (int r : sweep.resolutions) {
    suite::CaseSpec s = base;
    set_resolution(s, r);
    add("resolution", std::to_string(r), s);
  }
  for (int n : sweep.samples) {
    suite::CaseSpec s = base;
    s.samples = n;
    add("msaa", std::to_string(n), s);
  }
  if (!spec.model.procedural.empty()) {
    for (int level : sweep.tessellations) {
      suite::CaseSpec s = base;
      s.model.tessellation = level;
      add("tessellation", std::to_string(level), s);
    }
  }
  lighting::GoochParams exact;
  if (cool_to_warm_params(spec.lighting, exact)) {
    // Per vertex against per pixel: only the two-light approximation has a
    // Gouraud variant (the per_vertex field); the exact model is always per pixel.
    const bool case_per_vertex = std::holds_alternative<lighting::TwoLightParams>(spec.lighting)
                                     ? spec_per_vertex(spec)
                                     : true;  // the paper's approximation is Gouraud
    for (bool per_vertex : {true, false}) {
      suite::CaseSpec s = base;
      s.lighting = as_two_light(exact, per_vertex);
      s.per_vertex = per_vertex;
      add("shading", per_vertex ? "per_vertex" : "per_pixel", s);
    }
    suite::CaseSpec approx = base;
    approx.lighting = as_two_light(exact, case_per_vertex);
    approx.per_vertex = case_per_vertex;
    add("model", case_per_vertex ? "two_light (per vertex)" : "two_light (per pixel)", approx);
    suite::CaseSpec exact_spec = base;
    exact_spec.lighting = exact;
    exact_spec.per_vertex = false;
    add("model", "gooch (exact)", exact_spec);
  }
  for (scene::ColorFormat f : sweep.formats) {
    suite::CaseSpec s = base;
    s.color_format = f;
    add("format", scene::to_string(f), s);
  }
  if (runner::plan_case(spec).lines()) {
    for (bool on : {true, false}) {
      suite::CaseSpec s = base;
      if (!on) s.edges.silhouettes = s.edges.boundaries = s.edges.creases = false;
      add("lines", on ? "on" : "off", s);
    }
  }
  if (runner::plan_case(spec).silhouettes) {
    // ITI's real-time silhouettes against the exact ones; the truth keeps
    // drawing exact silhouettes, so the error is what a method gets wrong.
    for (const std::string& name : scene::silhouette_method_names()) {
      suite::CaseSpec s = base;
      s.edges.silhouette_method = scene::parse_silhouette_method(name);
      add("silhouettes", name, s);
    }
  }
  return out;
}

const std::vector<std::string>& knob_names() {
  static const std::vector<std::string> names{"resolution", "msaa",   "tessellation", "shading",
                                              "model",      "format", "lines",        "silhouettes"};
  return names;
}

Timing summarize_times(std::vector<double> times_ms) {
  if (times_ms.empty()) return {};
  const double min = *std::min_element(times_ms.begin(), times_ms.end());
  return {median_of(std::move(times_ms)), min};
}

std::vector<Timing> time_frames_interleaved(const std::vector<std::function<void()>>& frames, int repeat) {
  for (const auto& frame : frames) frame();  // warm-up: shader compiles, target allocation, first-use costs
  std::vector<std::vector<double>> times(frames.size());
  for (auto& t : times) t.reserve(std::size_t(std::max(repeat, 0)));
  for (int i = 0; i < repeat; ++i) {
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const auto start = std::chrono::steady_clock::now();
      frames[f]();
      const auto end = std::chrono::steady_clock::now();
      times[f].push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
  }
  std::vector<Timing> out;
  out.reserve(frames.size());
  for (auto& t : times) out.push_back(summarize_times(std::move(t)));
  return out;
}

void require_repeat(int repeat, const std::string& per) {
  if (repeat < 5) {
    throw Error(ExitCode::usage, "--repeat " + std::to_string(repeat) + ": expected at least 5 timed runs " + per);
  }
}

std::vector<BenchRow> run_bench(const suite::Suite& suite, runner::GlCaseRenderer& renderer,
                                const BenchOptions& options) {
  require_repeat(options.repeat, "a configuration");
  const std::vector<const suite::CaseSpec*> cases = suite::require_cases(suite, options.case_glob);
  for (const std::string& k : options.knobs) {
    if (std::find(knob_names().begin(), knob_names().end(), k) == knob_names().end()) {
      std::string valid;
      for (const std::string& n : knob_names()) valid += (valid.empty() ? "" : ", ") + n;
      throw Error(ExitCode::usage, "--knobs: unknown knob '" + k + "' (expected " + valid + ")");
    }
  }
  renderer.context().make_current();
  FloorRenderer floors;
  std::vector<BenchRow> rows;

  for (const suite::CaseSpec* c : cases) {
    // The truth's mesh: the finest of the tessellation sweep and the case's own.
    suite::CaseSpec truth_case = *c;
    if (!truth_case.model.procedural.empty()) {
      truth_case.model.tessellation = std::max(truth_tessellation(options.quick), c->model.tessellation);
    }
    const models::Mesh& truth_mesh = renderer.mesh(truth_case.model);
    const bool lines = runner::plan_case(*c).lines();
    const models::EdgeClassification* truth_edges =
        lines ? &renderer.edges(truth_case.model, c->edges.crease_angle_degrees) : nullptr;
    runner::TruthSettings truth_settings;
    truth_settings.spp = options.truth_spp;
    // The exact sphere only without lines: the lines are the mesh's edges,
    // and the polygon silhouette dips inside the exact sphere between its
    // vertices, where the truth's depth test hides it (a dotted outline).
    truth_settings.analytic_sphere = is_sphere(c->model) && !lines;
    truth_settings.cache_dir = options.truth_cache_dir;
    std::map<std::pair<int, int>, ImageF> truths;
    const auto truth_at = [&](int width, int height) -> const ImageF& {
      auto it = truths.find({width, height});
      if (it == truths.end()) {
        suite::CaseSpec t = truth_case;
        t.width = width;
        t.height = height;
        it = truths.emplace(std::pair{width, height}, runner::render_case_truth(t, truth_mesh, truth_edges, truth_settings))
                 .first;
      }
      return it->second;
    };
    // The truth's line coverage at a size: the truth with its (exact) lines
    // against the same truth without them, on the same mesh.
    std::map<std::pair<int, int>, ImageF> truth_coverages;
    const auto truth_coverage_at = [&](int width, int height) -> const ImageF& {
      auto it = truth_coverages.find({width, height});
      if (it == truth_coverages.end()) {
        suite::CaseSpec t = without_lines(truth_case);
        t.width = width;
        t.height = height;
        const ImageF bare = runner::render_case_truth(t, truth_mesh, nullptr, truth_settings);
        const float color[3] = {float(c->edges.color.x), float(c->edges.color.y), float(c->edges.color.z)};
        it = truth_coverages.emplace(std::pair{width, height},
                                     compare::line_coverage(truth_at(width, height), bare, color))
                 .first;
      }
      return it->second;
    };

    std::map<std::string, BenchRow> measured;  // by configuration_key
    for (const Configuration& config : sweep_case(*c, options.quick)) {
      if (!options.knobs.empty() &&
          std::find(options.knobs.begin(), options.knobs.end(), config.knob) == options.knobs.end()) {
        continue;
      }
      const suite::CaseSpec& s = config.spec;
      const std::string key = configuration_key(s);
      auto it = measured.find(key);
      if (it == measured.end()) {
        BenchRow r;
        r.width = s.width;
        r.height = s.height;
        r.samples = s.samples;
        r.format = scene::to_string(s.color_format);
        r.tessellation = s.model.procedural.empty() ? 0 : s.model.tessellation;
        r.per_vertex = spec_per_vertex(s);
        r.model = std::string(lighting::model_name(s.lighting));
        const runner::RenderPlan plan = runner::plan_case(s);
        r.lines = plan.lines();
        if (plan.silhouettes) r.silhouettes = scene::to_string(s.edges.silhouette_method);
        ImageF image;
        // Floors first: the constant frame's target is the one the clear frame reuses.
        const std::function<void()> constant = floors.constant_frame(s, renderer.mesh(s.model));
        const std::function<void()> clear = floors.clear_frame(s);
        const std::vector<Timing> t = time_frames_interleaved(
            {[&] { image = renderer.render(s); }, constant, clear}, options.repeat);
        r.median_ms = t[0].median_ms;
        r.min_ms = t[0].min_ms;
        r.floor_constant_ms = t[1].median_ms;
        r.floor_constant_min_ms = t[1].min_ms;
        r.floor_clear_ms = t[2].median_ms;
        const Errors e = errors_against(image, truth_at(s.width, s.height));
        r.rms = e.rms;
        r.max_error = e.max_error;
        r.flip_mean = e.flip_mean;
        if (r.lines) {
          // Coverage of this configuration's lines (against its own render
          // without them, not timed) against the truth's exact lines.
          const float color[3] = {float(s.edges.color.x), float(s.edges.color.y), float(s.edges.color.z)};
          const ImageF bare = renderer.render(without_lines(s));
          const compare::CoverageError ce =
              compare::coverage_error(compare::line_coverage(image, bare, color), truth_coverage_at(s.width, s.height));
          r.line_coverage_error = ce.error();
          r.line_missed = ce.missed;
          r.line_extra = ce.extra;
        }
        it = measured.emplace(key, r).first;
      }
      BenchRow row = it->second;
      row.case_name = config.case_name;
      row.knob = config.knob;
      row.value = config.value;
      if (options.console) {
        std::fprintf(options.console,
                     "%-22s %-12s %-22s %8.3f ms (min %7.3f; constant %7.3f, min %7.3f; clear %7.3f) "
                     "x%.2f  rms %.5f  max %.4f  FLIP %.5f\n",
                     row.case_name.c_str(), row.knob.c_str(), row.value.c_str(), row.median_ms, row.min_ms,
                     row.floor_constant_ms, row.floor_constant_min_ms, row.floor_clear_ms, row.shading_cost(), row.rms,
                     row.max_error, row.flip_mean);
        if (!std::isnan(row.line_coverage_error)) {
          std::fprintf(options.console, "%-22s %-12s %-22s line coverage error %.4f (missed %.4f, extra %.4f)\n", "",
                       "", "", row.line_coverage_error, row.line_missed, row.line_extra);
        }
        std::fflush(options.console);
      }
      rows.push_back(std::move(row));
    }
  }
  mark_pareto_fronts(rows);
  return rows;
}

}  // namespace gooch::bench
