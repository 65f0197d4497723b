#include "lighting/gooch.h"

#include "lighting/highlight.h"

namespace gooch::lighting {

namespace {
constexpr CoolWarmPreset kPresets[] = {kCoolWarmDefault, kCoolWarmQt3d};
}  // namespace

std::span<const CoolWarmPreset> cool_warm_presets() { return kPresets; }

const CoolWarmPreset* find_cool_warm_preset(std::string_view name) {
  for (const CoolWarmPreset& p : kPresets) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

Color gooch_cool(const GoochParams& p) { return clamp_display(Color(0.0, 0.0, p.b) + p.alpha * p.kd); }
Color gooch_warm(const GoochParams& p) { return clamp_display(Color(p.y, p.y, 0.0) + p.beta * p.kd); }

Color gooch(const GoochParams& p, const Vec3& n, const Vec3& l, const Vec3& v) {
  const double t = 0.5 * (1.0 + glm::dot(n, l));
  const Color base = t * gooch_warm(p) + (1.0 - t) * gooch_cool(p);
  return clamp_display(
      apply_highlight(p.highlight, base, p.ks * phong_highlight(n, l, v, p.exponent), glm::dot(n, l)));
}

}  // namespace gooch::lighting
