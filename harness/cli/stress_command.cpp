// gooch stress: the numerical-stability suite (harness/stress/stress_suite.h),
// one line a case; exit code the worst case status (0 pass, 2 fail).
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>

#include "harness/cli/commands.h"
#include "harness/stress/stress_suite.h"

namespace gooch::cli {

Run add_stress_command(CLI::App& app) {
  auto options = std::make_shared<stress::StressOptions>();
  auto context = std::make_shared<gl::ContextOptions>();
  auto cpu_only = std::make_shared<bool>(false);
  add_context_options(app, *context);
  app.add_flag("--quick", options->quick, "2^20 evaluations per model (CTest's size) instead of 2^22");
  app.add_option("--filter", options->filter, "only cases matching these globs (comma-separated), e.g. 'lighting.*.gl'");
  app.add_option("--seed", options->seed, "seed of the random inputs")
      ->check(whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app.add_flag("--cpu-only", *cpu_only, "only the CPU lighting cases (no GL context)");
  return [options, context, cpu_only]() {
    std::unique_ptr<gl::Context> ctx;
    options->gl = !*cpu_only;
    if (options->gl) ctx = gl::create_context(*context);
    const auto results = stress::run_stress(*options, [](const stress::StressResult& r) {
      std::printf("%s\n", stress::format_result(r).c_str());
      std::fflush(stdout);
    });
    if (results.empty()) throw Error(ExitCode::usage, "no stress case matches --filter '" + options->filter + "'");
    const Status status = stress::worst_status(results);
    int failed = 0;
    for (const auto& r : results) failed += r.status == Status::fail ? 1 : 0;
    std::printf("%zu stress cases, %d failed: %s\n", results.size(), failed, to_string(status));
    return int(exit_code(status));
  };
}

}  // namespace gooch::cli
