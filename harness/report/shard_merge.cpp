#include "harness/report/shard_merge.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <tuple>

#include "harness/core/error.h"

namespace gooch::report {
namespace {

[[noreturn]] void refuse(const std::string& why) { throw Error(ExitCode::input, "report merge: " + why); }

struct Position {
  int index = 0, count = 0;
};

Position position_of(const ShardInput& s) {
  const std::string& text = s.results.shard;
  const auto slash = text.find('/');
  Position p;
  const auto parse = [](const std::string& t, int& v) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size() && !t.empty();
  };
  if (slash == std::string::npos || !parse(text.substr(0, slash), p.index) || !parse(text.substr(slash + 1), p.count) ||
      p.index < 1 || p.count < 1 || p.index > p.count) {
    refuse(s.source + ": shard: expected \"k/n\" with 1 <= k <= n, got \"" + text + "\"");
  }
  return p;
}

std::string shown(const std::string& value) { return value.empty() ? "(none)" : value; }

// Every shard's `field` equal to the first's, or the refusal naming both.
void require_equal(const std::vector<ShardInput>& shards, std::string RunResults::*field, const std::string& what,
                   const std::string& why) {
  for (const ShardInput& s : shards) {
    if (s.results.*field != shards.front().results.*field) {
      refuse(what + " differs: " + shards.front().source + " has " + shown(shards.front().results.*field) + ", " +
             s.source + " has " + shown(s.results.*field) + " (" + why + ")");
    }
  }
}

}  // namespace

bool mixed_renderers(const RunResults& results) {
  return std::any_of(results.cases.begin(), results.cases.end(),
                     [](const CaseResult& c) { return !c.renderer_key.empty(); });
}

RunResults merge_shards(const std::vector<ShardInput>& shards, const MergeOptions& options) {
  if (shards.empty()) refuse("no results given");
  // The shards fit together: one count, each index once, nothing missing.
  std::map<int, const ShardInput*> by_index;
  const Position first = position_of(shards.front());
  for (const ShardInput& s : shards) {
    const Position p = position_of(s);
    if (p.count != first.count) {
      refuse(shards.front().source + " is shard " + shards.front().results.shard + " but " + s.source + " is shard " +
             s.results.shard + ": shards of runs cut in different numbers");
    }
    if (const auto [it, fresh] = by_index.emplace(p.index, &s); !fresh) {
      refuse("shard " + s.results.shard + " is given twice: " + it->second->source + " and " + s.source);
    }
  }
  for (int k = 1; k <= first.count; ++k) {
    if (by_index.count(k)) continue;
    std::string given;
    for (const auto& [index, s] : by_index) given += (given.empty() ? "" : ", ") + s->results.shard + " " + s->source;
    refuse("shard " + std::to_string(k) + "/" + std::to_string(first.count) + " is missing (given: " + given + ")");
  }
  require_equal(shards, &RunResults::suite_hash, "the suite hash",
                "the suite file changed between the shards' runs");
  require_equal(shards, &RunResults::tool_version, "the tool version", "shards run by different gooch versions");
  require_equal(shards, &RunResults::shard_by, "how the shards were cut",
                "one cut by count, another by recorded durations");
  require_equal(shards, &RunResults::shard_plan, "the shard plan",
                "the shards were cut from different --durations files or --case selections, so cases could be "
                "missing or run twice");
  bool mixed = false;
  for (const ShardInput& s : shards) mixed = mixed || s.results.renderer_key != shards.front().results.renderer_key;
  if (mixed && !options.allow_mixed_renderers) {
    std::string keys;
    for (const ShardInput& s : shards) keys += (keys.empty() ? "" : ", ") + s.source + " " + shown(s.results.renderer_key);
    refuse("the renderer keys differ (" + keys +
           "): each shard would be judged by other baselines; --allow-mixed-renderers merges them grouped by key");
  }

  RunResults out;
  const auto join = [&](std::string RunResults::*field) {
    std::vector<std::string> seen;
    for (const auto& [index, s] : by_index) {
      const std::string& v = s->results.*field;
      if (!v.empty() && std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
    }
    std::string text;
    for (const std::string& v : seen) text += (text.empty() ? "" : "+") + v;
    return text;
  };
  out.suite = join(&RunResults::suite);
  out.tool_version = shards.front().results.tool_version;
  out.renderer = join(&RunResults::renderer);
  out.renderer_key = join(&RunResults::renderer_key);
  out.suite_hash = shards.front().results.suite_hash;
  out.shard = "1/1";
  for (const auto& [index, s] : by_index) {
    const RunResults& r = s->results;
    if (!r.started_at.empty() && (out.started_at.empty() || r.started_at < out.started_at)) out.started_at = r.started_at;
    for (CaseResult c : r.cases) {
      if (mixed) c.renderer_key = r.renderer_key;
      out.cases.push_back(std::move(c));
    }
  }
  // The suite's own order (its [[case]] lines), which is the unsharded
  // run's; by name where lines are not known.
  std::stable_sort(out.cases.begin(), out.cases.end(), [](const CaseResult& a, const CaseResult& b) {
    return std::tie(a.renderer_key, a.suite, a.suite_file, a.line, a.name) <
           std::tie(b.renderer_key, b.suite, b.suite_file, b.line, b.name);
  });
  std::map<std::string, const CaseResult*> seen;
  for (const CaseResult& c : out.cases) {
    if (const auto [it, fresh] = seen.emplace(c.id(), &c); !fresh) {
      std::string where;
      for (const auto& [index, s] : by_index) {
        for (const CaseResult& d : s->results.cases) {
          if (d.id() == c.id()) where += (where.empty() ? "" : " and ") + s->source;
        }
      }
      refuse("case '" + c.id() + "' appears in more than one shard (" + where + ")");
    }
  }
  const int total = shards.front().results.shard_cases_total;
  if (total > 0 && int(out.cases.size()) != total) {
    refuse("the shards hold " + std::to_string(out.cases.size()) + " cases, their plan " + std::to_string(total) +
           " (a shard's results are incomplete)");
  }
  return out;
}

}  // namespace gooch::report
