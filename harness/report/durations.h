#pragma once
// Recorded case times, for cutting shards by duration (`check --durations
// FILE`, harness/suite/shard_plan.h). FILE is either a results.json of an
// earlier run (a shard's or a merged one) or the smaller file that
// `--write-durations FILE` writes:
//   {"format": "gooch-durations", "version": 1,
//    "cases": {"paper/sphere-gooch": 12.5, ...}}   (milliseconds by suite/name)
// A case's time is its prepare_ms + render_ms + compare_ms; cases that were not run
// (unchanged under --incremental) have none.

#include <map>
#include <string>

#include "harness/report/results.h"

namespace gooch::report {

using Durations = std::map<std::string, double>;  // case id (suite/name) -> ms

// The recorded times of `results`' cases.
Durations durations_of(const RunResults& results);

// Reads either kind of file; malformed input throws gooch::Error(ExitCode::input)
// naming the file and the field.
Durations read_durations(const std::string& path);
void write_durations(const std::string& path, const Durations& durations);  // ExitCode::output on failure

// The times of one suite's cases, by case name.
std::map<std::string, double> suite_durations(const Durations& durations, const std::string& suite);

}  // namespace gooch::report
