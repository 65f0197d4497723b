#pragma once
// What a figure's labels say about its cells, measured by gooch on the image
// it wrote rather than typed into the suite. SIG98 Fig. 6 promises "constant
// luminance": the paper suite's Fig. 6 sheet says, for each cell, how far CIE
// L* runs over the surface as an sRGB display shows the written PNG
// (lighting/colour.h), so a reader sees the display-value variant's
// luminance ramp and the linear-light variant's flat lightness as numbers.

#include <cstdint>
#include <string>
#include <vector>

#include "harness/image/image.h"
#include "harness/runner/case_renderer.h"
#include "harness/suite/case_spec.h"

namespace gooch::runner {

// The pixels of a rendered case that show its surface's shading alone, one
// byte a pixel (1: surface): every sample covered by the surface (alpha 1 in
// a render of the case without lines over a transparent background, so
// antialiased silhouettes are out) and no edge line touching the pixel (the
// case's own render, `rendered`, equals that render there). Costs one render.
std::vector<std::uint8_t> surface_pixels(GlCaseRenderer& renderer, const suite::CaseSpec& spec,
                                         const ImageF& rendered);

struct LightnessRange {
  double min = 0.0, max = 0.0;  // CIE L*, 0..100
  std::size_t pixels = 0;       // how many were measured; 0: min and max mean nothing
  double range() const { return max - min; }
};

// CIE L* of each pixel of `display` (display values, e.g. an 8-bit PNG read
// back, decoded as an sRGB display shows them) where `mask` is 1.
LightnessRange lightness_range(const ImageF& display, const std::vector<std::uint8_t>& mask);

// "L* 32.1 to 32.5" (one decimal), or "L*: no surface pixels".
std::string describe(const LightnessRange& r);

}  // namespace gooch::runner
