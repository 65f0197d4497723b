// gooch bench: the cost and error of each quality knob (harness/bench/bench.h).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "harness/bench/bench.h"
#include "harness/bench/bench_output.h"
#include "harness/bench/bench_scale.h"
#include "harness/cli/commands.h"
#include "harness/runner/case_renderer.h"
#include "harness/runner/case_truth.h"
#include "harness/suite/suite_file.h"

namespace gooch::cli {

namespace fs = std::filesystem;

Run add_bench_command(CLI::App& app) {
  struct Options {
    gl::ContextOptions context;
    std::string suite, out;
    bench::BenchOptions bench;
    suite::LoadOptions load;
    bool scale = false;
  };
  auto o = std::make_shared<Options>();
  add_context_options(app, o->context);
  app.add_option("suite", o->suite, "suite.toml, or the folder that holds it")->required();
  app.add_option("--case", o->bench.case_glob, "only cases whose names match these globs (comma-separated)");
  app.add_option("--repeat", o->bench.repeat, "timed runs a configuration, after one warm-up run")
      ->check(whole_number(5, 100000))
      ->capture_default_str();
  app.add_option("--out", o->out, "folder for bench.csv, bench.json, bench.png and index.html (default out/bench/<suite>)");
  app.add_flag("--quick", o->bench.quick, "tiny resolutions and two values a knob (for tests)");
  app.add_flag("--scale", o->scale,
               "instead of the knobs: time against size for the first case (--case), triangles 20k-5.2M, pixels "
               "256^2-4096^2, 1-32 cases a suite; scale.csv, scale.json and scale.png (log-log, fitted slopes)");
  add_read_outside_suite_option(app, o->load);
  app.add_option("--knobs", o->bench.knobs,
                 "only these knobs (comma-separated): resolution, msaa, tessellation, shading, model, format, lines, "
                 "silhouettes")
      ->delimiter(',');
  app.add_option("--truth-spp", o->bench.truth_spp, "ground-truth samples a pixel (a square: 4, 9, 16, 36, ...)")
      ->check(perfect_square())
      ->capture_default_str();
  return [o]() {
    const suite::Suite s = suite::load_suite(o->suite, o->load);
    // Selected once, before a context is made: --scale sweeps the first.
    const std::vector<const suite::CaseSpec*> cases = suite::require_cases(s, o->bench.case_glob);
    runner::check_truth_caps("--truth-spp", o->bench.truth_spp, cases);
    const fs::path out = output_folder(s, o->out, "bench");
    bench::BenchOptions options = o->bench;
    options.truth_cache_dir = truth_cache_folder(s, "bench");
    options.console = stdout;
    auto ctx = gl::create_context(o->context);
    runner::GlCaseRenderer renderer(*ctx);
    renderer.set_mesh_cache(mesh_cache_folder(s, "bench"));
    if (o->scale) {
      bench::ScaleOptions scale;
      scale.repeat = o->bench.repeat;
      scale.quick = o->bench.quick;
      scale.work_dir = out / "scale-renders";
      scale.console = stdout;
      std::printf("bench --scale: %s on %s, %d timed runs a point\n", s.name.c_str(),
                  ctx->info().gl_renderer.c_str(), scale.repeat);
      const std::vector<bench::ScalePoint> points = bench::run_scale(s, *cases.front(), renderer, scale);
      const bench::ScaleFiles files = bench::write_scale_outputs(points, s.name, cases.front()->name, out);
      for (const std::string& sweep : bench::scale_sweeps()) {
        std::printf("bench --scale: %-9s slope %.3f (log-log least squares)\n", sweep.c_str(),
                    bench::fit_log_log(points, sweep).slope);
      }
      std::printf("  %s\n  %s\n  %s\n", files.csv.string().c_str(), files.json.string().c_str(),
                  files.plot.string().c_str());
      return 0;
    }
    std::printf("bench: %s on %s, %d timed runs a configuration\n", s.name.c_str(), ctx->info().gl_renderer.c_str(),
                options.repeat);
    const std::vector<bench::BenchRow> rows = bench::run_bench(s, renderer, options);
    const bench::OutputFiles files = bench::write_bench_outputs(rows, s.name, out);
    std::printf("bench: %zu configurations\n  %s\n  %s\n  %s\n  %s\n", rows.size(), files.csv.string().c_str(),
                files.json.string().c_str(), files.plot.string().c_str(), files.index.string().c_str());
    if (!files.line_plot.empty()) std::printf("  %s\n", files.line_plot.string().c_str());
    return 0;
  };
}

}  // namespace gooch::cli
