#pragma once
// What a run tells the CI system it runs in (`check --ci`, `report merge --ci`):
//
// GitHub Actions (docs.github.com, "Workflow commands"):
// - one `::error file=F,line=N,title=T::message` line on stdout for every
//   failing, missing-reference or error case, and `::warning` for warn and
//   flaky, at the suite line that defines the case (GitHub shows them on the
//   run's page and in a pull request's diff);
// - a Markdown summary appended to the file $GITHUB_STEP_SUMMARY names:
//   counts by status, the renderer key, where the report is, and a table of
//   the cases that did not pass (status, suite line, metrics, baseline,
//   message with the failing regions). GitHub keeps at most 1 MiB of summary
//   a step: the summary fits into what the file has left of it, whatever the
//   suite's size, and says how many cases it left out. It holds no image
//   (GitHub strips data: URIs) and no Markdown or HTML from a suite: every
//   name and message is escaped.
//
// GitLab CI: the JUnit file's attachments (junit.h, JunitOptions).
//
// GL-free, and free of the environment: the caller passes what it read.

#include <cstddef>
#include <string>

#include "harness/report/results.h"

namespace gooch::report {

enum class CiSystem { none, github, gitlab };

// "auto", "github", "gitlab" or "none"; auto is GitHub where GITHUB_ACTIONS
// is "true", GitLab where GITLAB_CI is "true", else none.
CiSystem ci_system(const std::string& choice, const char* github_actions, const char* gitlab_ci);
const char* to_string(CiSystem s);

// GitHub's limit on a step's summary, in bytes.
inline constexpr std::size_t kGithubSummaryLimit = std::size_t(1) << 20;

// Workflow command escapes: the message (% CR LF) and a property value
// (% CR LF : ,).
std::string github_escape_data(const std::string& text);
std::string github_escape_property(const std::string& text);

// The annotation lines, one a case that did not pass, each ending in "\n".
// `workspace`: $GITHUB_WORKSPACE ("" if not set): an absolute suite path
// inside it is made relative to it, as GitHub wants.
std::string github_annotations(const RunResults& results, const std::string& workspace);

struct SummaryOptions {
  std::string command = "check";  // "check" or "report merge": the heading
  std::string report;             // where index.html is (a path)
  // The run's page, where the report artifact is: $GITHUB_SERVER_URL/
  // $GITHUB_REPOSITORY/actions/runs/$GITHUB_RUN_ID ("" if not known).
  std::string run_url;
  // Links a suite line into the repository: $GITHUB_SERVER_URL/
  // $GITHUB_REPOSITORY/blob/$GITHUB_SHA ("" if not known).
  std::string blob_url;
  std::string workspace;  // as for github_annotations
  // Bytes the summary may take: what is left of kGithubSummaryLimit after
  // what the file already holds.
  std::size_t budget = kGithubSummaryLimit;
  // The longest text of one table cell, in bytes, so that one huge error
  // message cannot crowd out the other cases.
  std::size_t max_cell = 400;
};

// The Markdown summary; never longer than options.budget (an empty string
// when not even the heading fits).
std::string github_summary(const RunResults& results, const SummaryOptions& options);

// Text as a Markdown table cell: ASCII punctuation that Markdown or HTML
// would read backslash-escaped, line breaks and other control characters a
// space, at most max_bytes bytes (cut at a UTF-8 boundary, with "...").
std::string markdown_cell(const std::string& text, std::size_t max_bytes);

}  // namespace gooch::report
