#include "harness/suite/shard_plan.h"

#include <xxhash.h>

#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <numeric>
#include <optional>

#include "harness/core/error.h"

namespace gooch::suite {
namespace {

std::optional<long long> whole_number(const std::string& text) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || text.empty()) return std::nullopt;
  return v;
}

std::string value_of(const Environment& env, const char* name) {
  const char* v = env(name);
  return v ? std::string(v) : std::string();
}

struct Found {
  ShardSpec shard;
  std::string source;  // "CI_NODE_INDEX=2, CI_NODE_TOTAL=4 (GitLab)"
};

// One CI system's pair of variables; nullopt when neither is set.
std::optional<Found> from_pair(const Environment& env, const char* system, const char* index_var,
                               const char* total_var, int base) {
  const std::string index = value_of(env, index_var), total = value_of(env, total_var);
  if (index.empty() && total.empty()) return std::nullopt;
  const std::string shown = std::string(index_var) + "=" + (index.empty() ? "(not set)" : index) + ", " +
                            total_var + "=" + (total.empty() ? "(not set)" : total) + " (" + system + ")";
  const auto fail = [&](const std::string& why) -> Found {
    throw Error(ExitCode::usage, "--shard auto: " + shown + ": " + why);
  };
  const std::optional<long long> n = whole_number(total);
  if (index.empty()) {
    // GitLab sets CI_NODE_TOTAL=1 on every job and CI_NODE_INDEX only with `parallel`.
    if (n == 1) return Found{{1, 1}, shown};
    return fail(std::string(index_var) + " is not set (" + system + " sets both for a parallel job)");
  }
  if (total.empty()) return fail(std::string(total_var) + " is not set (" + system + " sets both for a parallel job)");
  const std::optional<long long> i = whole_number(index);
  if (!n || *n < 1 || *n > 1000000) fail(std::string(total_var) + ": expected a whole number of jobs >= 1");
  if (!i) fail(std::string(index_var) + ": expected a whole number");
  if (*i < base || *i > *n - 1 + base) {
    fail(std::string(index_var) + " out of range: " + system + " counts from " + std::to_string(base) +
         ", so expected " + std::to_string(base) + ".." + std::to_string(*n - 1 + base));
  }
  return Found{{int(*i - base + 1), int(*n)}, shown};
}

std::string digest_of(const std::string& text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, static_cast<std::uint64_t>(XXH3_64bits(text.data(), text.size())));
  return hex;
}

}  // namespace

ShardSpec shard_from_environment(const Environment& env, std::string* source) {
  std::vector<Found> found;
  if (const std::string g = value_of(env, "GOOCH_SHARD"); !g.empty()) {
    const auto slash = g.find('/');
    const std::optional<long long> i = slash == std::string::npos ? std::nullopt : whole_number(g.substr(0, slash));
    const std::optional<long long> n = slash == std::string::npos ? std::nullopt : whole_number(g.substr(slash + 1));
    if (!i || !n || *i < 1 || *n < 1 || *i > *n || *n > 1000000) {
      throw Error(ExitCode::usage, "--shard auto: GOOCH_SHARD=" + g +
                                       ": expected I/N, whole numbers with 1 <= I <= N (e.g. 2/4)");
    }
    found.push_back({{int(*i), int(*n)}, "GOOCH_SHARD=" + g});
  }
  for (const auto& f : {from_pair(env, "GitLab", "CI_NODE_INDEX", "CI_NODE_TOTAL", 1),
                        from_pair(env, "CircleCI", "CIRCLE_NODE_INDEX", "CIRCLE_NODE_TOTAL", 0),
                        from_pair(env, "Buildkite", "BUILDKITE_PARALLEL_JOB", "BUILDKITE_PARALLEL_JOB_COUNT", 0)}) {
    if (f) found.push_back(*f);
  }
  if (found.empty()) {
    throw Error(ExitCode::usage,
                "--shard auto: no shard in the environment: none of GOOCH_SHARD (I/N, e.g. from a GitHub Actions "
                "matrix), CI_NODE_INDEX/CI_NODE_TOTAL (GitLab parallel), CIRCLE_NODE_INDEX/CIRCLE_NODE_TOTAL "
                "(CircleCI parallelism), BUILDKITE_PARALLEL_JOB/BUILDKITE_PARALLEL_JOB_COUNT (Buildkite "
                "parallelism) is set");
  }
  for (const Found& f : found) {
    if (f.shard != found.front().shard) {
      std::string all;
      for (const Found& g : found) {
        all += (all.empty() ? "" : "; ") + g.source + " says " + std::to_string(g.shard.index) + "/" +
               std::to_string(g.shard.count);
      }
      throw Error(ExitCode::usage, "--shard auto: the environment disagrees: " + all);
    }
  }
  if (source) {
    *source = "";
    for (const Found& f : found) *source += (source->empty() ? "" : "; ") + f.source;
  }
  return found.front().shard;
}

