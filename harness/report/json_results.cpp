#include "harness/report/json_results.h"


#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "harness/core/error.h"
#include "harness/core/files.h"

namespace gooch::report {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "gooch-results";
// Version 2 names count_fail / pixels "fraction_failing"; version 1 called
// the same value "fraction_over" and is still read.
constexpr int kVersion = 2;
constexpr int kOldestVersion = 1;

json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

}  // namespace

json to_json(const Tolerance& t) {
  json j = {{"threshold", number(t.threshold)},   {"max_fraction", number(t.max_fraction)},
            {"hard_max", number(t.hard_max)},     {"shift_radius", t.shift_radius},
            {"warn_fraction", number(t.warn_fraction)}};
  if (t.flip_mean) j["flip_mean"] = number(*t.flip_mean);
  if (t.flip_percentile) j["flip_percentile"] = {number(t.flip_percentile->first), number(t.flip_percentile->second)};
  return j;
}

json to_json(const CompareResults& r) {
  json j = {{"width", r.width},
            {"height", r.height},
            {"size_mismatch", r.size_mismatch},
            {"message", r.message},
            {"mean_abs", number(r.mean_abs)},
            {"rms", number(r.rms)},
            {"psnr", number(r.psnr)},
            {"max_error", number(r.max_error)},
            {"max_x", r.max_x},
            {"max_y", r.max_y},
            {"max_channel", r.max_channel},
            {"max_fail_error", number(r.max_fail_error)},
            {"count_over", r.count_over},
            {"count_fail", r.count_fail},
            {"fraction_failing", number(r.fraction_failing)}};
  if (r.flip_mean) j["flip_mean"] = number(*r.flip_mean);
  if (r.flip_p95) j["flip_p95"] = number(*r.flip_p95);
  if (r.flip_max) j["flip_max"] = number(*r.flip_max);
  if (r.flip_percentile) j["flip_percentile"] = {number(r.flip_percentile->first), number(r.flip_percentile->second)};
  return j;
}

namespace {

using report::to_json;  // the public overloads above, beside this one

json to_json(const std::vector<StageTime>& stages) {
  json a = json::array();
  for (const StageTime& s : stages) {
    a.push_back({{"stage", s.stage}, {"main_ms", number(s.main_ms)}, {"other_ms", number(s.other_ms)},
                 {"count", s.count}, {"hits", s.hits}});
  }
  return a;
}

json to_json(const CaseResult& c) {
  json j = {{"suite", c.suite},           {"name", c.name},
            {"status", to_string(c.status)}, {"message", c.message},
            {"tolerance", to_json(c.tolerance)}, {"parameters", c.parameters},
            {"images", c.images},         {"render_ms", number(c.render_ms)},
            {"compare_ms", number(c.compare_ms)}};
  if (c.prepare_ms != 0) j["prepare_ms"] = number(c.prepare_ms);
  if (c.metrics) j["metrics"] = to_json(*c.metrics);
  if (!c.suite_file.empty()) j["location"] = {{"file", c.suite_file}, {"line", c.line}};
  if (!c.baseline.empty()) j["baseline"] = {{"file", c.baseline}, {"renderer_key", c.baseline_key}};
  if (!c.tolerance_key.empty()) j["tolerance_key"] = c.tolerance_key;
  if (!c.adjustments.empty()) j["adjustments"] = c.adjustments;
  j["warnings"] = c.warnings;
  if (!c.profile.empty()) j["profile"] = to_json(c.profile);
  if (const CaseManifest* m = c.manifest ? &*c.manifest : nullptr) {
    j["manifest"] = {{"actual", m->actual},           {"actual_sha256", m->actual_sha256},
                     {"baseline", m->baseline},       {"renderer_key", m->renderer_key},
                     {"spec_hash", m->spec_hash},     {"suite_hash", m->suite_hash},
                     {"tool_version", m->tool_version}, {"reduced_samples", m->reduced_samples}};
  }
  if (!c.renderer_key.empty()) j["renderer_key"] = c.renderer_key;
  return j;
}

const char* type_name(const json& j) { return j.type_name(); }

// Reads one JSON object, naming `where` ("cases[3].metrics") in every error.
class Reader {
 public:
  Reader(const json& j, std::string where, const std::string& source)
      : j_(j), where_(std::move(where)), source_(source) {
    if (!j_.is_object()) fail("", "an object", j_);
  }

