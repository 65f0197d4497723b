#pragma once
// Where a reference image came from, recorded beside it by `gooch bless`
// (<reference stem>.provenance.json): the renderer and driver strings, the
// CPU vector features llvmpipe compiles for (references differ across them,
// which is why tolerances exist), the tool version and the date.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/gl/context.h"

namespace gooch::runner {

struct Provenance {
  std::string tool_version;
  std::string backend, device;
  std::string gl_renderer, gl_version, gl_vendor;
  std::string driver;                      // e.g. "Mesa 22.3.6", parsed from GL_VERSION
  std::vector<std::string> cpu_features;   // the SIMD flags of /proc/cpuinfo that LLVM can use
  std::string llvmpipe_vector_bits;        // "256" from "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string renderer_key;                // harness/runner/renderer_key.h
  std::string date;                        // UTC, ISO 8601
};

Provenance current_provenance(const gl::ContextInfo& info);
// A run that opens no GL context (check --images judges files another
// program rendered): the tool version and the date, backend "none", and in
// place of GL's renderer string where the images came from ("images read
// from DIR, rendered elsewhere"); no driver, no CPU features (this machine
// did not render them).
Provenance images_provenance(const std::string& images_dir);
nlohmann::json to_json(const Provenance& p);

}  // namespace gooch::runner