ShardPlan plan_shards(const std::vector<const CaseSpec*>& cases, int count,
                      const std::map<std::string, double>* durations) {
  if (count < 1) throw Error(ExitCode::usage, "--shard: expected N >= 1 shards, got " + std::to_string(count));
  ShardPlan plan;
  plan.shard_of.assign(cases.size(), 1);
  plan.load_ms.assign(std::size_t(count), 0.0);
  std::vector<std::size_t> order(cases.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const auto by_name = [&](std::size_t a, std::size_t b) { return cases[a]->name < cases[b]->name; };
  if (!durations) {
    // shard_cases' rule: sorted by name, every count-th.
    plan.method = "count";
    std::stable_sort(order.begin(), order.end(), by_name);
    for (std::size_t p = 0; p < order.size(); ++p) plan.shard_of[order[p]] = int(p % std::size_t(count)) + 1;
  } else {
    plan.method = "durations";
    // Whole microseconds: the same sums, and so the same choices, on every machine.
    std::vector<long long> cost(cases.size(), -1);
    long long recorded_sum = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const auto it = durations->find(cases[i]->name);
      if (it == durations->end() || !(it->second >= 0) || it->second > 1e12) continue;
      cost[i] = static_cast<long long>(it->second * 1000.0 + 0.5);
      recorded_sum += cost[i];
      ++plan.recorded;
    }
    const long long mean = plan.recorded > 0 ? std::max(recorded_sum / plan.recorded, 1LL) : 1;
    std::vector<std::size_t> known, unknown;
    for (std::size_t i : order) (cost[i] >= 0 ? known : unknown).push_back(i);
    std::stable_sort(known.begin(), known.end(), [&](std::size_t a, std::size_t b) {
      return cost[a] != cost[b] ? cost[a] > cost[b] : cases[a]->name < cases[b]->name;
    });
    std::stable_sort(unknown.begin(), unknown.end(), by_name);
    std::vector<long long> load(std::size_t(count), 0);
    std::vector<int> unknown_count(std::size_t(count), 0);
    for (std::size_t i : known) {
      const std::size_t s = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());
      load[s] += cost[i];
      plan.shard_of[i] = int(s) + 1;
    }
    for (std::size_t i : unknown) {
      std::size_t best = 0;
      for (std::size_t s = 1; s < load.size(); ++s) {
        if (unknown_count[s] < unknown_count[best] ||
            (unknown_count[s] == unknown_count[best] && load[s] < load[best])) {
          best = s;
        }
      }
      load[best] += mean;
      ++unknown_count[best];
      plan.shard_of[i] = int(best) + 1;
    }
    for (std::size_t s = 0; s < load.size(); ++s) plan.load_ms[s] = double(load[s]) / 1000.0;
  }
  std::stable_sort(order.begin(), order.end(), by_name);
  std::string text = plan.method + " " + std::to_string(count) + "\n";
  for (std::size_t i : order) text += cases[i]->name + "\t" + std::to_string(plan.shard_of[i]) + "\n";
  plan.digest = digest_of(text);
  return plan;
}

std::vector<const CaseSpec*> cases_of_shard(const std::vector<const CaseSpec*>& cases, const ShardPlan& plan,
                                            int index) {
  std::vector<const CaseSpec*> out;
  for (std::size_t i = 0; i < cases.size() && i < plan.shard_of.size(); ++i) {
    if (plan.shard_of[i] == index) out.push_back(cases[i]);
  }
  return out;
}

}  // namespace gooch::suite
