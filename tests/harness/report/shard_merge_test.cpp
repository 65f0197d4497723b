// Tests of harness/report/shard_merge: what a merge refuses, naming which,
// and what it makes of shards that fit together.
#include "harness/report/shard_merge.h"

#include <gtest/gtest.h>

#include "harness/core/error.h"
#include "harness/report/json_results.h"
#include "tests/harness/report/sample_results.h"

namespace gooch::report {
namespace {

using testing::sample_case;

// Shard k of n of one run: same suite hash, tool, key and plan.
ShardInput shard(int k, int n, std::vector<CaseResult> cases) {
  ShardInput s;
  s.source = "shard" + std::to_string(k) + "/results.json";
  RunResults& r = s.results;
  r.suite = "paper";
  r.tool_version = "0.1.0";
  r.renderer = "llvmpipe";
  r.renderer_key = "llvmpipe-256-avx512-mesa22.3.6";
  r.started_at = "2026-01-02T03:0" + std::to_string(k) + ":00Z";
  r.shard = std::to_string(k) + "/" + std::to_string(n);
  r.suite_hash = "00000000000000aa";
  r.shard_by = "durations";
  r.shard_plan = "1111222233334444";
  r.shard_cases_total = 3;
  r.cases = std::move(cases);
  return s;
}

std::vector<ShardInput> three_cases_in_two() {
  return {shard(1, 2, {sample_case("zeta", Status::pass), sample_case("alpha", Status::fail)}),
          shard(2, 2, {sample_case("mid", Status::warn)})};
}

std::string refusal(const std::vector<ShardInput>& shards, const MergeOptions& o = {}) {
  try {
    merge_shards(shards, o);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "merged what it should refuse";
  return "";
}

TEST(ShardMerge, JoinsShardsSortedAsAnUnshardedRunWithoutShardFields) {
  const RunResults m = merge_shards(three_cases_in_two());
  ASSERT_EQ(m.cases.size(), 3u);
  EXPECT_EQ(m.cases[0].name, "alpha");
  EXPECT_EQ(m.cases[1].name, "mid");
  EXPECT_EQ(m.cases[2].name, "zeta");
  EXPECT_EQ(m.shard, "1/1");
  EXPECT_EQ(m.shard_plan, "");
  EXPECT_EQ(m.shard_by, "");
  EXPECT_EQ(m.shard_cases_total, 0);
  EXPECT_EQ(m.suite_hash, "00000000000000aa");
  EXPECT_EQ(m.started_at, "2026-01-02T03:01:00Z");
  EXPECT_EQ(m.renderer_key, "llvmpipe-256-avx512-mesa22.3.6");
  EXPECT_FALSE(mixed_renderers(m));
  EXPECT_EQ(m.worst(), Status::fail);
  // The order the shards are given in does not matter.
  std::vector<ShardInput> reversed = three_cases_in_two();
  std::swap(reversed[0], reversed[1]);
  EXPECT_EQ(merge_shards(reversed), m);
}

// Where the suite file's lines are known, the merge keeps the suite's order,
// as the unsharded run has it.
TEST(ShardMerge, CasesKeepTheSuitesOrderByLine) {
  std::vector<ShardInput> s = three_cases_in_two();
  for (ShardInput& part : s) {
    for (CaseResult& c : part.results.cases) {
      c.suite_file = "suite.toml";
      c.line = c.name == "zeta" ? 10 : c.name == "mid" ? 20 : 30;
    }
  }
  const RunResults m = merge_shards(s);
  ASSERT_EQ(m.cases.size(), 3u);
  EXPECT_EQ(m.cases[0].name, "zeta");
  EXPECT_EQ(m.cases[1].name, "mid");
  EXPECT_EQ(m.cases[2].name, "alpha");
}

TEST(ShardMerge, RefusesAMissingShardNamingIt) {
  std::vector<ShardInput> s = {shard(1, 3, {sample_case("a", Status::pass)}), shard(3, 3, {sample_case("c", Status::pass)})};
  const std::string why = refusal(s);
  EXPECT_NE(why.find("shard 2/3 is missing"), std::string::npos) << why;
  EXPECT_NE(why.find("shard1/results.json"), std::string::npos) << why;
}

TEST(ShardMerge, RefusesAShardGivenTwice) {
  std::vector<ShardInput> s = three_cases_in_two();
  s.push_back(s[1]);
  s.back().source = "copy/results.json";
  const std::string why = refusal(s);
  EXPECT_NE(why.find("shard 2/2 is given twice: shard2/results.json and copy/results.json"), std::string::npos) << why;
}

TEST(ShardMerge, RefusesShardsOfDifferentCounts) {
  std::vector<ShardInput> s = three_cases_in_two();
  s[1].results.shard = "2/3";
  EXPECT_NE(refusal(s).find("different numbers"), std::string::npos);
}

TEST(ShardMerge, RefusesDifferentSuiteHashesToolVersionsAndPlans) {
  std::vector<ShardInput> s = three_cases_in_two();
  s[1].results.suite_hash = "00000000000000bb";
  std::string why = refusal(s);
  EXPECT_NE(why.find("the suite hash differs"), std::string::npos) << why;
  EXPECT_NE(why.find("00000000000000bb"), std::string::npos) << why;
  EXPECT_NE(why.find("shard2/results.json"), std::string::npos) << why;

  s = three_cases_in_two();
  s[0].results.tool_version = "0.2.0";
  why = refusal(s);
  EXPECT_NE(why.find("the tool version differs"), std::string::npos) << why;

  s = three_cases_in_two();
  s[1].results.shard_plan = "9999999999999999";
  why = refusal(s);
  EXPECT_NE(why.find("the shard plan differs"), std::string::npos) << why;

  s = three_cases_in_two();
  s[1].results.shard_by = "count";
  why = refusal(s);
  EXPECT_NE(why.find("how the shards were cut differs"), std::string::npos) << why;
}

TEST(ShardMerge, RefusesACaseInTwoShardsAndIncompleteShards) {
  std::vector<ShardInput> s = three_cases_in_two();
  s[1].results.cases.push_back(sample_case("zeta", Status::pass));
  s[1].results.shard_cases_total = s[0].results.shard_cases_total = 4;
  std::string why = refusal(s);
  EXPECT_NE(why.find("case 'paper/zeta' appears in more than one shard (shard1/results.json and shard2/results.json)"),
            std::string::npos)
      << why;

  s = three_cases_in_two();
  s[1].results.cases.clear();
  why = refusal(s);
  EXPECT_NE(why.find("the shards hold 2 cases, their plan 3"), std::string::npos) << why;
}

TEST(ShardMerge, MixedRenderersAreRefusedUnlessAllowedThenGroupedByKey) {
  std::vector<ShardInput> s = three_cases_in_two();
  s[1].results.renderer_key = "softpipe-mesa22.3.6";
  const std::string why = refusal(s);
  EXPECT_NE(why.find("the renderer keys differ"), std::string::npos) << why;
  EXPECT_NE(why.find("softpipe-mesa22.3.6"), std::string::npos) << why;
  EXPECT_NE(why.find("--allow-mixed-renderers"), std::string::npos) << why;

  MergeOptions allow;
  allow.allow_mixed_renderers = true;
  const RunResults m = merge_shards(s, allow);
  EXPECT_TRUE(mixed_renderers(m));
  EXPECT_EQ(m.renderer_key, "llvmpipe-256-avx512-mesa22.3.6+softpipe-mesa22.3.6");
  ASSERT_EQ(m.cases.size(), 3u);
  // Grouped by key, then by name within a key.
  EXPECT_EQ(m.cases[0].name, "alpha");
  EXPECT_EQ(m.cases[0].renderer_key, "llvmpipe-256-avx512-mesa22.3.6");
  EXPECT_EQ(m.cases[1].name, "zeta");
  EXPECT_EQ(m.cases[2].name, "mid");
  EXPECT_EQ(m.cases[2].renderer_key, "softpipe-mesa22.3.6");
  // Each case's key survives results.json.
  EXPECT_EQ(results_from_json(results_to_json(m), "memory"), m);
}

TEST(ShardMerge, ShardFieldsRoundTripThroughResultsJson) {
  const RunResults r = shard(1, 2, {sample_case("a", Status::pass)}).results;
  const RunResults back = results_from_json(results_to_json(r), "memory");
  EXPECT_EQ(back, r);
  EXPECT_EQ(back.shard_plan, "1111222233334444");
  EXPECT_EQ(back.shard_cases_total, 3);
}

}  // namespace
}  // namespace gooch::report
