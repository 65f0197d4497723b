// Tests of harness/suite/shard_plan: --shard auto from each CI system's
// variables, and the cut by count and by recorded durations.
#include "harness/suite/shard_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "harness/core/error.h"
#include "harness/suite/suite_file.h"

namespace gooch::suite {
namespace {

using Env = std::map<std::string, std::string>;

ShardSpec from(const Env& env, std::string* source = nullptr) {
  return shard_from_environment(
      [&](const char* name) -> const char* {
        const auto it = env.find(name);
        return it == env.end() || it->second.empty() ? nullptr : it->second.c_str();
      },
      source);
}

std::string refusal(const Env& env) {
  try {
    from(env);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::usage) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

TEST(ShardFromEnvironment, EachSystemCountsFromItsOwnBase) {
  EXPECT_EQ(from({{"GOOCH_SHARD", "2/4"}}), (ShardSpec{2, 4}));
  EXPECT_EQ(from({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "3"}}), (ShardSpec{1, 3}));  // GitLab: 1-based
  EXPECT_EQ(from({{"CI_NODE_INDEX", "3"}, {"CI_NODE_TOTAL", "3"}}), (ShardSpec{3, 3}));
  EXPECT_EQ(from({{"CIRCLE_NODE_INDEX", "0"}, {"CIRCLE_NODE_TOTAL", "3"}}), (ShardSpec{1, 3}));  // 0-based
  EXPECT_EQ(from({{"CIRCLE_NODE_INDEX", "2"}, {"CIRCLE_NODE_TOTAL", "3"}}), (ShardSpec{3, 3}));
  EXPECT_EQ(from({{"BUILDKITE_PARALLEL_JOB", "0"}, {"BUILDKITE_PARALLEL_JOB_COUNT", "2"}}), (ShardSpec{1, 2}));
  EXPECT_EQ(from({{"BUILDKITE_PARALLEL_JOB", "1"}, {"BUILDKITE_PARALLEL_JOB_COUNT", "2"}}), (ShardSpec{2, 2}));
  // GitLab sets CI_NODE_TOTAL=1 on a job without `parallel`.
  EXPECT_EQ(from({{"CI_NODE_TOTAL", "1"}}), (ShardSpec{1, 1}));
  std::string source;
  from({{"CI_NODE_INDEX", "2"}, {"CI_NODE_TOTAL", "4"}}, &source);
  EXPECT_EQ(source, "CI_NODE_INDEX=2, CI_NODE_TOTAL=4 (GitLab)");
  // Several that agree are one shard.
  EXPECT_EQ(from({{"GOOCH_SHARD", "3/4"}, {"CI_NODE_INDEX", "3"}, {"CI_NODE_TOTAL", "4"}}), (ShardSpec{3, 4}));
}

TEST(ShardFromEnvironment, MissingHalfAPairOutOfRangeAndDisagreementNameTheVariables) {
  std::string why = refusal({});
  for (const char* v : {"GOOCH_SHARD", "CI_NODE_INDEX", "CIRCLE_NODE_INDEX", "BUILDKITE_PARALLEL_JOB"}) {
    EXPECT_NE(why.find(v), std::string::npos) << why;
  }
  why = refusal({{"CI_NODE_TOTAL", "4"}});
  EXPECT_NE(why.find("CI_NODE_INDEX is not set"), std::string::npos) << why;
  EXPECT_NE(why.find("CI_NODE_TOTAL=4"), std::string::npos) << why;
  why = refusal({{"CIRCLE_NODE_INDEX", "1"}});
  EXPECT_NE(why.find("CIRCLE_NODE_TOTAL is not set"), std::string::npos) << why;
  // GitLab counts from 1: 0 is out of range; CircleCI from 0: N is.
  why = refusal({{"CI_NODE_INDEX", "0"}, {"CI_NODE_TOTAL", "4"}});
  EXPECT_NE(why.find("CI_NODE_INDEX=0, CI_NODE_TOTAL=4 (GitLab): CI_NODE_INDEX out of range: GitLab counts from 1, so "
                     "expected 1..4"),
            std::string::npos)
      << why;
  why = refusal({{"CIRCLE_NODE_INDEX", "4"}, {"CIRCLE_NODE_TOTAL", "4"}});
  EXPECT_NE(why.find("expected 0..3"), std::string::npos) << why;
  why = refusal({{"BUILDKITE_PARALLEL_JOB", "x"}, {"BUILDKITE_PARALLEL_JOB_COUNT", "2"}});
  EXPECT_NE(why.find("BUILDKITE_PARALLEL_JOB: expected a whole number"), std::string::npos) << why;
  why = refusal({{"BUILDKITE_PARALLEL_JOB", "0"}, {"BUILDKITE_PARALLEL_JOB_COUNT", "0"}});
  EXPECT_NE(why.find("BUILDKITE_PARALLEL_JOB_COUNT: expected a whole number of jobs >= 1"), std::string::npos) << why;
  for (const char* bad : {"0/4", "5/4", "2", "2/x", "-1/2", "1/2/3"}) {
    why = refusal({{"GOOCH_SHARD", bad}});
    EXPECT_NE(why.find(std::string("GOOCH_SHARD=") + bad + ": expected I/N"), std::string::npos) << why;
  }
  why = refusal({{"GOOCH_SHARD", "1/4"}, {"CI_NODE_INDEX", "2"}, {"CI_NODE_TOTAL", "4"}});
  EXPECT_NE(why.find("the environment disagrees: GOOCH_SHARD=1/4 says 1/4; CI_NODE_INDEX=2, CI_NODE_TOTAL=4 (GitLab) "
                     "says 2/4"),
            std::string::npos)
      << why;
}

std::vector<CaseSpec> named(int n) {
  std::vector<CaseSpec> cases(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) cases[std::size_t(i)].name = "case-" + std::to_string(1000 + i);
  return cases;
}

std::vector<const CaseSpec*> pointers(const std::vector<CaseSpec>& cases) {
  std::vector<const CaseSpec*> out;
  for (const CaseSpec& c : cases) out.push_back(&c);
  return out;
}

TEST(ShardPlan, ByCountIsTodaysSplit) {
  const std::vector<CaseSpec> cases = named(10);
  std::vector<const CaseSpec*> p = pointers(cases);
  std::reverse(p.begin(), p.end());  // the suite's order does not matter
  const ShardPlan plan = plan_shards(p, 3, nullptr);
  EXPECT_EQ(plan.method, "count");
  for (int k = 1; k <= 3; ++k) {
    std::vector<const CaseSpec*> mine = cases_of_shard(p, plan, k), old = shard_cases(p, k, 3);
    const auto by_name = [](const CaseSpec* a, const CaseSpec* b) { return a->name < b->name; };
    std::sort(mine.begin(), mine.end(), by_name);
    EXPECT_EQ(mine, old) << k;
  }
}

// Costs 100x apart, as a suite of a few million-triangle meshes and many
// small spheres: the greedy cut is within a few percent of the mean; the
// count cut is not.
TEST(ShardPlan, ByDurationsBalancesCostsThatDiffer100Times) {
  const std::vector<CaseSpec> cases = named(84);
  const std::vector<const CaseSpec*> p = pointers(cases);
  std::map<std::string, double> ms;
  for (std::size_t i = 0; i < cases.size(); ++i) ms[cases[i].name] = i % 8 == 0 && i < 32 ? 2000.0 : 20.0 + double(i % 7);
  for (int n : {2, 4}) {
    const ShardPlan plan = plan_shards(p, n, &ms);
    EXPECT_EQ(plan.method, "durations");
    EXPECT_EQ(plan.recorded, 84);
    std::vector<double> load(std::size_t(n), 0.0);
    for (std::size_t i = 0; i < cases.size(); ++i) load[std::size_t(plan.shard_of[i] - 1)] += ms[cases[i].name];
    const double mean = std::accumulate(load.begin(), load.end(), 0.0) / n;
    EXPECT_LE(*std::max_element(load.begin(), load.end()) / mean, 1.05) << n;
    for (std::size_t s = 0; s < load.size(); ++s) EXPECT_NEAR(plan.load_ms[s], load[s], 1e-6);
  }
  // The count cut of the same: every 4th by name, so the four big ones (every 8th) share a shard.
  const ShardPlan count = plan_shards(p, 4, nullptr);
  std::vector<double> load(4, 0.0);
  for (std::size_t i = 0; i < cases.size(); ++i) load[std::size_t(count.shard_of[i] - 1)] += ms[cases[i].name];
  EXPECT_GT(*std::max_element(load.begin(), load.end()) / (std::accumulate(load.begin(), load.end(), 0.0) / 4), 1.15);
}

TEST(ShardPlan, TheSameInputsGiveTheSamePlanInAnyOrder) {
  const std::vector<CaseSpec> cases = named(50);
  std::vector<const CaseSpec*> p = pointers(cases);
  std::map<std::string, double> ms;
  for (std::size_t i = 0; i < cases.size(); ++i) ms[cases[i].name] = double(i % 5);  // many ties
  const ShardPlan a = plan_shards(p, 4, &ms);
  std::reverse(p.begin(), p.end());
  const ShardPlan b = plan_shards(p, 4, &ms);
  EXPECT_EQ(a.digest, b.digest);
  for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(a.shard_of[i], b.shard_of[cases.size() - 1 - i]);
  // Every case in exactly one shard.
  std::size_t total = 0;
  for (int k = 1; k <= 4; ++k) total += cases_of_shard(p, b, k).size();
  EXPECT_EQ(total, cases.size());
  // Another file's times, or another count, is another plan.
  ms[cases[0].name] = 1000;
  EXPECT_NE(plan_shards(p, 4, &ms).digest, a.digest);
  EXPECT_NE(plan_shards(p, 3, &ms).digest, plan_shards(p, 4, &ms).digest);
  EXPECT_NE(plan_shards(p, 4, nullptr).digest, a.digest);
}

TEST(ShardPlan, UnrecordedCasesAreSpreadEvenly) {
  const std::vector<CaseSpec> cases = named(23);
  const std::vector<const CaseSpec*> p = pointers(cases);
  std::map<std::string, double> ms = {{cases[0].name, 5000.0}, {cases[1].name, 10.0}};  // 21 new cases
  const ShardPlan plan = plan_shards(p, 4, &ms);
  EXPECT_EQ(plan.recorded, 2);
  std::vector<int> unrecorded(4, 0);
  for (std::size_t i = 2; i < cases.size(); ++i) ++unrecorded[std::size_t(plan.shard_of[i] - 1)];
  EXPECT_LE(*std::max_element(unrecorded.begin(), unrecorded.end()) -
                *std::min_element(unrecorded.begin(), unrecorded.end()),
            1);
  // Nothing recorded at all: as even as by count.
  const std::map<std::string, double> nothing;
  const ShardPlan none = plan_shards(p, 4, &nothing);
  std::vector<int> n(4, 0);
  for (int s : none.shard_of) ++n[std::size_t(s - 1)];
  EXPECT_LE(*std::max_element(n.begin(), n.end()) - *std::min_element(n.begin(), n.end()), 1);
}

}  // namespace
}  // namespace gooch::suite
