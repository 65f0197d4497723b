#include "harness/runner/figure_measures.h"

#include <algorithm>

#include "harness/core/error.h"
#include "harness/core/printf_text.h"
#include "lighting/colour.h"

namespace gooch::runner {

std::vector<std::uint8_t> surface_pixels(GlCaseRenderer& renderer, const suite::CaseSpec& spec,
                                         const ImageF& rendered) {
  suite::CaseSpec bare = spec;
  bare.edges.silhouettes = bare.edges.boundaries = bare.edges.creases = false;
  bare.background = glm::dvec4(0.0);
  const ImageF surface = renderer.render(bare);
  if (surface.width != rendered.width || surface.height != rendered.height || rendered.channels < 3) {
    throw Error(ExitCode::internal, "surface_pixels: case " + spec.name + ": the render's size or channels differ");
  }
  std::vector<std::uint8_t> mask(std::size_t(surface.width) * std::size_t(surface.height), 0);
  for (int y = 0; y < surface.height; ++y) {
    for (int x = 0; x < surface.width; ++x) {
      bool shows = surface.at(x, y, 3) == 1.0f;
      for (int c = 0; c < 3 && shows; ++c) shows = surface.at(x, y, c) == rendered.at(x, y, c);
      mask[std::size_t(y) * std::size_t(surface.width) + std::size_t(x)] = shows ? 1 : 0;
    }
  }
  return mask;
}

LightnessRange lightness_range(const ImageF& display, const std::vector<std::uint8_t>& mask) {
  if (mask.size() != std::size_t(display.width) * std::size_t(display.height) || display.channels < 3) {
    throw Error(ExitCode::internal, "lightness_range: the mask does not match the image");
  }
  LightnessRange r;
  for (int y = 0; y < display.height; ++y) {
    for (int x = 0; x < display.width; ++x) {
      if (!mask[std::size_t(y) * std::size_t(display.width) + std::size_t(x)]) continue;
      const double l = lighting::display_lightness(
          lighting::Color(display.at(x, y, 0), display.at(x, y, 1), display.at(x, y, 2)));
      r.min = r.pixels ? std::min(r.min, l) : l;
      r.max = r.pixels ? std::max(r.max, l) : l;
      ++r.pixels;
    }
  }
  return r;
}

std::string describe(const LightnessRange& r) {
  if (r.pixels == 0) return "L*: no surface pixels";
  return printf_text("L* %.1f to %.1f", r.min, r.max);
}

}  // namespace gooch::runner
