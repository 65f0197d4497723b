#pragma once
// `gooch bless SUITE --from RUN`: a check's own images accepted as baselines
// without rendering, from its output folder or its results.json (a CI
// artifact); `gooch review` (harness/review/) calls the same functions.
//
// The manifest (manifest.h) is hostile input: it names cases and images but
// never where anything is written. For each selected case:
//   - the case must be in the suite, the suite's hash must be the run's, and
//     the case's spec hash too (force: not this one);
//   - its image must lie inside the run's folder (symbolic links followed),
//     be a regular file whose SHA-256 is the manifest's, of the reference's
//     format and the case's size;
//   - the file written is derived from the suite: the case's reference keyed
//     for the run's renderer key (or --for-renderer KEY; the default
//     reference only with --default), inside the suite's folder.
// Every selected case is checked before anything is written: one refusal
// (gooch::Error(ExitCode::input), naming the case and why) writes nothing.
// Each baseline and its provenance are written atomically (files.h); the
// provenance says it was accepted from that run, the run's time and key.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/core/status.h"
#include "harness/report/results.h"
#include "harness/suite/suite_file.h"

namespace gooch::accept {

struct BlessFromOptions {
  std::string case_glob;                    // comma-separated globs; empty: every case of the manifest
  // Exact case names (gooch review's buttons); each must be a case of the
  // manifest, or nothing is accepted. Empty: no such restriction.
  std::vector<std::string> only_cases;
  std::vector<Status> statuses;             // only these statuses; empty: all
  std::optional<std::string> for_renderer;  // write the baseline kept for this key (a prefix of the run's)
  bool write_default = false;               // write the default reference instead of a keyed one
  bool force = false;                       // accept a case whose spec changed since the run
};

// A run's results, read from RUN (a folder holding results.json, or the file).
struct RunManifest {
  std::filesystem::path dir;           // the run's folder, absolute: images are read only inside it
  std::filesystem::path results_file;  // absolute
  report::RunResults results;
};
RunManifest read_run(const std::filesystem::path& run);

// One case checked and ready to write.
struct Acceptance {
  std::string case_name;
  Status status = Status::fail;           // the run's verdict
  std::string image_bytes;                // the run's image, its hash checked
  std::filesystem::path target;           // the baseline written, inside the suite
  std::filesystem::path provenance_path;  // beside it
  std::string key;                        // the key target is kept for; "" the default
  std::string provenance;                 // the provenance file's text
};

// What a file held before an acceptance wrote it (nullopt: it did not exist).
struct Previous {
  std::filesystem::path path;
  std::optional<std::string> bytes;
};
struct Accepted {
  std::string case_name;
  std::filesystem::path target;
  std::string key;
  std::vector<Previous> previous;  // the baseline's and the provenance's
};

// The cases of the manifest that `options` select, each checked; throws on
// the first refusal. Returns nothing when the manifest lists no case to
// accept and no filter was given; a filter that selects nothing is an error.
std::vector<Acceptance> plan_acceptance(const suite::Suite& suite, const RunManifest& run,
                                        const BlessFromOptions& options);

// Writes each planned baseline and its provenance; returns what each file
// held before (for undo).
std::vector<Accepted> accept(const suite::Suite& suite, const std::vector<Acceptance>& plan);

// Puts back what an acceptance replaced (or removes the files it created),
// atomically, inside the suite only.
void undo(const suite::Suite& suite, const Accepted& accepted);

// The line bless --from prints for an accepted case.
std::string accepted_line(const Accepted& a, const suite::Suite& suite);

}  // namespace gooch::accept