  bool has(const char* key) const { return j_.contains(key); }

  const json& field(const char* key) const {
    auto it = j_.find(key);
    if (it == j_.end()) throw Error(ExitCode::input, source_ + ": " + path(key) + ": missing");
    return *it;
  }

  double number(const char* key) const { return number_value(field(key), path(key)); }

  double number_value(const json& v, const std::string& at) const {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
      const std::string s = v.get<std::string>();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    }
    throw Error(ExitCode::input, source_ + ": " + at + ": expected a number (or \"inf\", \"-inf\", \"nan\"), got " +
                                     describe(v));
  }

  std::int64_t integer(const char* key) const {
    const json& v = field(key);
    if (!v.is_number_integer()) fail(key, "an integer", v);
    return v.get<std::int64_t>();
  }

  int small_integer(const char* key) const {
    const std::int64_t v = integer(key);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      throw Error(ExitCode::input, source_ + ": " + path(key) + ": " + std::to_string(v) + " is out of range");
    }
    return int(v);
  }

  std::size_t count(const char* key) const {
    const std::int64_t v = integer(key);
    if (v < 0) throw Error(ExitCode::input, source_ + ": " + path(key) + ": expected a count >= 0, got " + std::to_string(v));
    return std::size_t(v);
  }

  bool boolean(const char* key) const {
    const json& v = field(key);
    if (!v.is_boolean()) fail(key, "true or false", v);
    return v.get<bool>();
  }

  std::string string(const char* key) const {
    const json& v = field(key);
    if (!v.is_string()) fail(key, "a string", v);
    return v.get<std::string>();
  }

  std::string string_or(const char* key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
  }

  std::map<std::string, std::string> string_map(const char* key) const {
    std::map<std::string, std::string> out;
    if (!has(key)) return out;
    const json& v = field(key);
    if (!v.is_object()) fail(key, "an object of strings", v);
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!it.value().is_string()) {
        throw Error(ExitCode::input, source_ + ": " + path(key) + "." + it.key() + ": expected a string, got " +
                                         describe(it.value()));
      }
      out[it.key()] = it.value().get<std::string>();
    }
    return out;
  }

  // An array of strings; empty when the key is absent (files written before it existed).
  std::vector<std::string> string_list(const char* key) const {
    std::vector<std::string> out;
    if (!has(key)) return out;
    const json& v = field(key);
    if (!v.is_array()) fail(key, "an array of strings", v);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_string()) {
        throw Error(ExitCode::input, source_ + ": " + path(key) + "[" + std::to_string(i) + "]: expected a string, got " +
                                         describe(v[i]));
      }
      out.push_back(v[i].get<std::string>());
    }
    return out;
  }

  std::pair<double, double> number_pair(const char* key) const {
    const json& v = field(key);
    if (!v.is_array() || v.size() != 2) fail(key, "an array of two numbers", v);
    return {number_value(v[0], path(key) + "[0]"), number_value(v[1], path(key) + "[1]")};
  }

  Reader object(const char* key) const { return Reader(field(key), path(key), source_); }

  std::string path(const std::string& key) const {
    if (key.empty()) return where_.empty() ? "(top level)" : where_;
    return where_.empty() ? key : where_ + "." + key;
  }

  [[noreturn]] void fail(const std::string& key, const char* expected, const json& got) const {
    throw Error(ExitCode::input, source_ + ": " + path(key) + ": expected " + expected + ", got " + describe(got));
  }

 private:
  static std::string describe(const json& v) {
    std::string text = v.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return std::string(type_name(v)) + " " + text;
  }

  const json& j_;
  std::string where_;
  const std::string& source_;
};

