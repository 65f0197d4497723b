#pragma once
// --profile as the reports show it: the snapshot of harness/core/profile.h
// turned into the records of results.h (results.json and index.html carry
// them), and the table the console prints at the end of a run.

#include <string>
#include <vector>

#include "harness/core/profile.h"
#include "harness/report/results.h"

namespace gooch::report {

// The run's stages (every stage that saw time, a scope or a hit).
RunProfile run_profile(const profile::Snapshot& snapshot);

// One case's stages (profile::CaseScope index), both threads.
std::vector<StageTime> case_profile(const profile::Snapshot& snapshot, int case_index);

// The console table: one row a stage with the main thread's and the other
// threads' time, the share of the wall time, counts and hits; the main
// thread's sum against the wall time (what is unaccounted); and the slowest
// cases with their largest stages.
std::string profile_table(const RunProfile& profile, const std::vector<CaseResult>& cases, std::size_t slowest = 8);

}  // namespace gooch::report
