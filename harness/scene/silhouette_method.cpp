#include "harness/scene/silhouette_method.h"

#include "harness/core/error.h"

namespace gooch::scene {

const std::vector<std::string>& silhouette_method_names() {
  static const std::vector<std::string> names{"exact", "backface_lines", "backface_offset"};
  return names;
}

const char* to_string(SilhouetteMethod m) { return silhouette_method_names()[std::size_t(m)].c_str(); }

SilhouetteMethod parse_silhouette_method(const std::string& s) {
  const std::vector<std::string>& names = silhouette_method_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == s) return SilhouetteMethod(i);
  }
  std::string valid;
  for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
  throw Error(ExitCode::usage, "unknown silhouette method '" + s + "': expected one of " + valid);
}

}  // namespace gooch::scene