Tolerance tolerance_from(const Reader& r) {
  Tolerance t;
  t.threshold = r.number("threshold");
  t.max_fraction = r.number("max_fraction");
  t.hard_max = r.number("hard_max");
  t.shift_radius = r.small_integer("shift_radius");
  t.warn_fraction = r.number("warn_fraction");
  if (r.has("flip_mean")) t.flip_mean = r.number("flip_mean");
  if (r.has("flip_percentile")) t.flip_percentile = r.number_pair("flip_percentile");
  return t;
}

CompareResults metrics_from(const Reader& r, int version) {
  CompareResults m;
  m.width = r.small_integer("width");
  m.height = r.small_integer("height");
  m.size_mismatch = r.boolean("size_mismatch");
  m.message = r.string_or("message", "");
  m.mean_abs = r.number("mean_abs");
  m.rms = r.number("rms");
  m.psnr = r.number("psnr");
  m.max_error = r.number("max_error");
  m.max_x = r.small_integer("max_x");
  m.max_y = r.small_integer("max_y");
  m.max_channel = r.small_integer("max_channel");
  m.max_fail_error = r.number("max_fail_error");
  m.count_over = r.count("count_over");
  m.count_fail = r.count("count_fail");
  m.fraction_failing = r.number(version >= 2 ? "fraction_failing" : "fraction_over");
  if (r.has("flip_mean")) m.flip_mean = r.number("flip_mean");
  if (r.has("flip_p95")) m.flip_p95 = r.number("flip_p95");
  if (r.has("flip_max")) m.flip_max = r.number("flip_max");
  if (r.has("flip_percentile")) m.flip_percentile = r.number_pair("flip_percentile");
  return m;
}

std::vector<StageTime> stages_from(const Reader& r, const char* key, const std::string& source) {
  std::vector<StageTime> out;
  const json& a = r.field(key);
  if (!a.is_array()) r.fail(key, "an array", a);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Reader s(a[i], r.path(key) + "[" + std::to_string(i) + "]", source);
    StageTime t;
    t.stage = s.string("stage");
    t.main_ms = s.number("main_ms");
    t.other_ms = s.number("other_ms");
    t.count = s.count("count");
    t.hits = s.count("hits");
    out.push_back(std::move(t));
  }
  return out;
}

CaseResult case_from(const Reader& r, const std::string& source, int version) {
  CaseResult c;
  c.suite = r.string("suite");
  c.name = r.string("name");
  const std::string status = r.string("status");
  try {
    c.status = parse_status(status);
  } catch (const Error&) {
    throw Error(ExitCode::input, source + ": " + r.path("status") + ": unknown status '" + status +
                                     "' (expected unchanged, pass, skip, warn, flaky, fail, missing-reference or error)");
  }
  c.message = r.string_or("message", "");
  if (r.has("tolerance")) c.tolerance = tolerance_from(r.object("tolerance"));
  if (r.has("metrics")) c.metrics = metrics_from(r.object("metrics"), version);
  c.parameters = r.string_map("parameters");
  c.images = r.string_map("images");
  c.warnings = r.string_list("warnings");
  if (r.has("baseline")) {
    const Reader b = r.object("baseline");
    c.baseline = b.string("file");
    c.baseline_key = b.string_or("renderer_key", "");
  }
  if (r.has("location")) {
    const Reader l = r.object("location");
    c.suite_file = l.string("file");
    c.line = l.small_integer("line");
  }
  c.tolerance_key = r.string_or("tolerance_key", "");
  if (r.has("adjustments")) c.adjustments = r.string_list("adjustments");
  c.render_ms = r.has("render_ms") ? r.number("render_ms") : 0.0;
  c.compare_ms = r.has("compare_ms") ? r.number("compare_ms") : 0.0;
  c.prepare_ms = r.has("prepare_ms") ? r.number("prepare_ms") : 0.0;
  if (r.has("profile")) c.profile = stages_from(r, "profile", source);
  if (r.has("manifest")) {
    const Reader m = r.object("manifest");
    CaseManifest cm;
    cm.actual = m.string("actual");
    cm.actual_sha256 = m.string("actual_sha256");
    cm.baseline = m.string("baseline");
    cm.renderer_key = m.string("renderer_key");
    cm.spec_hash = m.string("spec_hash");
    cm.suite_hash = m.string("suite_hash");
    cm.tool_version = m.string("tool_version");
    cm.reduced_samples = m.has("reduced_samples") && m.boolean("reduced_samples");
    c.manifest = std::move(cm);
  }
  c.renderer_key = r.string_or("renderer_key", "");
  return c;
}

}  // namespace

