#include "lighting/tone.h"

#include <sstream>

#include "lighting/highlight.h"

namespace gooch::lighting {

std::string ToneParams::cross_field_error() const {
  const double max_y = kRec709BlueLuminance / kRec709YellowLuminance;
  if (constant_luminance == tone_b_from_y && y > max_y) {
    std::ostringstream s;
    s << "y = " << y << " with constant_luminance = 2 (b from y) gives b = " << y / max_y
      << " > 1: y must be at most 0.0722/0.9278 = " << max_y;
    return s.str();
  }
  return "";
}

ToneEnds tone_ends(const ToneParams& p) {
  switch (p.constant_luminance) {
    case tone_y_from_b: return {p.b, p.b * kRec709BlueLuminance / kRec709YellowLuminance};
    case tone_b_from_y: return {p.y * kRec709YellowLuminance / kRec709BlueLuminance, p.y};
    default: return {p.b, p.y};
  }
}

Color tone(const ToneParams& p, const Vec3& n, const Vec3& l, const Vec3& /*v*/) {
  const ToneEnds e = tone_ends(p);
  const double t = 0.5 * (1.0 + glm::dot(n, l));
  const Color cool(0.0, 0.0, e.b), warm(e.y, e.y, 0.0);
  return clamp_display(t * warm + (1.0 - t) * cool);
}

}  // namespace gooch::lighting
