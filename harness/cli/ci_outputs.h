#pragma once
// The suite commands' side of CI: `--ci`, `--shard auto`, `--durations`,
// `--write-durations`, and what a run hands its CI system when it ends
// (harness/report/ci_report.h, junit.h). Reads the environment; the report
// layer it calls does not.

#include <filesystem>
#include <string>

#include "harness/report/ci_report.h"
#include "harness/report/junit.h"
#include "harness/report/results.h"
#include "harness/runner/suite_runner.h"
#include "harness/suite/case_spec.h"

namespace CLI {
class App;
}

namespace gooch::cli {

// --ci auto|github|gitlab|none on `app`, into `choice`.
void add_ci_option(CLI::App& app, std::string& choice);
// The system `choice` names; auto reads GITHUB_ACTIONS and GITLAB_CI.
report::CiSystem ci_system_from(const std::string& choice);

// `--shard auto`: the shard from the environment (suite/shard_plan.h), said
// on the console with the variables it came from. Throws ExitCode::usage.
void apply_shard_from_environment(runner::RunOptions& run);

// `--durations FILE`: the recorded times of this suite's cases, for a
// sharded run. A FILE that does not exist (a CI cache not yet filled: the
// first run) cuts by count and says so; any other problem reading it is
// ExitCode::input.
void apply_durations(const std::string& file, const suite::Suite& s, runner::RunOptions& run);

// What the JUnit file carries for `ci`: GitLab's attachments, with paths
// from the project's folder ($CI_PROJECT_DIR, else the current one).
report::JunitOptions junit_options(report::CiSystem ci, const std::filesystem::path& out_dir);

// After the reports are written: GitHub's annotations on stdout and its step
// summary appended to $GITHUB_STEP_SUMMARY (ExitCode::output when that
// write fails). `command` heads the summary ("check", "report merge").
void hand_to_ci(report::CiSystem ci, const report::RunResults& results, const std::filesystem::path& out_dir,
                const std::string& command);

// `--write-durations FILE`: the run's case times, for a later --durations.
void write_durations_file(const std::string& file, const report::RunResults& results);

}  // namespace gooch::cli
