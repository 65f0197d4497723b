#pragma once
// The gooch command's subcommands. Each registers its options on the CLI11
// app and returns the function that runs it; the function returns the exit
// code (see harness/core/error.h) or throws gooch::Error.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "harness/gl/context.h"
#include "harness/suite/suite_file.h"

namespace gooch::cli {

using Run = std::function<int()>;

// Runs `run` and turns what it throws into the message and exit code the
// gooch command gives ("gooch check: error: ..."): main's rule, and an
// isolated run's children's (harness/runner/isolated_run.h).
int run_reporting_errors(const std::string& command, const Run& run);

// --backend, --device, --gl-debug on a subcommand.
void add_context_options(CLI::App& app, gl::ContextOptions& options);

// --read-outside-suite on a command that loads a suite (suite::LoadOptions).
void add_read_outside_suite_option(CLI::App& app, suite::LoadOptions& options);

// Where a command on suite `s` writes: `out` when given, else
// out/<command>/<the suite's name as a file name>. Refused (exit 5) when it is
// the suite's folder or lies inside it: only bless writes there
// (harness/core/paths.h).
std::filesystem::path output_folder(const suite::Suite& s, const std::string& out, const char* command);

// The ground truth's cache, out/truth-cache in the working folder; refused
// like an output folder when that lies inside the suite's folder.
std::filesystem::path truth_cache_folder(const suite::Suite& s, const char* command);
// out/mesh-cache: imported meshes and their edges across runs
// (runner/mesh_cache.h); empty (no cache) where it would lie inside the suite.
std::filesystem::path mesh_cache_folder(const suite::Suite& s, const char* command);

Run add_info_command(CLI::App& app);
Run add_sample_command(CLI::App& app);
Run add_render_command(CLI::App& app);
Run add_check_command(CLI::App& app);
Run add_bless_command(CLI::App& app);
Run add_review_command(CLI::App& app);
Run add_figures_command(CLI::App& app);
Run add_report_command(CLI::App& app);
Run add_stress_command(CLI::App& app);
Run add_truth_command(CLI::App& app);
Run add_bench_command(CLI::App& app);
Run add_compare_command(CLI::App& app);
Run add_shader_info_command(CLI::App& app);
Run add_mesh_info_command(CLI::App& app);

// The exit-code table printed in --help's footer.
std::string exit_code_help();

// Validators for numeric options, run by CLI11 on the option's text before it
// is converted, so a bad value is exit 5 (usage) with "--option: what was
// expected, got 'text'" and nothing runs. CLI11's own conversion accepts what
// these refuse: a sign on an unsigned option (-1 wraps to 2^64 - 1), values
// past the type (wrapped or cut), hex; so every numeric option of gooch goes
// through one of them.
// A decimal whole number in [lo, hi], digits only.
CLI::Validator whole_number(std::uint64_t lo, std::uint64_t hi);
// A whole number in [lo, hi] that is a power of two (MSAA sample counts).
CLI::Validator power_of_two(std::uint64_t lo, std::uint64_t hi);
// A perfect square n*n in [1, INT_MAX] (supersampling grids), or 0 where
// `zero_meaning` is given (it says what 0 does).
CLI::Validator perfect_square(const char* zero_meaning = nullptr);

// --shard I/N: whole numbers with 1 <= I <= N <= INT_MAX.
struct Shard {
  int index = 1, count = 1;
};
// The shard of `text`, or nullopt with `why` saying what was expected.
std::optional<Shard> parse_shard(const std::string& text, std::string* why = nullptr);
CLI::Validator shard_spec();

}  // namespace gooch::cli
