#include "harness/report/durations.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/report/json_results.h"

namespace gooch::report {
namespace {

constexpr const char* kFormat = "gooch-durations";
constexpr int kVersion = 1;

}  // namespace

Durations durations_of(const RunResults& results) {
  Durations out;
  for (const CaseResult& c : results.cases) {
    if (c.status == Status::unchanged) continue;
    const double ms = c.prepare_ms + c.render_ms + c.compare_ms;
    if (std::isfinite(ms) && ms >= 0) out[c.id()] = ms;
  }
  return out;
}

Durations read_durations(const std::string& path) {
  const std::string text = read_input_file(path, kMaxResultsFileBytes, "durations file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(ExitCode::input, path + ": not valid JSON: " + e.what());
  }
  const auto format = j.is_object() && j.contains("format") && j["format"].is_string()
                          ? j["format"].get<std::string>()
                          : std::string();
  if (format != kFormat) {
    // Anything else is read as results.json, whose reader names what is wrong.
    return durations_of(results_from_json(text, path));
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<long long>() != kVersion) {
    throw Error(ExitCode::input, path + ": version: expected " + std::to_string(kVersion));
  }
  if (!j.contains("cases") || !j["cases"].is_object()) {
    throw Error(ExitCode::input, path + ": cases: expected an object of milliseconds by suite/case");
  }
  Durations out;
  for (auto it = j["cases"].begin(); it != j["cases"].end(); ++it) {
    if (!it.value().is_number() || !(it.value().get<double>() >= 0) || !std::isfinite(it.value().get<double>())) {
      throw Error(ExitCode::input, path + ": cases." + it.key() + ": expected milliseconds >= 0, got " +
                                       it.value().dump().substr(0, 40));
    }
    out[it.key()] = it.value().get<double>();
  }
  return out;
}

void write_durations(const std::string& path, const Durations& durations) {
  nlohmann::json cases = nlohmann::json::object();
  for (const auto& [id, ms] : durations) cases[id] = ms;
  const nlohmann::json j = {{"format", kFormat}, {"version", kVersion}, {"cases", cases}};
  write_text_atomically(path, j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

std::map<std::string, double> suite_durations(const Durations& durations, const std::string& suite) {
  std::map<std::string, double> out;
  const std::string prefix = suite + "/";
  for (auto it = durations.lower_bound(prefix); it != durations.end() && it->first.compare(0, prefix.size(), prefix) == 0;
       ++it) {
    out[it->first.substr(prefix.size())] = it->second;
  }
  return out;
}

}  // namespace gooch::report
