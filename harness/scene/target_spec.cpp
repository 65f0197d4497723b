#include "harness/scene/target_spec.h"

#include "harness/core/error.h"

namespace gooch::scene {

const char* to_string(ColorFormat f) {
  switch (f) {
    case ColorFormat::rgba8: return "rgba8";
    case ColorFormat::rgba16f: return "rgba16f";
    case ColorFormat::rgba32f: return "rgba32f";
  }
  return "?";
}

const char* to_string(DepthFormat f) {
  switch (f) {
    case DepthFormat::none: return "none";
    case DepthFormat::d24: return "d24";
    case DepthFormat::d32f: return "d32f";
  }
  return "?";
}

ColorFormat parse_color_format(const std::string& s) {
  if (s == "rgba8") return ColorFormat::rgba8;
  if (s == "rgba16f") return ColorFormat::rgba16f;
  if (s == "rgba32f") return ColorFormat::rgba32f;
  throw Error(ExitCode::usage, "unknown colour format '" + s + "': expected rgba8, rgba16f or rgba32f");
}

}  // namespace gooch::scene
