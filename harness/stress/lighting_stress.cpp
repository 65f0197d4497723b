#include "harness/stress/lighting_stress.h"

#include <algorithm>
#include <cmath>

#include "harness/core/error.h"
#include "harness/core/printf_text.h"

namespace gooch::stress {

using lighting::AnyParams;
using lighting::Color;

namespace {

std::string vec_text(const glm::vec3& a) {
  return printf_text("(%.9g, %.9g, %.9g)", double(a.x), double(a.y), double(a.z));
}

std::string sample_text(const std::string& variant, const ShadingSample& s) {
  return variant + ": n=" + vec_text(s.n) + " l=" + vec_text(s.l) + " v=" + vec_text(s.v);
}

glm::dvec3 as_double(const glm::vec3& a) { return glm::dvec3(a); }

double highest_exponent(const AnyParams& params) {
  double e = 0.0;
  std::visit(
      [&](const auto& p) {
        if constexpr (requires { p.exponent; }) e = p.exponent;
      },
      params);
  return e;
}

// CPU throws for what the model rejects; anything else is a failure.
bool rejects_with_input_error(const AnyParams& params, bool gl, render::ShadeProbe* probe) {
  try {
    if (gl) {
      evaluate_on_gl(*probe, params, {ShadingSample{}});
    } else {
      guarded_shade(params, {0, 0, 1}, {0, 0, 1}, {0, 0, 1});
    }
  } catch (const Error& e) {
    return e.code() == ExitCode::input;
  }
  return false;
}

}  // namespace

// How far `g` lies outside the CPU's values over inputs within the
// neighbourhood of (n, l, v), per channel, at worst.
double neighbourhood_excess(const AnyParams& params, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v,
                            const glm::dvec3& g, SampleSource& source) {
  glm::dvec3 lo = guarded_shade(params, n, l, v), hi = lo;
  const auto nudge = [&](const glm::dvec3& a) { return a + kNeighbourhoodRadians * source.unit_vector(); };
  for (int k = 0; k < 24; ++k) {
    // Alternate: one vector at a time (the axis-aligned extremes of a
    // discontinuity), then all three.
    const int which = k % 4;
    const Color c = guarded_shade(params, which == 0 || which == 3 ? nudge(n) : n,
                                  which == 1 || which == 3 ? nudge(l) : l, which == 2 || which == 3 ? nudge(v) : v);
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  const glm::dvec3 below = lo - g, above = g - hi;
  return std::max({0.0, below.x, below.y, below.z, above.x, above.y, above.z});
}

double agreement_tolerance(const AnyParams& params) {
  // GLSL 4.50 section 4.7.1: pow(x, y) is exp2(y*log2(x)), and log2 has an
  // absolute error of at most 2^-21 on [0.5, 2]; float's rounding of
  // x = r.v (a few ulps, under 2^-21 near 1) adds as much. A highlight
  // h = x^p <= 1 may therefore be off by p*2^-20.
  return 1e-5 + std::max(0.0, highest_exponent(params)) * 0x1.0p-20;
}

namespace {
double finiteness_violation(const Color& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) ? 0.0 : std::numeric_limits<double>::infinity();
}
}  // namespace

double range_violation(const Color& c) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(c[i])) return std::numeric_limits<double>::infinity();
    worst = std::max({worst, -c[i], c[i] - 1.0});
  }
  return worst;
}

