#pragma once
// The one parallel loop of gooch: the comparisons and FLIP split an image's
// rows into contiguous bands (parallel_bands), the ground truth hands rows
// out one at a time to threads that keep their own scratch buffers
// (parallel_for). Plain threads: the work items are rows of an image, a few
// hundred to a few thousand, so a pool would not pay for itself here.
//
// Exceptions: whatever a call throws on any thread is caught there; once one
// has thrown no new index is handed out, every thread is joined, and the
// first exception is rethrown on the caller's thread. A thread that cannot be
// started (std::system_error) is the same: the threads already running are
// stopped and joined before it propagates. Nothing calls std::terminate.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace gooch {

// Threads worth using for `work_items` items of memory-bound work: the
// hardware's, at most 8; 1 below 2^16 items, where starting a thread costs
// more than it saves.
inline int worker_count(std::size_t work_items) {
  if (work_items < (std::size_t(1) << 16)) return 1;
  const unsigned hw = std::thread::hardware_concurrency();
  return int(std::clamp(hw, 1u, 8u));
}

namespace detail {

// The first exception thrown by any thread, and whether to stop.
class FirstError {
 public:
  void capture() noexcept {
    const std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    stop_.store(true, std::memory_order_relaxed);
  }
  bool stopped() const noexcept { return stop_.load(std::memory_order_relaxed); }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr error_;
  std::atomic<bool> stop_{false};
};

// Runs worker(t) for t in [0, threads), t = 0 on the calling thread; joins
// them all; rethrows the first exception.
template <typename Worker>
void run_on_threads(int threads, Worker& worker, FirstError& error) {
  const auto guarded = [&worker, &error](int t) noexcept {
    try {
      worker(t);
    } catch (...) {
      error.capture();
    }
  };
  {
    std::vector<std::jthread> pool;  // joined on scope exit, also when starting one more throws
    try {
      pool.reserve(std::size_t(std::max(threads - 1, 0)));
      for (int t = 1; t < threads; ++t) pool.emplace_back(guarded, t);
    } catch (...) {
      error.capture();  // the threads running see the stop and finish early
    }
    if (!error.stopped()) guarded(0);
  }
  error.rethrow();
}

}  // namespace detail

// Calls fn(band, begin, end) for each of `bands` contiguous ranges of
// [0, count) (band < bands, in order), one thread a band; fewer bands when
// count is smaller. With one band fn runs on the calling thread alone.
template <typename Fn>
void parallel_bands(int count, int bands, Fn&& fn) {
  bands = std::clamp(bands, 1, std::max(count, 1));
  if (bands == 1) {
    fn(0, 0, count);
    return;
  }
  detail::FirstError error;
  auto worker = [&](int b) {
    const int begin = int(std::int64_t(count) * b / bands), end = int(std::int64_t(count) * (b + 1) / bands);
    fn(b, begin, end);
  };
  detail::run_on_threads(bands, worker, error);
}

// fn(begin, end) over contiguous bands of [0, count) on worker_count(count)
// threads, its results in band order (the caller reduces them: any, max,
// ...). A count past int's range is one band, on the calling thread.
template <typename Fn>
auto band_results(std::size_t count, Fn&& fn) -> std::vector<decltype(fn(std::size_t(), std::size_t()))> {
  using Result = decltype(fn(std::size_t(), std::size_t()));
  static_assert(!std::is_same_v<Result, bool>, "return char, not bool: std::vector<bool> packs bits");
  if (count > std::size_t(std::numeric_limits<int>::max())) return {fn(std::size_t(0), count)};
  const int bands = worker_count(count);
  std::vector<Result> results(static_cast<std::size_t>(bands));
  parallel_bands(int(count), bands, [&](int band, int first, int last) {
    results[std::size_t(band)] = fn(std::size_t(first), std::size_t(last));
  });
  return results;
}

// Calls fn(state, i) for every i in [0, count) on `threads` threads, which
// take indices in increasing order as they become free; each thread first
// makes its own state with make_state() (scratch buffers). After a call
// throws, no thread takes a new index.
template <typename MakeState, typename Fn>
void parallel_for(int count, int threads, MakeState&& make_state, Fn&& fn) {
  threads = std::clamp(threads, 1, std::max(count, 1));
  std::atomic<int> next{0};
  detail::FirstError error;
  auto worker = [&](int) {
    auto state = make_state();
    for (int i = next++; i < count && !error.stopped(); i = next++) fn(state, i);
  };
  detail::run_on_threads(threads, worker, error);
}

}  // namespace gooch
