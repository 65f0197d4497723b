#include "harness/core/profile.h"

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

namespace gooch::profile {

namespace {

using Clock = std::chrono::steady_clock;

struct Recorder {
  std::mutex mutex;
  Clock::time_point start;
  std::thread::id main_thread;
  StageTotals main, other;
  std::map<int, StageTotals> per_case;
};
Recorder& recorder() {
  static Recorder r;
  return r;
}

struct Frame {
  Stage stage;
  Clock::time_point start;
  double child_ms = 0;
};
thread_local std::vector<Frame> t_stack;
thread_local int t_case = -1;

void record(Stage stage, double ms, std::uint64_t count, std::uint64_t hits) {
  Recorder& r = recorder();
  const std::lock_guard lock(r.mutex);
  Totals add;
  add.ms = ms;
  add.count = count;
  add.hits = hits;
  (std::this_thread::get_id() == r.main_thread ? r.main : r.other)[std::size_t(stage)] += add;
  r.per_case[t_case][std::size_t(stage)] += add;
}

}  // namespace

std::string_view stage_name(Stage s) {
  static constexpr std::array<std::string_view, kStageCount> names{
      "start-up", "suite read", "context",   "program compile", "mesh generate", "mesh import",      "mesh checks",
      "mesh cache", "weld and adjacency", "edge classification", "silhouettes", "upload", "draw", "lines",
      "resolve",    "readback",  "reference decode", "truth",        "compare",          "encode",
      "file write", "fsync",     "incremental hash", "report",          "wait for worker"};
  return names[std::size_t(s)];
}

double Snapshot::main_accounted_ms() const {
  double sum = 0;
  for (const Totals& t : main) sum += t.ms;
  return sum;
}

namespace {

// How long ago the process started: /proc/self/stat's start time (clock
// ticks since boot) against CLOCK_BOOTTIME. 0 where that cannot be read.
double process_age_ms() {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f) return 0.0;
  char buf[1024];
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  buf[n] = '\0';
  // Fields after the command name (which may hold spaces) start after the last ')'.
  const char* p = std::strrchr(buf, ')');
  if (!p) return 0.0;
  unsigned long long start_ticks = 0;
  // state is field 3; starttime is field 22, so 19 fields after state.
  if (std::sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %*u %*u %*d %*d %*d %*d %*d %*d %llu",
                  &start_ticks) != 1) {
    return 0.0;
  }
  timespec now{};
  if (clock_gettime(CLOCK_BOOTTIME, &now) != 0) return 0.0;
  const double ticks = double(sysconf(_SC_CLK_TCK));
  const double age = (double(now.tv_sec) + double(now.tv_nsec) * 1e-9 - double(start_ticks) / ticks) * 1000.0;
  return age > 0.0 && age < 3.6e6 ? age : 0.0;
}

}  // namespace

void enable() {
  Recorder& r = recorder();
  const double age = process_age_ms();
  {
    const std::lock_guard lock(r.mutex);
    const Clock::time_point now = Clock::now();
    r.start = now - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(age));
    r.main_thread = std::this_thread::get_id();
    r.main = {};
    r.other = {};
    r.per_case.clear();
    Totals start_up;
    start_up.ms = age;
    start_up.count = 1;
    r.main[std::size_t(Stage::start_up)] = start_up;
    r.per_case[-1][std::size_t(Stage::start_up)] = start_up;
  }
  g_enabled.store(true, std::memory_order_relaxed);
}

void disable() { g_enabled.store(false, std::memory_order_relaxed); }

Snapshot snapshot() {
  Recorder& r = recorder();
  const std::lock_guard lock(r.mutex);
  Snapshot s;
  s.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - r.start).count();
  s.main = r.main;
  s.other = r.other;
  s.per_case = r.per_case;
  return s;
}

CaseScope::CaseScope(int case_index) : previous_(t_case) { t_case = case_index; }
CaseScope::~CaseScope() { t_case = previous_; }
int current_case() { return t_case; }

Scope::Scope(Stage stage) : active_(enabled()) {
  if (active_) t_stack.push_back({stage, Clock::now(), 0.0});
}

Scope::~Scope() {
  if (!active_ || t_stack.empty()) return;
  const Frame f = t_stack.back();
  t_stack.pop_back();
  const double elapsed = std::chrono::duration<double, std::milli>(Clock::now() - f.start).count();
  if (!t_stack.empty()) t_stack.back().child_ms += elapsed;
  record(f.stage, elapsed - f.child_ms, 1, 0);
}

void hit(Stage stage) {
  if (enabled()) record(stage, 0.0, 0, 1);
}

}  // namespace gooch::profile