StressResult stress_model_cpu(const AnyParams& defaults, const LightingStressOptions& options) {
  const std::string model(lighting::model_name(defaults));
  SampleSource source(options.seed);
  WorstError worst;
  std::uint64_t evaluations = 0;
  int rejected = 0, unclamped = 0;
  for (const ParamVariant& variant : param_variants(defaults)) {
    unclamped += variant.display_range ? 0 : 1;
    if (variant.must_throw) {
      ++rejected;
      worst.update(rejects_with_input_error(variant.params, false, nullptr) ? 0.0 : 1.0, 0.0,
                   variant.label + ": expected gooch::Error(input)");
      continue;
    }
    const bool main = variant.label == "defaults";
    const std::vector<ShadingSample> samples = make_samples(source, main ? options.samples : options.variant_samples);
    for (const ShadingSample& s : samples) {
      const Color c = guarded_shade(variant.params, as_double(s.n), as_double(s.l), as_double(s.v));
      const double e = variant.display_range ? range_violation(c) : finiteness_violation(c);
      worst.update_lazy(e, 0.0, [&] { return sample_text(variant.label, s); });
    }
    evaluations += samples.size();
  }
  std::string note = std::to_string(rejected) + " rejected variants checked to throw";
  if (unclamped > 0) note += ", " + std::to_string(unclamped) + " unclamped eq. 1 variants checked for finiteness only";
  return make_result("lighting." + model + ".cpu", evaluations, worst, 0.0, note);
}

std::vector<glm::vec4> evaluate_on_gl(render::ShadeProbe& probe, const AnyParams& params,
                                      const std::vector<ShadingSample>& samples) {
  std::vector<render::ShadeInput> inputs;
  inputs.reserve(samples.size());
  for (const ShadingSample& s : samples) inputs.push_back({s.n, s.l, s.v});
  return probe.evaluate(params, inputs, render::ProbeInputs::guarded);
}

StressResult stress_model_gl(render::ShadeProbe& probe, const AnyParams& defaults, const LightingStressOptions& options) {
  const std::string model(lighting::model_name(defaults));
  SampleSource source(options.seed);
  SampleSource nudges(options.seed ^ 0x5eedULL);
  const double tolerance = agreement_tolerance(defaults);
  WorstError worst;
  std::uint64_t evaluations = 0, neighbourhood_checks = 0;
  int rejected = 0;
  for (const ParamVariant& variant : param_variants(defaults)) {
    if (variant.must_throw) {
      ++rejected;
      worst.update(rejects_with_input_error(variant.params, true, &probe) ? 0.0 : tolerance * 2.0, tolerance,
                   variant.label + ": expected gooch::Error(input)");
      continue;
    }
    const bool main = variant.label == "defaults";
    const std::vector<ShadingSample> samples = make_samples(source, main ? options.samples : options.variant_samples);
    const std::vector<glm::vec4> gl_out = evaluate_on_gl(probe, variant.params, samples);
    // Errors are scaled to the reported (defaults') tolerance.
    const double scale = tolerance / agreement_tolerance(variant.params);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const ShadingSample& s = samples[i];
      const glm::dvec3 g(gl_out[i]);
      double e = variant.display_range ? range_violation(g) : finiteness_violation(g);
      if (!std::isfinite(gl_out[i].w) || gl_out[i].w != 1.0f) e = std::numeric_limits<double>::infinity();
      if (e == 0.0 && s.valid && variant.in_range) {
        const Color c = guarded_shade(variant.params, as_double(s.n), as_double(s.l), as_double(s.v));
        const glm::dvec3 d = glm::abs(g - c);
        double agreement = std::max({d.x, d.y, d.z}) * scale;
        if (agreement > tolerance) {
          ++neighbourhood_checks;
          agreement = neighbourhood_excess(variant.params, as_double(s.n), as_double(s.l), as_double(s.v), g, nudges) * scale;
        }
        e = agreement;
      } else if (e > 0.0) {
        e += tolerance;  // reported as tolerance + violation: a range violation of any size fails
      }
      worst.update_lazy(e, tolerance, [&] { return sample_text(variant.label, s); });
    }
    evaluations += samples.size();
  }
  return make_result("lighting." + model + ".gl", evaluations, worst, tolerance,
                     std::to_string(neighbourhood_checks) + " inputs checked against the CPU's neighbourhood, " +
                         std::to_string(rejected) + " rejected variants checked to throw");
}

}  // namespace gooch::stress
