#pragma once
// `gooch review RUN SUITE`: the run's report served on 127.0.0.1 only, with
// buttons that accept its images as baselines through the same code as
// `gooch bless --from` (harness/accept/bless_from.h).
//
// Access: the printed URL carries a token of 32 random bytes (OpenSSL's
// RAND_bytes), as Jupyter's does; the first page load sets it as a
// SameSite=Strict, HttpOnly cookie for the images, and the page sends it
// with every call. Every request without it gets 403, and so does one whose
// Host is not this server's address (a DNS-rebinding page).
//
// What is served: the run's index.html and the image files its results.json
// names, nothing else of the folder; the client never supplies a path: the
// API takes case names, each checked against the run's manifest.
//   GET  /api/state              the cases accepted so far in this session
//   POST /api/accept {"cases": [...]}   accept (all or nothing)
//   POST /api/undo   {"cases": [...]}   put back what accept replaced
// It stops on SIGINT/SIGTERM, or after `exit_after_idle_s` without a request.

#include <cstdio>
#include <string>

#include "harness/accept/bless_from.h"
#include "harness/suite/suite_file.h"

namespace gooch::review {

struct ReviewOptions {
  int port = 0;                   // 0: any free port
  double exit_after_idle_s = 0;   // 0: never
  std::FILE* console = stdout;    // where the URL and each acceptance are printed
};

// Serves until stopped; returns the command's exit code (0).
int serve_review(const suite::Suite& suite, const accept::RunManifest& run, const ReviewOptions& options);

// 2 * bytes lower-case hex digits from OpenSSL's RAND_bytes.
std::string random_token(int bytes = 32);

}  // namespace gooch::review
