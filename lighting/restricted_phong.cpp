#include "lighting/restricted_phong.h"

#include <algorithm>
#include <sstream>

#include "lighting/highlight.h"

namespace gooch::lighting {

Color restricted_phong(const RestrictedPhongParams& p, const Vec3& n, const Vec3& l, const Vec3& v) {
  const double x = glm::dot(n, l);
  const Color base = clamp_display(p.kd * p.ka + p.kd * std::max(0.0, x));
  return clamp_display(
      apply_highlight(p.highlight, base, p.ks * phong_highlight(n, l, v, p.exponent), glm::dot(n, l)));
}

std::string RestrictedPhongParams::cross_field_error() const {
  for (int c = 0; c < 3; ++c) {
    const double top = kd[c] * (1.0 + ka);
    if (top > 1.0 + 1e-12) {
      std::ostringstream s;
      s << "kd*(1+ka) = " << top << " in channel " << "rgb"[c] << " exceeds 1: the lit side would saturate to white "
        << "and hide the highlights the restriction keeps readable (lower kd or ka)";
      return s.str();
    }
  }
  return "";
}

}  // namespace gooch::lighting
