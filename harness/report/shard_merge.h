#pragma once
// `gooch report merge`: the results of a run's shards into one report,
// strictly. It refuses (gooch::Error(ExitCode::input), naming the files and
// what differs):
// - a shard missing, or given twice, of the count the shards name ("k/n");
// - shards of different counts, of different plans (cut from different
//   durations files or --case selections: harness/suite/shard_plan.h), of
//   different suite hashes (the suite file changed) or tool versions;
// - a case in two shards, or fewer cases than the plan holds;
// - shards of different renderer keys, unless allow_mixed_renderers: then
//   every case keeps its shard's key (CaseResult::renderer_key), the cases
//   are grouped by key, and the run's key is the keys joined with "+".
//
// The merge of a run's shards equals the unsharded run's results less the
// times (render_ms, compare_ms, started_at, profile): the cases sorted by
// (suite, name), shard "1/1", no shard plan (tested).

#include <string>
#include <vector>

#include "harness/report/results.h"

namespace gooch::report {

struct ShardInput {
  std::string source;  // the file, for messages
  RunResults results;
};

struct MergeOptions {
  bool allow_mixed_renderers = false;
};

RunResults merge_shards(const std::vector<ShardInput>& shards, const MergeOptions& options = {});

// Whether the cases are grouped by renderer key (a mixed merge).
bool mixed_renderers(const RunResults& results);

}  // namespace gooch::report
