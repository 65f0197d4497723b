// The one parallel loop (harness/core/parallel_for.h): every index exactly
// once, and an exception on any thread comes back to the caller after every
// thread has stopped, never std::terminate.
#include "harness/core/parallel_for.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace gooch {
namespace {

TEST(ParallelBands, CoverEveryIndexOnceInContiguousOrderedBands) {
  for (int count : {0, 1, 7, 100, 1001}) {
    for (int bands : {1, 2, 3, 8}) {
      std::vector<std::atomic<int>> seen(static_cast<std::size_t>(count));
      std::vector<std::pair<int, int>> ranges(std::size_t(bands), {-1, -1});
      parallel_bands(count, bands, [&](int band, int begin, int end) {
        ranges[std::size_t(band)] = {begin, end};
        for (int i = begin; i < end; ++i) ++seen[std::size_t(i)];
      });
      for (int i = 0; i < count; ++i) EXPECT_EQ(seen[std::size_t(i)].load(), 1) << i << " of " << count;
      int next = 0;
      for (const auto& [begin, end] : ranges) {
        if (begin < 0) continue;  // fewer bands than asked for: count < bands
        EXPECT_EQ(begin, next);
        next = end;
      }
      EXPECT_EQ(next, count);
    }
  }
}

TEST(ParallelBands, AThrowingBandIsRethrownAfterTheOthersFinish) {
  std::atomic<int> started{0}, finished{0};
  try {
    parallel_bands(4000, 4, [&](int band, int, int) {
      ++started;
      if (band == 2) throw std::runtime_error("band 2 failed");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ++finished;
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "band 2 failed");
  }
  // Every band that started, but the one that threw, had finished: joined,
  // not abandoned. (The caller's own band is skipped when the error came first.)
  EXPECT_GE(started.load(), 3);
  EXPECT_EQ(finished.load(), started.load() - 1);
  // On the calling thread's band too.
  EXPECT_THROW(parallel_bands(10, 2, [](int band, int, int) {
                 if (band == 0) throw std::logic_error("band 0");
               }),
               std::logic_error);
}

TEST(BandResults, OneResultABandInOrderCoveringEveryIndex) {
  // Below 2^16 items one band on the calling thread; above, the hardware's
  // threads (at most 8): either way the bands are contiguous, in order, and
  // cover [0, count) once.
  for (const std::size_t count : {std::size_t(0), std::size_t(1000), std::size_t(1) << 18}) {
    SCOPED_TRACE(count);
    const std::vector<std::pair<std::size_t, std::size_t>> bands =
        band_results(count, [](std::size_t first, std::size_t last) { return std::pair(first, last); });
    ASSERT_EQ(bands.size(), std::size_t(worker_count(count)));
    std::size_t next = 0;
    for (const auto& [first, last] : bands) {
      EXPECT_EQ(first, next);
      EXPECT_LE(first, last);
      next = last;
    }
    EXPECT_EQ(next, count);
  }
  // A reduction over the results: the largest value of a ramp is its last.
  std::vector<double> ramp(std::size_t(1) << 17);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = double(i);
  const std::vector<double> largest = band_results(ramp.size(), [&](std::size_t first, std::size_t last) {
    double m = 0.0;
    for (std::size_t i = first; i < last; ++i) m = std::max(m, ramp[i]);
    return m;
  });
  EXPECT_EQ(*std::max_element(largest.begin(), largest.end()), double(ramp.size() - 1));
}

TEST(ParallelFor, EveryIndexOnceWithOneStatePerThread) {
  const int count = 5000;
  std::vector<std::atomic<int>> seen(count);
  std::atomic<int> states{0};
  parallel_for(
      count, 3,
      [&] {
        ++states;
        return std::vector<int>(16);
      },
      [&](std::vector<int>& scratch, int i) {
        ASSERT_EQ(scratch.size(), 16u);
        ++seen[std::size_t(i)];
      });
  for (int i = 0; i < count; ++i) EXPECT_EQ(seen[std::size_t(i)].load(), 1) << i;
  EXPECT_GE(states.load(), 1);
  EXPECT_LE(states.load(), 3);
}

TEST(ParallelFor, AfterAThrowNoNewIndexIsTakenAndTheFirstErrorComesBack) {
  std::atomic<int> calls{0};
  try {
    parallel_for(
        100000, 4, [] { return 0; },
        [&](int&, int i) {
          ++calls;
          if (i == 10) throw std::out_of_range("index 10");
        });
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "index 10");
  }
  EXPECT_LT(calls.load(), 100000);  // the others stopped taking work
  // A failing state factory is an error like any other.
  EXPECT_THROW(parallel_for(
                   10, 2, []() -> int { throw std::runtime_error("no scratch"); }, [](int&, int) {}),
               std::runtime_error);
}

}  // namespace
}  // namespace gooch
