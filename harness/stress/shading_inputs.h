#pragma once
// Inputs for stressing the lighting models (SIG98 sections 4-6 via
// lighting/models.h): seeded random unit vectors, dot products within 1e-7
// of -1, 0 and 1, non-normalised, zero-length and non-finite vectors, and
// each model's parameters at the ends of their documented ranges and beyond.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "lighting/models.h"

namespace gooch::stress {

struct ShadingSample {
  glm::vec3 n, l, v;  // as the GPU receives them (float)
  bool valid = true;  // unit vectors (to float rounding): GL must agree with CPU
};

// Deterministic for a seed: std::mt19937_64's sequence is fixed by the
// standard, and every draw here is made from its raw outputs.
class SampleSource {
 public:
  explicit SampleSource(std::uint64_t seed) : engine_(seed) {}
  double unit();                  // [0, 1)
  glm::dvec3 unit_vector();       // uniform on the sphere
  glm::dvec3 orthogonal_to(const glm::dvec3& a);  // a random unit vector orthogonal to unit a
  // A unit vector u with dot(u, a) = c exactly in exact arithmetic.
  glm::dvec3 with_dot(const glm::dvec3& a, double c);
  glm::dvec3 invalid_vector();    // zero, tiny, huge, denormal, NaN or Inf components
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

// `count` samples: about 70% random unit triples, 15% with n.l or r.v
// within 1e-7 of -1, 0 or 1 (r the mirror of l about n), 15% invalid.
std::vector<ShadingSample> make_samples(SampleSource& source, std::size_t count);

// What the shading passes feed a model: every vector through
// safe_normalize (fallback +z), the CPU twin of the guard in
// harness/render/shaders/shade_probe.frag (GUARD_INPUTS).
lighting::Color guarded_shade(const lighting::AnyParams& params, const glm::dvec3& n, const glm::dvec3& l,
                              const glm::dvec3& v);

struct ParamVariant {
  std::string label;           // e.g. "exponent=1e4"
  lighting::AnyParams params;
  bool in_range = true;        // within the documented ranges: GL must agree with CPU
  bool must_throw = false;     // outside what the model accepts: must be rejected with ExitCode::input
  // The output must lie in [0, 1]. False only for Lambert with a negative
  // kd or ka or max(kd)*(1 + ka) > 1: eq. 1 is not clamped (lighting/lambert.h, and its
  // test pins 1.125 for kd.b = 0.9, ka = 0.25), so there only finiteness is
  // checked. Every other model clamps its result.
  bool display_range = true;
};

// The defaults, every field at each end of its documented range, all at
// once at each end, and each field beyond each end: the ranges each
// parameter struct declares in its visit() list (lighting/field_range.h).
std::vector<ParamVariant> param_variants(const lighting::AnyParams& defaults);

}  // namespace gooch::stress
