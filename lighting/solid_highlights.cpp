#include "lighting/solid_highlights.h"

#include "lighting/highlight.h"

namespace gooch::lighting {

Color solid_highlights(const SolidHighlightsParams& p, const Vec3& n, const Vec3& l, const Vec3& v) {
  const Color base = clamp_display(p.kd);
  return clamp_display(
      apply_highlight(p.highlight, base, p.ks * phong_highlight(n, l, v, p.exponent), glm::dot(n, l)));
}

}  // namespace gooch::lighting
