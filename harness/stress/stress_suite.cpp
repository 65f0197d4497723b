#include "harness/stress/stress_suite.h"

#include <memory>

#include "harness/stress/geometry_stress.h"
#include "harness/stress/lighting_stress.h"

namespace gooch::stress {

namespace {

// `*` and `?` globs; several comma-separated patterns. (harness/suite's
// glob_match does the same, but linking the suite library for it would pull
// toml++ into a library that reads no files.)
bool glob(const char* p, const char* s) {
  if (*p == '\0') return *s == '\0';
  if (*p == '*') return glob(p + 1, s) || (*s != '\0' && glob(p, s + 1));
  return *s != '\0' && (*p == '?' || *p == *s) && glob(p + 1, s + 1);
}

bool selected(const std::string& filter, const std::string& name) {
  if (filter.empty()) return true;
  std::size_t start = 0;
  while (start <= filter.size()) {
    const std::size_t end = std::min(filter.find(',', start), filter.size());
    if (glob(filter.substr(start, end - start).c_str(), name.c_str())) return true;
    start = end + 1;
  }
  return false;
}

// Whether any case of the family could match: run a family only then.
bool family_selected(const std::string& filter, const std::string& prefix) {
  return filter.empty() || selected(filter, prefix) || filter.find('*') != std::string::npos ||
         filter.find(prefix.substr(0, prefix.size() - 1)) != std::string::npos;
}

}  // namespace

std::vector<StressResult> run_stress(const StressOptions& options,
                                     const std::function<void(const StressResult&)>& report) {
  std::vector<StressResult> results;
  const auto keep = [&](StressResult r) {
    if (!selected(options.filter, r.name)) return;
    if (report) report(r);
    results.push_back(std::move(r));
  };
  LightingStressOptions lighting_options;
  lighting_options.seed = options.seed;
  lighting_options.samples = options.quick ? (std::size_t(1) << 20) : (std::size_t(1) << 22);
  lighting_options.variant_samples = options.quick ? (std::size_t(1) << 14) : (std::size_t(1) << 16);
  std::unique_ptr<render::ShadeProbe> probe;
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    const lighting::AnyParams defaults = lighting::default_params(m.name);
    const std::string base = "lighting." + std::string(m.name);
    if (selected(options.filter, base + ".cpu")) keep(stress_model_cpu(defaults, lighting_options));
    if (options.gl && selected(options.filter, base + ".gl")) {
      if (!probe) probe = std::make_unique<render::ShadeProbe>();
      keep(stress_model_gl(*probe, defaults, lighting_options));
    }
  }
  probe.reset();
  if (options.gl && family_selected(options.filter, "geometry.")) {
    GeometryStressOptions geometry;
    geometry.size = options.quick ? 96 : 192;
    for (StressResult& r : stress_geometry(geometry)) keep(std::move(r));
  }
  return results;
}

}  // namespace gooch::stress
