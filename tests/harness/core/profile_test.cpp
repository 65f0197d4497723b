// The profile's accounting (harness/core/profile.h): exclusive time for
// nested scopes, the main thread apart from the others, per-case totals.
#include "harness/core/profile.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace gooch::profile {
namespace {

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

TEST(Profile, NestedScopesAreChargedToTheInnerStageOnly) {
  enable();
  const auto t0 = std::chrono::steady_clock::now();
  {
    const Scope outer(Stage::compare);
    sleep_ms(20);
    {
      const Scope inner(Stage::encode);
      sleep_ms(30);
      const Scope innermost(Stage::fsync);
      sleep_ms(10);
    }
  }
  const double outer_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const Snapshot s = snapshot();
  disable();
  const double compare = s.main[std::size_t(Stage::compare)].ms, encode = s.main[std::size_t(Stage::encode)].ms,
               fsync = s.main[std::size_t(Stage::fsync)].ms;
  EXPECT_GE(compare, 20.0);
  EXPECT_GE(encode, 30.0);
  EXPECT_GE(fsync, 10.0);
  // Exclusive: the outer stage leaves out the 40 ms and more of its inner
  // ones, and the three add up to the outer scope's lifetime, not more.
  EXPECT_LE(compare, outer_ms - encode - fsync + 0.01);
  EXPECT_LE(compare + encode + fsync, outer_ms + 0.01);
  EXPECT_EQ(s.main[std::size_t(Stage::compare)].count, 1u);
}

TEST(Profile, OtherThreadsAreKeptApartAndCasesAreAttributed) {
  enable();
  {
    const CaseScope c(3);
    const Scope draw(Stage::draw);
    std::thread worker([] {
      const CaseScope wc(3);
      const Scope s(Stage::reference_decode);
      sleep_ms(15);
    });
    worker.join();
  }
  hit(Stage::program_compile);
  const Snapshot s = snapshot();
  disable();
  EXPECT_GE(s.other[std::size_t(Stage::reference_decode)].ms, 15.0);
  EXPECT_EQ(s.main[std::size_t(Stage::reference_decode)].count, 0u);
  EXPECT_GE(s.main[std::size_t(Stage::draw)].ms, 15.0);  // it waited for the worker inside its scope
  ASSERT_TRUE(s.per_case.count(3));
  EXPECT_EQ(s.per_case.at(3)[std::size_t(Stage::reference_decode)].count, 1u);
  EXPECT_EQ(s.per_case.at(3)[std::size_t(Stage::draw)].count, 1u);
  EXPECT_EQ(s.main[std::size_t(Stage::program_compile)].hits, 1u);
  // The start-up stage is the process's age when profiling began.
  EXPECT_EQ(s.main[std::size_t(Stage::start_up)].count, 1u);
  EXPECT_GT(s.main[std::size_t(Stage::start_up)].ms, 0.0);
}

TEST(Profile, OffByDefaultScopesRecordNothing) {
  disable();
  enable();
  disable();
  { const Scope s(Stage::draw); }
  EXPECT_EQ(snapshot().main[std::size_t(Stage::draw)].count, 0u);
}

TEST(Profile, EveryStageHasAName) {
  for (std::size_t i = 0; i < kStageCount; ++i) EXPECT_FALSE(stage_name(Stage(i)).empty()) << i;
  EXPECT_EQ(stage_name(Stage::wait), "wait for worker");
}

}  // namespace
}  // namespace gooch::profile
