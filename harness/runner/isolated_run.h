#pragma once
// check/render/bless --isolate: the suite runs in a child process, so that
// a GL driver that crashes takes only the case it was rendering with it.
//
// The parent makes no GL context and starts no thread: it forks a child
// (no exec: the suite is already read), which makes the context and runs
// the cases, sending over a pipe when the context exists, when each case
// starts and each result as it is final, and the whole run at the end. When
// a child dies by a signal, the case in flight becomes an `error` naming the
// signal and the renderer, and a new child runs the cases left; a child that
// dies before it made a context is the run's `no-context` (exit 8), naming
// the signal and the driver's environment (GALLIUM_DRIVER=zink). A child
// that exits 5 or above (a bad suite, a failed write) ends the run with its
// code, as the command would have.
//
// Cost (measured in the README): one fork and the results' JSON over a
// pipe per run, a new context per crash. Without --isolate nothing of this
// runs; a driver crash is then reported by harness/core/crash_guard.h and
// ends the process.

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "harness/report/results.h"

namespace gooch::runner {

// The child's end of the pipe.
class ChildChannel {
 public:
  explicit ChildChannel(int fd) : fd_(fd) {}
  void context_made(const std::string& suite, const std::string& renderer);
  void case_started(const std::string& name);
  void case_finished(const report::CaseResult& result);
  void run_finished(const report::RunResults& run);

 private:
  void send(char type, const std::string& payload);
  int fd_;
};

// Runs `cases` of a suite: returns the child's exit code (and
// that of the run, from the child's own rules) in the child.
using ChildRun = std::function<int(const std::vector<std::string>& cases, ChildChannel& channel)>;

struct IsolatedOutcome {
  report::RunResults results;  // every case of `cases`, in their order
  int children = 0;            // processes started (1 + crashes)
  int child_exit = -1;         // >= 5: a child failed so; the run ends with it (results incomplete)
};

// Throws gooch::Error(ExitCode::no_context) when a child crashed before it
// made a context. Each case's line goes to `console` as its result arrives.
IsolatedOutcome run_isolated(const std::vector<std::string>& cases, const ChildRun& child, std::FILE* console);

}  // namespace gooch::runner
