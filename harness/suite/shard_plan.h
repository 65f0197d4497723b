#pragma once
// Which cases a shard of a run covers (`--shard I/N`, `--shard auto`), the
// same on every shard: each shard computes the whole plan from the same
// inputs and keeps its share.
//
// Two ways to cut:
// - by count (no recorded times): cases sorted by name, every N-th one
//   (shard_cases in suite_file.h);
// - by durations (`--durations FILE`, times a previous run recorded): greedy
//   least-loaded, the longest case first, onto the shard with the least
//   time so far (pytest-split's least_duration; the LPT rule, within 4/3 of
//   the best cut). Cases with no recorded time are spread evenly: each goes
//   to the shard holding the fewest of them, the least loaded among those,
//   counted at the mean recorded time. Ties go to the lower shard and the
//   name decides the order among equal times, so the plan is a function of
//   its inputs alone.
//
// The plan's digest (XXH3 over the method and every case's shard) goes into
// each shard's results.json; `report merge` refuses shards whose digests
// differ (cut from different durations files or case selections), which
// could otherwise lose or double cases.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "harness/suite/case_spec.h"

namespace gooch::suite {

struct ShardSpec {
  int index = 1, count = 1;  // 1-based: shard `index` of `count`
  bool operator==(const ShardSpec&) const = default;
};

// The environment as `--shard auto` reads it: a variable's value, or null
// when it is not set (std::getenv). An empty value counts as not set.
using Environment = std::function<const char*(const char*)>;

// `--shard auto`: the shard from the CI's own parallelism:
// - GOOCH_SHARD=I/N (1-based; for a GitHub Actions matrix, which sets nothing itself);
// - GitLab's CI_NODE_INDEX / CI_NODE_TOTAL (1-based; `parallel: N`; CI_NODE_TOTAL=1
//   alone is a job without `parallel`, shard 1/1);
// - CircleCI's CIRCLE_NODE_INDEX / CIRCLE_NODE_TOTAL (0-based);
// - Buildkite's BUILDKITE_PARALLEL_JOB / BUILDKITE_PARALLEL_JOB_COUNT (0-based).
// Several may be set when they agree. None set, half a pair, a value that
// is not a whole number or out of range, or two that disagree throw
// gooch::Error(ExitCode::usage) naming the variables and their values.
// `source` (optional) receives where the shard came from, for the console:
// "CI_NODE_INDEX=2, CI_NODE_TOTAL=4 (GitLab)".
ShardSpec shard_from_environment(const Environment& env, std::string* source = nullptr);

struct ShardPlan {
  std::string method;          // "count" or "durations"
  std::vector<int> shard_of;   // per case, in the order given: 1..count
  std::vector<double> load_ms; // per shard: the recorded time it was given (durations; mean time for the others)
  int recorded = 0;            // cases with a recorded time
  std::string digest;          // 16 hex digits
};

// The plan for `count` shards of `cases`. `durations`: recorded
// milliseconds by case name; null cuts by count. A count below 1 throws
// ExitCode::usage.
ShardPlan plan_shards(const std::vector<const CaseSpec*>& cases, int count,
                      const std::map<std::string, double>* durations);

// The cases of shard `index` of `plan`, in the order given.
std::vector<const CaseSpec*> cases_of_shard(const std::vector<const CaseSpec*>& cases, const ShardPlan& plan,
                                            int index);

}  // namespace gooch::suite
