#include "harness/cli/ci_outputs.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/report/durations.h"
#include "harness/suite/shard_plan.h"

namespace gooch::cli {

namespace fs = std::filesystem;

namespace {

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

// `path` relative to `base` where it lies inside it, else absolute.
std::string relative_inside(const fs::path& path, const fs::path& base) {
  const fs::path abs = fs::absolute(path).lexically_normal();
  const fs::path rel = abs.lexically_relative(fs::absolute(base).lexically_normal());
  if (rel.empty() || *rel.begin() == "..") return abs.generic_string();
  return rel.generic_string();
}

}  // namespace

void add_ci_option(CLI::App& app, std::string& choice) {
  app.add_option("--ci", choice,
                 "tell the CI system about the run: github (annotations at each failing case's suite line, a step "
                 "summary in $GITHUB_STEP_SUMMARY), gitlab (JUnit attachments of the actual and diff images), none; "
                 "auto: github where GITHUB_ACTIONS=true, gitlab where GITLAB_CI=true")
      ->check(CLI::IsMember({"auto", "github", "gitlab", "none"}))
      ->capture_default_str();
}

report::CiSystem ci_system_from(const std::string& choice) {
  return report::ci_system(choice, std::getenv("GITHUB_ACTIONS"), std::getenv("GITLAB_CI"));
}

void apply_shard_from_environment(runner::RunOptions& run) {
  std::string source;
  const suite::ShardSpec shard = suite::shard_from_environment(
      [](const char* name) -> const char* {
        const char* v = std::getenv(name);
        return v && *v ? v : nullptr;
      },
      &source);
  run.shard_index = shard.index;
  run.shard_count = shard.count;
  std::printf("shard %d/%d (--shard auto: %s)\n", shard.index, shard.count, source.c_str());
}

void apply_durations(const std::string& file, const suite::Suite& s, runner::RunOptions& run) {
  if (file.empty() || run.shard_count <= 1) return;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (st.type() == fs::file_type::not_found) {
    std::printf("durations: %s does not exist (no earlier run recorded yet): shards cut by count\n", file.c_str());
    return;
  }
  const report::Durations all = report::read_durations(file);
  run.shard_durations = report::suite_durations(all, s.name);
  const suite::ShardPlan plan = runner::run_shard_plan(s, run);
  std::printf("durations: %d of %zu cases recorded in %s: shards cut by time (this shard: %.0f ms recorded)\n",
              plan.recorded, plan.shard_of.size(), file.c_str(),
              plan.load_ms.empty() ? 0.0 : plan.load_ms[std::size_t(run.shard_index - 1)]);
}

report::JunitOptions junit_options(report::CiSystem ci, const fs::path& out_dir) {
  report::JunitOptions o;
  if (ci != report::CiSystem::gitlab) return o;
  o.gitlab_attachments = true;
  const std::string project = env_or_empty("CI_PROJECT_DIR");
  std::error_code ec;
  o.report_dir = relative_inside(out_dir, project.empty() ? fs::current_path(ec) : fs::path(project));
  return o;
}

void hand_to_ci(report::CiSystem ci, const report::RunResults& results, const fs::path& out_dir,
                const std::string& command) {
  if (ci != report::CiSystem::github) return;
  const std::string workspace = env_or_empty("GITHUB_WORKSPACE");
  std::fputs(report::github_annotations(results, workspace).c_str(), stdout);
  std::fflush(stdout);
  const std::string summary_path = env_or_empty("GITHUB_STEP_SUMMARY");
  if (summary_path.empty()) {
    std::printf("--ci github: GITHUB_STEP_SUMMARY is not set: no step summary written\n");
    return;
  }
  std::string existing;
  if (input_exists(summary_path)) existing = read_input_file(summary_path, kMaxResultsFileBytes, "step summary");
  report::SummaryOptions o;
  o.command = command;
  o.workspace = workspace;
  std::error_code ec;
  o.report = relative_inside(out_dir / "index.html", workspace.empty() ? fs::current_path(ec) : fs::path(workspace));
  const std::string server = env_or_empty("GITHUB_SERVER_URL"), repo = env_or_empty("GITHUB_REPOSITORY");
  if (!server.empty() && !repo.empty()) {
    if (const std::string id = env_or_empty("GITHUB_RUN_ID"); !id.empty()) o.run_url = server + "/" + repo + "/actions/runs/" + id;
    if (const std::string sha = env_or_empty("GITHUB_SHA"); !sha.empty()) o.blob_url = server + "/" + repo + "/blob/" + sha;
  }
  const std::string separator = existing.empty() || existing.back() == '\n' ? "" : "\n";
  const std::size_t used = existing.size() + separator.size();
  o.budget = used >= report::kGithubSummaryLimit ? 0 : report::kGithubSummaryLimit - used;
  const std::string summary = report::github_summary(results, o);
  if (summary.empty()) {
    std::printf("--ci github: %s already holds GitHub's 1 MiB: no step summary written\n", summary_path.c_str());
    return;
  }
  // Through the one writer: the old contents and the summary, atomically.
  write_file_atomically(summary_path, existing + separator + summary);
  std::printf("step summary: %zu bytes appended to %s\n", summary.size(), summary_path.c_str());
}

void write_durations_file(const std::string& file, const report::RunResults& results) {
  if (file.empty()) return;
  const report::Durations d = report::durations_of(results);
  report::write_durations(file, d);
  std::printf("durations: %zu cases written to %s\n", d.size(), file.c_str());
}

}  // namespace gooch::cli
