#pragma once
// What a run prints: one line per case, a progress indicator (only when the
// stream is a terminal), and a closing summary whose "N passed, N failed"
// prefix CI scripts look for.

#include <cstdio>
#include <map>
#include <string>

#include "harness/report/results.h"

namespace gooch::report {

// "PASS  paper/sphere-gooch  rms 0.0012 max 0.031 @ (10,20) G  12.3 ms",
// followed by "  - <message>" when the case has one and, for a case that
// did not pass, "  at <suite file>:<line>" where it is defined. Labels are padded to 5
// columns: PASS, WARN, FLAKY, FAIL, MISS (missing reference), ERROR, SKIP (not
// run by the suite's policy), SAME (unchanged since it last passed).
std::string case_line(const CaseResult& c);
const char* status_label(Status s);

// "3 passed, 1 failed, 0 warned, 0 missing references, 0 errors, 2 unchanged",
// then ", 1 flaky" and ", 2 skipped" where there are some.
std::string summary_line(const std::map<Status, int>& counts);
inline std::string summary_line(const RunResults& r) { return summary_line(r.counts()); }
// "renderer key llvmpipe-256-avx512-mesa22.3.6: 2 of 42 cases judged by a keyed baseline or tolerance".
std::string baseline_summary_line(const RunResults& r);

// Prints case lines to `out` as cases finish; while a case runs and `out` is
// a terminal (isatty) it shows "[ 3/10] suite/name" on a line it rewrites,
// erased before the next case line. On a pipe or file only the case lines
// appear, so logs stay clean.
class ConsoleProgress {
 public:
  ConsoleProgress(std::FILE* out, int total);
  ConsoleProgress(std::FILE* out, int total, bool terminal);  // for tests: force terminal handling
  void start(const std::string& case_id);
  void finish(const CaseResult& c);  // prints case_line(c)
  bool terminal() const { return terminal_; }

 private:
  void clear();
  std::FILE* out_;
  int total_, done_ = 0;
  bool terminal_;
  bool progress_shown_ = false;
};

}  // namespace gooch::report
