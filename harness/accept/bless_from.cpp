#include "harness/accept/bless_from.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "harness/accept/manifest.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/core/renderer_key.h"
#include "harness/image_io/image_io.h"
#include "harness/report/json_results.h"

namespace gooch::accept {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& case_name, const std::string& why) {
  throw Error(ExitCode::input, "bless --from: case '" + case_name + "': " + why + "; nothing was written");
}

bool selected_by_glob(const std::string& globs, const std::string& name) {
  if (globs.empty()) return true;
  std::size_t start = 0;
  while (start <= globs.size()) {
    const std::size_t comma = std::min(globs.find(',', start), globs.size());
    if (suite::glob_match(globs.substr(start, comma - start), name)) return true;
    start = comma + 1;
  }
  return false;
}

// The run's image of a case: a path relative to the run's folder that
// stays inside it once resolved, a regular file of bounded size.
std::string read_run_image(const RunManifest& run, const std::string& case_name, const std::string& relative) {
  const fs::path rel(relative);
  if (relative.empty() || rel.is_absolute() || rel.has_root_name()) {
    refuse(case_name, "the manifest's image path '" + relative + "' is not relative to the run's folder");
  }
  for (const fs::path& part : rel) {
    if (part == "..") refuse(case_name, "the manifest's image path '" + relative + "' climbs out of the run's folder");
  }
  const fs::path path = run.dir / rel;
  if (!resolves_inside(path, run.dir)) {
    refuse(case_name, "the manifest's image " + path.string() + " resolves outside the run's folder " + run.dir.string());
  }
  try {
    return read_input_file(path, kMaxImageFileBytes, "run image");
  } catch (const Error& e) {
    refuse(case_name, e.what());
  }
}

std::optional<std::string> read_if_exists(const fs::path& path) {
  if (!input_exists(path)) return std::nullopt;
  return read_input_file(path, kMaxImageFileBytes, "baseline");
}

}  // namespace

RunManifest read_run(const fs::path& run) {
  RunManifest m;
  std::error_code ec;
  const fs::path given = fs::absolute(run);
  m.results_file = fs::is_directory(given, ec) ? given / "results.json" : given;
  m.dir = fs::weakly_canonical(m.results_file.parent_path(), ec);
  if (ec) throw Error(ExitCode::input, run.string() + ": cannot resolve the run's folder: " + ec.message());
  if (!input_exists(m.results_file)) {
    throw Error(ExitCode::input, m.results_file.string() + ": no results.json (give a check's --out folder or its results.json)");
  }
  m.results = report::read_results(m.results_file.string());
  return m;
}

