#include "harness/runner/renderer_key.h"

#include <regex>

#include "harness/core/files.h"
#include "harness/core/paths.h"

namespace gooch::runner {

namespace fs = std::filesystem;

namespace {

bool key_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_'; }

// Lower case, every run of other characters one '_', none at either end.
std::string field_value(const std::string& s) {
  std::string out;
  bool gap = false;
  for (char c : s) {
    const char l = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
    if (key_char(l) && l != '_') {
      if (gap && !out.empty()) out += '_';
      out += l;
      gap = false;
    } else {
      gap = true;
    }
  }
  return out.empty() ? "unknown" : out;
}

}  // namespace

std::string RendererKey::text() const {
  std::string out;
  for (const auto& [name, value] : fields) out += (out.empty() ? "" : "-") + value;
  return out;
}

RendererKey renderer_key(const gl::ContextInfo& info) {
  RendererKey key;
  const std::string renderer = info.gl_renderer.substr(0, info.gl_renderer.find('('));
  key.fields.emplace_back("renderer", field_value(renderer));
  if (key.fields[0].second == "llvmpipe") {
    std::smatch m;
    static const std::regex bits(R"(([0-9]+) bits)");
    key.fields.emplace_back("bits", std::regex_search(info.gl_renderer, m, bits) ? m[1].str() : "unknown");
  }
  std::smatch m;
  static const std::regex mesa(R"(Mesa ([0-9][0-9.]*))");
  // "4.6.0 NVIDIA 535.104.05": the driver's version is the last word.
  static const std::regex vendor_version(R"(^[0-9]+\.[0-9]+(\.[0-9]+)? +(.* )?([^ ]+) *$)");
  if (std::regex_search(info.gl_version, m, mesa)) {
    key.fields.emplace_back("driver", "mesa" + field_value(m[1].str()));
  } else {
    const std::string vendor = field_value(info.gl_vendor.substr(0, info.gl_vendor.find(' ')));
    const std::string version =
        std::regex_search(info.gl_version, m, vendor_version) ? m[3].str() : info.gl_version;
    key.fields.emplace_back("driver", vendor + field_value(version));
  }
  return key;
}

std::string Baseline::describe() const {
  return path.filename().string() + (key.empty() ? " (default)" : " (renderer key " + key + ")");
}

Baseline select_baseline(const fs::path& reference, const std::string& running) {
  if (!running.empty()) {
    for (const std::string& key : key_prefixes(running)) {
      const fs::path keyed = keyed_reference(reference, key);
      if (input_exists(keyed)) return {keyed, key};
    }
  }
  return {reference, ""};
}

std::optional<std::pair<std::string, compare::Tolerance>> select_tolerance(
    const std::map<std::string, compare::Tolerance>& keyed, const std::string& running) {
  std::optional<std::pair<std::string, compare::Tolerance>> best;
  int best_fields = -1;
  for (const auto& [key, tolerance] : keyed) {
    const std::optional<int> n = key_match(key, running);
    if (n && *n > best_fields) {
      best_fields = *n;
      best = {key, tolerance};
    }
  }
  return best;
}

}  // namespace gooch::runner
