#pragma once
// The records every command writes and every report reads: one CaseResult a
// case, one RunResults a run (or a shard of one). JSON is the file format
// (json_results.h); JUnit, HTML and the console are views of it.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/compare/image_compare.h"
#include "harness/core/status.h"

namespace gooch::report {

using compare::CompareResults;
using compare::Tolerance;

// The case status of a comparison's verdict (the case statuses beyond these
// three, such as missing-reference and error, are the runner's).
inline Status to_status(compare::Verdict v) {
  switch (v) {
    case compare::Verdict::pass: return Status::pass;
    case compare::Verdict::warn: return Status::warn;
    case compare::Verdict::fail: return Status::fail;
  }
  return Status::error;
}

// --profile (harness/core/profile.h): one stage's time, on the main thread
// (the critical path) and on the other threads (overlapping it).
struct StageTime {
  std::string stage;
  double main_ms = 0, other_ms = 0;
  std::uint64_t count = 0, hits = 0;  // scopes timed; cache hits
  bool operator==(const StageTime&) const = default;
};

struct RunProfile {
  double wall_ms = 0;              // the run, from the start of the command to the snapshot
  std::vector<StageTime> stages;   // in pipeline order; stages that saw no work are left out
  double main_ms() const {
    double sum = 0;
    for (const StageTime& s : stages) sum += s.main_ms;
    return sum;
  }
  bool operator==(const RunProfile&) const = default;
};

// What a check produced for a case a reviewer may accept as its new baseline
// (`gooch bless --from`, harness/accept/bless_from.h): written for the cases
// that warn, are flaky, fail or have no reference, whose actual image the run
// kept. Paths are relative: `actual` to the run's folder, `baseline` to the
// suite's folder (informative: bless --from derives the file it writes from
// the suite, never from here).
struct CaseManifest {
  std::string actual;          // the image as the baseline would hold it, e.g. "images/sphere.actual.png"
  std::string actual_sha256;   // SHA-256 of that file's bytes, lower-case hex
  std::string baseline;        // the file it would become for renderer_key, e.g. "refs/sphere@llvmpipe-256.png"
  std::string renderer_key;    // the key the image was rendered (or judged) under; "" when none is known
  std::string spec_hash;       // accept::spec_hash of the case as the run read it
  std::string suite_hash;      // accept::suite_hash of the suite as the run read it
  std::string tool_version;
  bool reduced_samples = false;  // rendered with fewer samples than written: a keyed baseline only
  bool operator==(const CaseManifest&) const = default;
};

struct CaseResult {
  std::string suite, name;
  // Where the case is defined: its suite file (relative to the directory
  // gooch ran in when it lies inside it, else absolute) and the line of its
  // [[case]] header; "" and 0 where not known (results of older files).
  std::string suite_file;
  int line = 0;
  Status status = Status::pass;
  std::string message;  // why it failed, or the error text
  std::optional<CompareResults> metrics;
  Tolerance tolerance;
  std::map<std::string, std::string> parameters;  // resolved case parameters, for display
  std::map<std::string, std::string> images;      // role -> path relative to the report dir:
                                                  // "reference", "actual", "diff", "mask", "flip"
  double render_ms = 0, compare_ms = 0;
  // Before the cases render: the case's mesh (the first case to use one
  // builds or reads it) and its programs. A shard pays it for its own cases,
  // so it counts in the recorded durations (durations.h).
  double prepare_ms = 0;
  // What the case was judged against: the baseline's file name (or the
  // ground truth), the renderer key it is kept for ("" for the default
  // reference; harness/runner/renderer_key.h), and the key of the
  // tolerance_for entry used ("" for the case's own tolerance).
  std::string baseline, baseline_key, tolerance_key;
  // What was changed to run the case on this renderer (the suite's
  // `unsupported = "reduce_samples"`: "samples 4 -> 1 ..."): never silent,
  // every report shows it.
  std::vector<std::string> adjustments;
  // What a user should know before trusting the result, whatever its status
  // (e.g. the mesh's faces are wound inward: models/mesh_sanity.h). Every
  // report shows them; they do not change the status.
  std::vector<std::string> warnings;
  std::vector<StageTime> profile;  // with --profile: this case's stages
  std::optional<CaseManifest> manifest;  // check: what may be accepted (above)
  // The renderer key of the shard that ran the case, in a report merged
  // from shards of different keys (report merge --allow-mixed-renderers);
  // "" otherwise, where the run's renderer_key is every case's.
  std::string renderer_key;

  std::string id() const { return suite + "/" + name; }
  // "references/paper/suite.toml:42", or "" where not known.
  std::string location() const {
    if (suite_file.empty()) return "";
    return line > 0 ? suite_file + ":" + std::to_string(line) : suite_file;
  }
  bool operator==(const CaseResult&) const = default;
};

// Which baseline a case was judged against, for people: "sphere@llvmpipe-128.png
// (renderer key llvmpipe-128)", "sphere.png (default)", with "; tolerance for
// softpipe" when a keyed tolerance was used; "" when none was (render, errors).
inline std::string baseline_text(const CaseResult& c) {
  if (c.baseline.empty()) return "";
  std::string text = c.baseline;
  if (!c.baseline_key.empty()) {
    text += " (renderer key " + c.baseline_key + ")";
  } else if (c.baseline.find("truth") == std::string::npos) {
    text += " (default)";
  }
  if (!c.tolerance_key.empty()) text += "; tolerance for " + c.tolerance_key;
  return text;
}

struct RunResults {
  std::string suite, tool_version, renderer, started_at;
  std::string renderer_key;   // harness/runner/renderer_key.h
  std::string shard = "1/1";  // "k/n": this file holds shard k of n
  // What `report merge` checks before it joins shards: the suite file's
  // hash (XXH3 of its bytes), and for a shard of a run cut in several
  // (harness/suite/shard_plan.h) how it was cut ("count" or "durations"),
  // the plan's digest and the number of cases of the whole run. The shard
  // fields are empty (0) in an unsharded run and in a merged one.
  std::string suite_hash;
  std::string shard_by, shard_plan;
  int shard_cases_total = 0;
  std::vector<CaseResult> cases;
  // With --profile: the run's stages, up to the moment the reports were
  // written (the console's table, printed after them, includes writing them).
  std::optional<RunProfile> profile;

  // The run's result is the worst case status (piglit's rule); pass when empty.
  Status worst() const {
    Status w = Status::pass;
    for (const CaseResult& c : cases) w = gooch::worst(w, c.status);
    return w;
  }
  // Cases per status; every status appears, with 0 where none.
  std::map<Status, int> counts() const {
    std::map<Status, int> n;
    for (int s = 0; s <= int(Status::error); ++s) n[Status(s)] = 0;
    for (const CaseResult& c : cases) ++n[c.status];
    return n;
  }
  bool operator==(const RunResults&) const = default;
};

}  // namespace gooch::report