std::vector<Acceptance> plan_acceptance(const suite::Suite& suite, const RunManifest& run,
                                        const BlessFromOptions& options) {
  if (options.for_renderer && options.write_default) {
    throw Error(ExitCode::usage, "bless --from: --for-renderer and --default name different baselines; give one");
  }
  if (options.for_renderer) {
    if (const std::string why = key_problem(*options.for_renderer); !why.empty()) {
      throw Error(ExitCode::usage, "--for-renderer " + *options.for_renderer + ": " + why);
    }
  }
  const bool filtered = !options.case_glob.empty() || !options.statuses.empty() || !options.only_cases.empty();
  for (const std::string& name : options.only_cases) {
    const bool listed = std::any_of(run.results.cases.begin(), run.results.cases.end(), [&](const report::CaseResult& c) {
      return c.name == name && c.manifest.has_value();
    });
    if (!listed) {
      throw Error(ExitCode::input, "bless --from: case '" + name + "' is not in the run's manifest (" +
                                       run.results_file.string() + "); nothing was written");
    }
  }
  const std::string current_suite_hash = suite_hash(suite);
  std::vector<Acceptance> plan;
  std::vector<std::string> listed;
  for (const report::CaseResult& c : run.results.cases) {
    if (!c.manifest) continue;
    listed.push_back(c.name);
    if (!selected_by_glob(options.case_glob, c.name)) continue;
    if (!options.only_cases.empty() &&
        std::find(options.only_cases.begin(), options.only_cases.end(), c.name) == options.only_cases.end()) {
      continue;
    }
    if (!options.statuses.empty() &&
        std::find(options.statuses.begin(), options.statuses.end(), c.status) == options.statuses.end()) {
      continue;
    }
    const report::CaseManifest& m = *c.manifest;
    const suite::CaseSpec* spec = suite.find(c.name);
    if (!spec || (!c.suite.empty() && c.suite != suite.name)) {
      refuse(c.id(), "not a case of the suite " + suite.name + " (" + suite.file.string() + ")");
    }
    if (m.suite_hash != current_suite_hash) {
      refuse(c.name, "the suite changed since the run (its cases were added, removed or renamed, or it is another "
                     "suite): check again and accept from that run");
    }
    if (m.spec_hash != spec_hash(*spec, suite.dir) && !options.force) {
      refuse(c.name, "its spec changed since the run (the image may not be what it renders now): check again, or "
                     "--force to accept the run's image anyway");
    }
    if (!m.renderer_key.empty()) {
      if (const std::string why = key_problem(m.renderer_key); !why.empty()) {
        refuse(c.name, "the manifest's renderer key '" + m.renderer_key + "' is not a key: " + why);
      }
    }
    Acceptance a;
    a.case_name = c.name;
    a.status = c.status;
    if (options.write_default) {
      if (m.reduced_samples) {
        refuse(c.name, "the run rendered it with fewer samples than the suite asks; only a keyed baseline may hold it");
      }
      a.key = "";
    } else if (options.for_renderer) {
      a.key = *options.for_renderer;
      if (!m.renderer_key.empty() && !key_match(a.key, m.renderer_key)) {
        refuse(c.name, "--for-renderer " + a.key + " is not the run's renderer key " + m.renderer_key +
                           " or its first fields");
      }
    } else {
      if (m.renderer_key.empty()) {
        refuse(c.name, "the run has no renderer key (check --images without --renderer-key): name one with "
                       "--for-renderer KEY, or write the default reference with --default");
      }
      a.key = m.renderer_key;
    }
    a.target = a.key.empty() ? spec->reference : keyed_reference(spec->reference, a.key);
    a.provenance_path = fs::path(a.target).replace_extension(".provenance.json");
    if (!resolves_inside(a.target, suite.dir) || !resolves_inside(a.provenance_path, suite.dir)) {
      refuse(c.name, a.target.string() + " resolves outside the suite's folder " + suite.dir.string());
    }
    if (fs::path(m.actual).extension() != spec->reference.extension()) {
      refuse(c.name, "the run's image " + m.actual + " is not in the reference's format (" +
                         spec->reference.extension().string() + ")");
    }
    a.image_bytes = read_run_image(run, c.name, m.actual);
    if (sha256_hex(a.image_bytes) != m.actual_sha256) {
      refuse(c.name, "the image " + m.actual + " is not the one the run produced (its SHA-256 differs from the manifest's)");
    }
    ImageFileInfo info;
    try {
      info = decode_image_info((run.dir / m.actual).string(), a.image_bytes);
    } catch (const Error& e) {
      refuse(c.name, e.what());
    }
    if (info.width != spec->width || info.height != spec->height) {
      refuse(c.name, "the run's image is " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                         ", the case is " + std::to_string(spec->width) + "x" + std::to_string(spec->height));
    }
    nlohmann::json prov = {
        {"case", spec->name},
        {"reference", a.target.filename().string()},
        {"tool_version", GOOCH_VERSION},
        {"date", utc_timestamp()},
        {"renderer_key", m.renderer_key},
        {"gl_renderer", run.results.renderer},
        {"accepted_from",
         {{"run", run.results_file.string()},
          {"started_at", run.results.started_at},
          {"status", to_string(c.status)},
          {"renderer_key", m.renderer_key},
          {"tool_version", m.tool_version},
          {"image", m.actual},
          {"image_sha256", m.actual_sha256},
          {"spec_changed_since", m.spec_hash != spec_hash(*spec, suite.dir)}}},
        {"parameters", spec->describe()}};
    if (!a.key.empty()) prov["for_renderer_key"] = a.key;
    a.provenance = prov.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    plan.push_back(std::move(a));
  }
  if (plan.empty() && filtered) {
    std::string names;
    for (const std::string& n : listed) names += (names.empty() ? "" : ", ") + n;
    throw Error(ExitCode::input, "bless --from " + run.results_file.string() + ": no case of the manifest matches " +
                                     (options.case_glob.empty() ? "" : "--case " + options.case_glob + " ") +
                                     (options.statuses.empty() ? "" : "--status") +
                                     " (the manifest lists: " + (names.empty() ? "none" : names) + ")");
  }
  return plan;
}

std::vector<Accepted> accept(const suite::Suite& suite, const std::vector<Acceptance>& plan) {
  std::vector<Accepted> done;
  for (const Acceptance& a : plan) {
    Accepted r{a.case_name, a.target, a.key, {}};
    r.previous.push_back({a.target, read_if_exists(a.target)});
    r.previous.push_back({a.provenance_path, read_if_exists(a.provenance_path)});
    // Checked again right before the writes: a symbolic link swapped in
    // since the plan was made cannot lead them out of the suite's folder.
    require_inside(a.target, suite.dir, "bless --from");
    require_inside(a.provenance_path, suite.dir, "bless --from");
    std::error_code ec;
    fs::create_directories(a.target.parent_path(), ec);
    if (ec) throw Error(ExitCode::output, a.target.parent_path().string() + ": cannot create directory: " + ec.message());
    write_file_atomically(a.target, a.image_bytes);
    write_text_atomically(a.provenance_path, a.provenance);
    done.push_back(std::move(r));
  }
  return done;
}

void undo(const suite::Suite& suite, const Accepted& accepted) {
  for (const Previous& p : accepted.previous) {
    require_inside(p.path, suite.dir, "review's undo");
    if (p.bytes) {
      write_file_atomically(p.path, *p.bytes);
    } else {
      std::error_code ec;
      fs::remove(p.path, ec);
      if (ec) throw Error(ExitCode::output, p.path.string() + ": cannot remove: " + ec.message());
    }
  }
}

std::string accepted_line(const Accepted& a, const suite::Suite& suite) {
  const std::string where = a.target.lexically_relative(suite.dir).generic_string();
  return "accepted " + a.case_name + " -> " + where +
         (a.key.empty() ? " (default)" : " (renderer key " + a.key + ")") +
         (a.previous.front().bytes ? "" : " new");
}

}  // namespace gooch::accept
