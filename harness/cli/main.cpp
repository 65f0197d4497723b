// gooch: renders the lighting models of Gooch, Gooch, Shirley and Cohen,
// "A Non-Photorealistic Lighting Model for Automatic Technical Illustration"
// (SIGGRAPH 98), headless, and diffs the renders against references.

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <map>
#include <new>

#include "harness/cli/commands.h"
#include "harness/core/crash_guard.h"
#include "harness/core/error.h"
#include "harness/core/process_memory.h"

namespace {

// Mesa compiles every GL program with LLVM (25-50 ms each on llvmpipe, about
// 13 ms with a warm cache). Unless the caller chose a cache, keep one that
// this project owns, so the compile is paid once per machine, not per run.
void use_project_shader_cache() {
  if (std::getenv("MESA_SHADER_CACHE_DIR")) return;
  std::string dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    dir = std::string(xdg) + "/gooch/mesa-shader-cache";
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    dir = std::string(home) + "/.cache/gooch/mesa-shader-cache";
  } else {
    return;
  }
  // Mesa creates only the last component of the path.
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) setenv("MESA_SHADER_CACHE_DIR", dir.c_str(), 0);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gooch;
  // Under a file-size limit (ulimit -f) a write past it would kill the
  // process with SIGXFSZ; ignored, the write fails with EFBIG and the atomic
  // writer reports it (exit 7) and leaves the old file in place.
  std::signal(SIGXFSZ, SIG_IGN);
  crash::install_handler();  // a GL driver's crash becomes a message and exit 8 or 4 (crash_guard.h)
  keep_and_reuse_memory();  // page faults cost 30 us each on this project's machines (process_memory.h)
  use_project_shader_cache();
  CLI::App app{"gooch: the SIGGRAPH 98 non-photorealistic lighting models, rendered headless and checked"};
  app.require_subcommand(1);
  app.footer(cli::exit_code_help());
  app.set_version_flag("--version", std::string("gooch ") + GOOCH_VERSION);

  std::map<CLI::App*, cli::Run> runs;
  const auto add = [&](cli::Run (*make)(CLI::App&), const char* name, const char* help) {
    CLI::App* sub = app.add_subcommand(name, help);
    sub->footer(cli::exit_code_help());
    runs[sub] = make(*sub);
  };
  add(&cli::add_info_command, "info", "Describe the GL backend, device, context and limits");
  add(&cli::add_figures_command, "figures", "The main job: render the paper's comparison figures as labelled sheets");
  add(&cli::add_render_command, "render", "Render every case of a suite to an image");
  add(&cli::add_check_command, "check", "Render every case and compare it with its reference; write reports");
  add(&cli::add_bless_command, "bless", "Write reference images of new and failing cases (all with --all), atomically");
  add(&cli::add_review_command, "review",
      "Serve a check's report on 127.0.0.1 to review it and accept its images as baselines (as bless --from)");
  add(&cli::add_compare_command, "compare",
      "Compare two images (PNG, EXR, TIFF, ...) by a suite's pass rule: exit 0 pass, 1 warn, 2 fail, 6 unreadable "
      "or sizes differ");
  add(&cli::add_truth_command, "truth", "Write the double-precision ground truth of each case (EXR), without GL");
  add(&cli::add_bench_command, "bench", "Time each quality knob of the cases against floors and the ground truth; plot");
  add(&cli::add_report_command, "report", "Work with results files (merge shards)");
  add(&cli::add_stress_command, "stress", "Numerical stress: lighting models on degenerate inputs, extreme geometry (exit 0 pass, 2 fail)");
  add(&cli::add_shader_info_command, "shader-info",
      "Compile your own vertex and fragment shaders (with their includes) and list their active attributes, "
      "uniforms and outputs, for a suite's bindings");
  add(&cli::add_mesh_info_command, "mesh-info",
      "Describe a mesh file as gooch imports it: triangles, vertices before and after the weld, edges, closed or "
      "open, winding, bounds, the normals used and why, warnings, import time");
  add(&cli::add_sample_command, "sample", "Render the sample scene (a Lambert sphere) to an image");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return int(ExitCode::usage);
  }
  for (auto& [sub, run] : runs) {
    if (!sub->parsed()) continue;
    return cli::run_reporting_errors(sub->get_name(), run);
  }
  return int(ExitCode::usage);
}

namespace gooch::cli {

int run_reporting_errors(const std::string& command, const Run& run) {
  try {
    return run();
  } catch (const Error& e) {
    std::fprintf(stderr, "gooch %s: error: %s\n", command.c_str(), e.what());
    return int(e.code());
  } catch (const std::filesystem::filesystem_error& e) {
    // Paths from the user are resolved through harness/core (files.h,
    // paths.h), which name them in gooch::Error; a std::filesystem call
    // that still fails on one (a symbolic link loop, permission denied, a
    // name too long, a removed working folder) is the user's input, not a
    // bug: exit 6, naming the path.
    std::fprintf(stderr, "gooch %s: error: %s: %s\n", command.c_str(), e.path1().c_str(),
                 e.code().message().c_str());
    return int(ExitCode::input);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "gooch %s: error: out of memory\n", command.c_str());
    return int(ExitCode::unsupported);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gooch %s: internal error: %s\n", command.c_str(), e.what());
    return int(ExitCode::internal);
  }
}

}  // namespace gooch::cli
