#pragma once
// The status of one case, ordered by severity (piglit's rule: a run's result
// is the worst status seen). The exit code of a suite run is
// exit_code(worst status); see harness/core/error.h.

#include <string>

#include "harness/core/error.h"

namespace gooch {

enum class Status : int {
  unchanged = 0,          // skipped by --incremental: inputs and reference unchanged since it last passed
  pass = 1,
  skip = 2,               // not run on this renderer, by the suite's `unsupported = "skip"`, with the reason
  warn = 3,               // within tolerance, but above the warning threshold
  flaky = 4,              // failed, then did not when rendered again (check --retries)
  fail = 5,               // outside tolerance
  missing_reference = 6,  // no reference image to compare with
  error = 7,              // the case could not be rendered or compared
};

inline Status worst(Status a, Status b) { return int(a) >= int(b) ? a : b; }

inline const char* to_string(Status s) {
  switch (s) {
    case Status::unchanged: return "unchanged";
    case Status::pass: return "pass";
    case Status::skip: return "skip";
    case Status::warn: return "warn";
    case Status::flaky: return "flaky";
    case Status::fail: return "fail";
    case Status::missing_reference: return "missing-reference";
    case Status::error: return "error";
  }
  return "?";
}

// Inverse of to_string; throws gooch::Error(ExitCode::input) for an unknown name.
inline Status parse_status(const std::string& s) {
  for (int i = 0; i <= int(Status::error); ++i) {
    if (s == to_string(Status(i))) return Status(i);
  }
  throw Error(ExitCode::input, "unknown status '" + s + "'");
}

inline ExitCode exit_code(Status s) {
  switch (s) {
    case Status::unchanged:
    case Status::pass:
    case Status::skip: return ExitCode::ok;  // what the suite asked for; the summary counts it
    case Status::warn:
    case Status::flaky: return ExitCode::warn;  // passed on a retry: look at it, as at a warning
    case Status::fail: return ExitCode::fail;
    case Status::missing_reference: return ExitCode::missing_reference;
    case Status::error: return ExitCode::case_error;
  }
  return ExitCode::internal;
}

}  // namespace gooch