std::string results_to_json(const RunResults& results) {
  json counts = json::object();
  for (const auto& [status, n] : results.counts()) counts[to_string(status)] = n;
  json cases = json::array();
  for (const CaseResult& c : results.cases) cases.push_back(to_json(c));
  const json j = {{"format", kFormat},
                  {"version", kVersion},
                  {"suite", results.suite},
                  {"tool_version", results.tool_version},
                  {"renderer", results.renderer},
                  {"renderer_key", results.renderer_key},
                  {"started_at", results.started_at},
                  {"shard", results.shard},
                  {"summary", {{"worst", to_string(results.worst())}, {"counts", counts}}},
                  {"cases", cases}};
  json out = j;
  if (!results.suite_hash.empty()) out["suite_hash"] = results.suite_hash;
  if (!results.shard_plan.empty()) {
    out["sharding"] = {{"by", results.shard_by}, {"plan", results.shard_plan}, {"cases", results.shard_cases_total}};
  }
  if (results.profile) {
    out["profile"] = {{"wall_ms", number(results.profile->wall_ms)}, {"stages", to_json(results.profile->stages)}};
  }
  // Bytes that are not UTF-8 (a suite named after a folder whose name is
  // not) become U+FFFD: JSON holds text only, and a strict dump would throw.
  return out.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

RunResults results_from_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number no double holds (1e999999).
    throw Error(ExitCode::input, source + ": not valid JSON: " + e.what());
  }
  const Reader top(j, "", source);
  if (top.has("format") && top.string("format") != kFormat) {
    throw Error(ExitCode::input, source + ": format: expected \"" + std::string(kFormat) + "\", got \"" +
                                     top.string("format") + "\"");
  }
  const std::int64_t version = top.has("version") ? top.integer("version") : kVersion;
  if (version < kOldestVersion || version > kVersion) {
    throw Error(ExitCode::input, source + ": version: " + std::to_string(version) +
                                     " is not supported (this gooch reads versions " + std::to_string(kOldestVersion) +
                                     " to " + std::to_string(kVersion) + ")");
  }
  RunResults out;
  out.suite = top.string_or("suite", "");
  out.tool_version = top.string_or("tool_version", "");
  out.renderer = top.string_or("renderer", "");
  out.renderer_key = top.string_or("renderer_key", "");
  out.started_at = top.string_or("started_at", "");
  out.shard = top.string_or("shard", "1/1");
  out.suite_hash = top.string_or("suite_hash", "");
  if (top.has("sharding")) {
    const Reader sh = top.object("sharding");
    out.shard_by = sh.string("by");
    out.shard_plan = sh.string("plan");
    out.shard_cases_total = sh.small_integer("cases");
  }
  const json& cases = top.field("cases");
  if (!cases.is_array()) top.fail("cases", "an array", cases);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    out.cases.push_back(case_from(Reader(cases[i], "cases[" + std::to_string(i) + "]", source), source, int(version)));
  }
  if (top.has("profile")) {
    const Reader p = top.object("profile");
    RunProfile profile;
    profile.wall_ms = p.number("wall_ms");
    profile.stages = stages_from(p, "stages", source);
    out.profile = std::move(profile);
  }
  return out;
}

void write_results(const std::string& path, const RunResults& results) {
  const std::string text = results_to_json(results);
  write_text_atomically(path, text);
}

RunResults read_results(const std::string& path) {
  return results_from_json(read_input_file(path, kMaxResultsFileBytes, "results file"), path);
}

}  // namespace gooch::report
