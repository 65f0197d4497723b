#include "harness/runner/provenance.h"

#include "harness/core/files.h"
#include "harness/runner/renderer_key.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace gooch::runner {

namespace {

std::vector<std::string> simd_flags() {
  // The flags LLVM's x86 and arm back ends key their code generation on.
  static const std::set<std::string> relevant = {"sse2",    "sse3",    "ssse3",   "sse4_1",   "sse4_2",
                                                 "avx",     "avx2",    "fma",     "f16c",     "avx512f",
                                                 "avx512bw", "avx512vl", "avx512dq", "neon",    "asimd"};
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  std::set<std::string> found;
  while (std::getline(in, line)) {
    if (line.rfind("flags", 0) != 0 && line.rfind("Features", 0) != 0) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    for (std::string w; words >> w;) {
      if (relevant.count(w)) found.insert(w);
    }
    break;
  }
  return {found.begin(), found.end()};
}

}  // namespace

Provenance current_provenance(const gl::ContextInfo& info) {
  Provenance p;
  p.tool_version = GOOCH_VERSION;
  p.backend = info.backend;
  p.device = info.device;
  p.gl_renderer = info.gl_renderer;
  p.gl_version = info.gl_version;
  p.gl_vendor = info.gl_vendor;
  std::smatch m;
  static const std::regex mesa(R"(Mesa [0-9][0-9.]*[-a-z0-9]*)");
  if (std::regex_search(info.gl_version, m, mesa)) p.driver = m.str();
  if (p.driver.empty()) p.driver = info.gl_vendor + " " + info.gl_version;
  static const std::regex bits(R"(([0-9]+) bits)");
  if (info.gl_renderer.find("llvmpipe") != std::string::npos) {
    if (std::regex_search(info.gl_renderer, m, bits)) p.llvmpipe_vector_bits = m[1].str();
    p.cpu_features = simd_flags();
  }
  p.renderer_key = renderer_key(info).text();
  p.date = utc_timestamp();
  return p;
}

Provenance images_provenance(const std::string& images_dir) {
  Provenance p;
  p.tool_version = GOOCH_VERSION;
  p.backend = "none";
  p.gl_renderer = "images read from " + images_dir + ", rendered elsewhere";
  p.date = utc_timestamp();
  return p;
}

nlohmann::json to_json(const Provenance& p) {
  return {{"tool_version", p.tool_version}, {"backend", p.backend},   {"device", p.device},
          {"gl_renderer", p.gl_renderer},   {"gl_version", p.gl_version}, {"gl_vendor", p.gl_vendor},
          {"driver", p.driver},             {"cpu_features", p.cpu_features},
          {"llvmpipe_vector_bits", p.llvmpipe_vector_bits}, {"renderer_key", p.renderer_key}, {"date", p.date}};
}

}  // namespace gooch::runner
