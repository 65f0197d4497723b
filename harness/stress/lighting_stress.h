#pragma once
// Numerical stress of every lighting model of lighting/models.h (SIG98
// sections 4-6), on the CPU (double) and through its GLSL twin (float).
//
// What must hold, for every input (valid, near-degenerate or invalid) and
// every parameter variant that the model accepts: no NaN or Inf in the
// output and every channel in [0, 1]. For unit inputs and parameters within
// their documented ranges, GL agrees with the CPU within the tolerance:
// 1e-5, plus p*2^-20 for a model with highlight exponent p: the error GLSL
// allows pow(x, p) = exp2(p*log2(x)) (log2: 2^-21 absolute, GLSL 4.50
// section 4.7.1) plus float's rounding of x = r.v, both amplified by p
// (2.9e-5 at p = 30). Where GL and
// CPU differ by more, the input sits on a discontinuity (the metal stripe
// coordinate near the milling axis, the white stripe's edge, a pow(x, p<1)
// at x = 0) or a steep slope: there GL must lie within the tolerance of the
// range of CPU values over inputs within kNeighbourhoodRadians of its own,
// which covers float's rounding of the inputs (~6e-8) and of GLSL's dot
// products and normalisation many times over. Such inputs are counted in
// the case's note.

#include <cstdint>
#include <vector>

#include "harness/render/shade_probe.h"
#include "harness/stress/shading_inputs.h"
#include "harness/stress/stress_result.h"

namespace gooch::stress {

inline constexpr double kNeighbourhoodRadians = 1e-6;

struct LightingStressOptions {
  std::size_t samples = std::size_t(1) << 20;          // main batch per model (one 1024x1024 draw)
  std::size_t variant_samples = std::size_t(1) << 14;  // per parameter variant
  std::uint64_t seed = 1998;
};

// GL-vs-CPU tolerance for the parameters (see the file comment).
double agreement_tolerance(const lighting::AnyParams& params);

// The worst range violation of a colour: 0 inside [0,1], +Inf for NaN/Inf.
double range_violation(const lighting::Color& c);

// How far GL's value g lies outside the CPU's values over inputs within
// kNeighbourhoodRadians of (n, l, v) (guarded), per channel, at worst.
double neighbourhood_excess(const lighting::AnyParams& params, const glm::dvec3& n, const glm::dvec3& l,
                            const glm::dvec3& v, const glm::dvec3& g, SampleSource& source);

// "lighting.<model>.cpu": every sample and every parameter variant on the
// CPU; error = range_violation; tolerance 0. Variants the model must reject
// count as passing only if they throw gooch::Error(ExitCode::input).
StressResult stress_model_cpu(const lighting::AnyParams& defaults, const LightingStressOptions& options);

// GLSL shade() after the surface passes' guard, on samples, through the
// shade probe (harness/render/shade_probe.h); needs a current GL context.
std::vector<glm::vec4> evaluate_on_gl(render::ShadeProbe& probe, const lighting::AnyParams& params,
                                      const std::vector<ShadingSample>& samples);

// "lighting.<model>.gl": the main batch and every variant through the GLSL
// twin; error = range violation everywhere (alpha too), and for valid
// samples of in-range variants the GL-vs-CPU difference (see the file
// comment); tolerance agreement_tolerance() of each variant, reported as the
// defaults' one (errors are scaled to it).
StressResult stress_model_gl(render::ShadeProbe& probe, const lighting::AnyParams& defaults,
                             const LightingStressOptions& options);

}  // namespace gooch::stress
