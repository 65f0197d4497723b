#include "harness/stress/shading_inputs.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

namespace gooch::stress {

using lighting::AnyParams;
using lighting::Color;

double SampleSource::unit() { return double(engine_() >> 11) * 0x1.0p-53; }

glm::dvec3 SampleSource::unit_vector() {
  const double z = 2.0 * unit() - 1.0, phi = 2.0 * 3.14159265358979323846 * unit();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

glm::dvec3 SampleSource::orthogonal_to(const glm::dvec3& a) {
  for (;;) {
    const glm::dvec3 u = unit_vector();
    const glm::dvec3 t = u - glm::dot(u, a) * a;
    const double len = glm::length(t);
    if (len > 1e-3) return t / len;
  }
}

glm::dvec3 SampleSource::with_dot(const glm::dvec3& a, double c) {
  c = std::clamp(c, -1.0, 1.0);
  return c * a + std::sqrt(std::max(0.0, 1.0 - c * c)) * orthogonal_to(a);
}

glm::dvec3 SampleSource::invalid_vector() {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const glm::dvec3 u = unit_vector();
  switch (engine_() % 8) {
    case 0: return glm::dvec3(0.0);
    case 1: return u * 1e-30;                      // underflows float's len2: falls back on the GPU
    case 2: return u * 1e20;                        // overflows float's len2
    case 3: return u * double(std::numeric_limits<float>::denorm_min());
    case 4: return glm::dvec3(nan, u.y, u.z);
    case 5: return glm::dvec3(u.x, (engine_() & 1) ? inf : -inf, u.z);
    case 6: return u * std::pow(10.0, 8.0 * unit() - 4.0);  // non-normalised, finite
    default: return glm::dvec3(inf, -inf, nan);
  }
}

std::vector<ShadingSample> make_samples(SampleSource& s, std::size_t count) {
  std::vector<ShadingSample> out(count);
  static constexpr double kEnds[3] = {-1.0, 0.0, 1.0};
  for (ShadingSample& sample : out) {
    const std::uint64_t kind = s.engine()() % 100;
    glm::dvec3 n = s.unit_vector(), l = s.unit_vector(), v = s.unit_vector();
    if (kind >= 70 && kind < 85) {
      // Within 1e-7 of an end: of n.l, or of r.v with r = 2(n.l)n - l.
      const double c = kEnds[s.engine()() % 3] + (2.0 * s.unit() - 1.0) * 1e-7;
      if (kind < 78) {
        n = s.with_dot(l, c);
      } else {
        const glm::dvec3 r = 2.0 * glm::dot(n, l) * n - l;
        v = s.with_dot(glm::normalize(r), c);
      }
    }
    sample.valid = kind < 85;
    if (!sample.valid) {
      // One, two or all three vectors invalid.
      const std::uint64_t mask = 1 + s.engine()() % 7;
      if (mask & 1) n = s.invalid_vector();
      if (mask & 2) l = s.invalid_vector();
      if (mask & 4) v = s.invalid_vector();
    }
    sample.n = glm::vec3(n);
    sample.l = glm::vec3(l);
    sample.v = glm::vec3(v);
  }
  return out;
}

Color guarded_shade(const AnyParams& params, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v) {
  const glm::dvec3 z(0.0, 0.0, 1.0);
  return lighting::shade(params, lighting::safe_normalize(n, z), lighting::safe_normalize(l, z),
                         lighting::safe_normalize(v, z));
}

namespace {

enum class End { lo, hi, below, above };

// The ends of a field's declared range (lighting/field_range.h) and values
// beyond them: half the range's width past each end, one past it for
// integers; nullopt where that is not representable (an int at INT_MAX).
std::optional<double> end_value(const lighting::FieldRange& r, End e, bool integral) {
  const double beyond = integral ? 1.0 : 0.5 * (r.hi - r.lo);
  switch (e) {
    case End::lo: return r.lo;
    case End::hi: return r.hi;
    case End::below:
      if (integral && r.lo - beyond < double(std::numeric_limits<int>::min())) return std::nullopt;
      return r.lo - beyond;
    case End::above:
      if (integral && r.hi + beyond > double(std::numeric_limits<int>::max())) return std::nullopt;
      return r.hi + beyond;
  }
  return std::nullopt;
}

// Sets `field` (or every ranged field when field is null) to an end.
// Returns false if nothing was set. The milling axis is varied on its own
// (param_variants), not here.
bool set_end(AnyParams& params, const char* field, End e) {
  bool set = false;
  lighting::visit_fields(params, [&](const char* name, auto& value, const lighting::FieldRange& range) {
    if (field && std::strcmp(name, field) != 0) return;
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, double>) {
      if (const auto v = end_value(range, e, false)) value = *v, set = true;
    } else if constexpr (std::is_same_v<T, glm::dvec3>) {
      if (std::strcmp(name, "axis") == 0) return;
      if (const auto v = end_value(range, e, false)) value = glm::dvec3(*v), set = true;
    } else if constexpr (std::is_same_v<T, int>) {
      if (const auto v = end_value(range, e, true)) value = int(*v), set = true;
    } else if constexpr (std::is_same_v<T, bool>) {
      if (e == End::lo || e == End::hi) value = e == End::hi, set = true;
    }
  });
  return set;
}

// Outside what the model accepts at all (metal's table), as opposed to
// outside the documented range but still shaded.
bool rejected(const AnyParams& params) {
  if (const auto* m = std::get_if<lighting::MetalParams>(&params)) {
    return m->stripe_count < 1 || m->stripe_count > lighting::kMaxMetalStripes ||
           (m->variant != lighting::metal_sig98 && m->variant != lighting::metal_iti);
  }
  return false;
}

bool consistent(const AnyParams& params) {
  if (const auto* m = std::get_if<lighting::MetalParams>(&params)) return m->stripe_min <= m->stripe_max;
  return true;
}

}  // namespace

std::vector<ParamVariant> param_variants(const AnyParams& defaults) {
  std::vector<ParamVariant> out;
  out.push_back({"defaults", defaults, true, false, true});
  const auto add = [&](const std::string& label, AnyParams p, bool in_range) {
    const bool reject = rejected(p), display = true;  // every model clamps to [0,1]
    out.push_back({label, std::move(p), in_range && !reject && consistent(p), reject, display});
  };
  for (End e : {End::lo, End::hi}) {
    AnyParams p = defaults;
    set_end(p, nullptr, e);
    add(e == End::lo ? "all at lower ends" : "all at upper ends", p, true);
  }
  for (const std::string& name : lighting::field_names(defaults)) {
    static constexpr const char* kLabels[] = {"lower end", "upper end", "below range", "above range"};
    for (End e : {End::lo, End::hi, End::below, End::above}) {
      AnyParams p = defaults;
      if (!set_end(p, name.c_str(), e)) continue;
      add(name + " " + kLabels[int(e)], p, e == End::lo || e == End::hi);
    }
  }
  // The milling axis (metal): along each pole of the frame's helper choice,
  // zero (documented to mean y), and beyond: tiny and infinite.
  if (std::holds_alternative<lighting::MetalParams>(defaults)) {
    const double inf = std::numeric_limits<double>::infinity();
    const std::pair<const char*, glm::dvec3> axes[] = {{"axis x", {1, 0, 0}},      {"axis z", {0, 0, 1}},
                                                        {"axis diagonal", {1, 1, 1}}, {"axis zero", {0, 0, 0}},
                                                        {"axis tiny", {1e-25, 0, 0}}, {"axis infinite", {inf, 0, 0}}};
    for (const auto& [label, axis] : axes) {
      AnyParams p = defaults;
      std::get<lighting::MetalParams>(p).axis = axis;
      add(label, p, glm::length(axis) < 10.0 && (glm::length(axis) == 0.0 || glm::length(axis) > 1e-3));
    }
  }
  return out;
}

}  // namespace gooch::stress
