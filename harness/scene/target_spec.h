#pragma once
// What a render target is, as data: size, colour and depth formats, samples.
// GL-free, so that suites, the ground truth and the renderer share one
// description (harness/render/render_target.h makes the GL object from it).

#include <string>

namespace gooch::scene {

enum class ColorFormat { rgba8, rgba16f, rgba32f };
enum class DepthFormat { none, d24, d32f };

const char* to_string(ColorFormat f);
const char* to_string(DepthFormat f);
// "rgba8" | "rgba16f" | "rgba32f"; throws gooch::Error(ExitCode::usage) naming the value.
ColorFormat parse_color_format(const std::string& s);

struct TargetSpec {
  int width = 512;
  int height = 512;
  ColorFormat color = ColorFormat::rgba8;
  DepthFormat depth = DepthFormat::d24;
  int samples = 1;  // 1, 2 or 4 (at most GL_MAX_SAMPLES)

  bool operator==(const TargetSpec&) const = default;
};

// The largest width or height gooch renders, whatever GL allows.
inline constexpr int kMaxTargetSize = 8192;

// The most samples one image may take, pixels times samples a pixel, in GL
// or in the ground truth: the largest target (8192 x 8192) at 4x MSAA. For
// GL it follows from kMaxTargetSize and the sample counts a suite takes (1,
// 2, 4), held by a static_assert in the suite reader so that raising either
// keeps the bound; for the truth (pixels x spp) it is checked before
// anything is traced (exit 9). Measured on 2 cores with llvmpipe: a
// 4096x4096 4x RGBA32F check peaks at 2.1 GB, 8192x8192 4x RGBA16F renders
// in 43 s within 6 GB (llvmpipe itself refuses RGBA32F multisample targets
// of 2 GiB of colour: GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT); the truth traces
// about 4.4M samples a second, so the cap is about a minute of tracing.
inline constexpr long long kMaxImageSamples = 1LL << 28;

}  // namespace gooch::scene
