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
// "none" | "d24" | "d32f"; throws gooch::Error(ExitCode::usage) naming the value.
DepthFormat parse_depth_format(const std::string& s);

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

}  // namespace gooch::scene
