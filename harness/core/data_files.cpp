#include "harness/core/data_files.h"

#include <cstdlib>
#include <system_error>

namespace gooch {

namespace fs = std::filesystem;

fs::path data_file(const std::string& relative) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = ec ? fs::path(".") : exe.parent_path();
  const fs::path installed = (dir / GOOCH_BIN_TO_DATADIR / "gooch" / relative).lexically_normal();
  const fs::path build_tree = (dir / GOOCH_BUILD_TO_SOURCE / relative).lexically_normal();
  for (const fs::path& p : {installed, build_tree}) {
    if (fs::exists(p, ec)) return p;
  }
  if (const char* source = std::getenv("GOOCH_SOURCE_DIR"); source && *source) {
    const fs::path p = fs::path(source) / relative;
    if (fs::exists(p, ec)) return p;
  }
  return installed;
}

}  // namespace gooch
