#include "harness/bench/bench_scale.h"

#include <cmath>
#include <functional>
#include <limits>

#include "harness/bench/bench.h"
#include "harness/runner/suite_runner.h"
#include "models/procedural.h"

namespace gooch::bench {

namespace fs = std::filesystem;

const std::vector<std::string>& scale_sweeps() {
  static const std::vector<std::string> names{"triangles", "pixels", "cases"};
  return names;
}

ScaleFit fit_log_log(const std::vector<ScalePoint>& points, const std::string& sweep) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const ScalePoint& p : points) {
    if (p.sweep != sweep || !(p.size > 0) || !(p.median_ms > 0)) continue;
    const double x = std::log10(p.size), y = std::log10(p.median_ms);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double d = n * sxx - sx * sx;
  if (n < 2 || d <= 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double slope = (n * sxy - sx * sy) / d;
  return {slope, (sy - slope * sx) / n};
}

const std::vector<int>& triangle_levels(bool quick) {
  static const std::vector<int> full{5, 6, 7, 8, 9}, small{1, 2};
  return quick ? small : full;
}

namespace {

void set_size(suite::CaseSpec& spec, int size) {
  spec.width = size;
  spec.height = size;
}

// Times each frame interleaved (bench.h) and adds a point a frame.
void measure(const std::string& sweep, const std::vector<double>& sizes,
             const std::vector<std::function<void()>>& frames, int repeat, std::FILE* console,
             std::vector<ScalePoint>& out) {
  const std::vector<Timing> t = time_frames_interleaved(frames, repeat);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    out.push_back({sweep, sizes[i], t[i].median_ms, t[i].min_ms});
    if (console) {
      std::fprintf(console, "scale %-10s %12.0f  %10.3f ms (min %10.3f)\n", sweep.c_str(), sizes[i], t[i].median_ms,
                   t[i].min_ms);
      std::fflush(console);
    }
  }
}

}  // namespace

std::vector<ScalePoint> run_scale(const suite::Suite& suite, const suite::CaseSpec& swept,
                                  runner::GlCaseRenderer& renderer, const ScaleOptions& options) {
  require_repeat(options.repeat, "a point");
  suite::CaseSpec base = swept;
  set_size(base, options.quick ? 32 : 512);
  renderer.context().make_current();
  std::vector<ScalePoint> points;

  {  // triangles: icospheres, 20 * 4^L triangles
    std::vector<double> sizes;
    std::vector<std::function<void()>> frames;
    for (int level : triangle_levels(options.quick)) {
      suite::CaseSpec s = base;
      s.model = suite::ModelSpec{};
      s.model.procedural = "icosphere";
      s.model.tessellation = level;
      // Built by the generator itself, past the 8 subdivisions a suite
      // accepts (its parse-time limit stays), and handed to the renderer;
      // every level the same way, so the quick sweep takes this path too.
      models::ProceduralParams params;
      params.level = level;
      const models::Mesh& mesh =
          renderer.adopt_mesh(s.model, models::make_procedural_past_suite_levels("icosphere", params));
      sizes.push_back(double(mesh.triangle_count()));
      frames.push_back([&renderer, s] { renderer.render(s); });
    }
    measure("triangles", sizes, frames, options.repeat, options.console, points);
  }
  {  // pixels
    std::vector<double> sizes;
    std::vector<std::function<void()>> frames;
    for (int size : options.quick ? std::vector<int>{16, 32} : std::vector<int>{256, 512, 1024, 2048, 4096}) {
      suite::CaseSpec s = base;
      set_size(s, size);
      sizes.push_back(double(size) * double(size));
      frames.push_back([&renderer, s] { renderer.render(s); });
    }
    measure("pixels", sizes, frames, options.repeat, options.console, points);
  }
  {  // cases: N copies through the whole runner, rendered and written
    std::vector<double> sizes;
    std::vector<std::function<void()>> frames;
    std::vector<suite::Suite> suites;
    const std::vector<int> counts = options.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 4, 8, 16, 32};
    suites.reserve(counts.size());
    for (int n : counts) {
      suite::Suite copies;
      copies.name = suite.name + "-x" + std::to_string(n);
      copies.dir = suite.dir;
      copies.file = suite.file;
      for (int i = 0; i < n; ++i) {
        suite::CaseSpec c = base;
        c.name = base.name + "-" + std::to_string(i);
        copies.cases.push_back(c);
      }
      suites.push_back(std::move(copies));
    }
    for (std::size_t k = 0; k < counts.size(); ++k) {
      sizes.push_back(double(counts[k]));
      const suite::Suite& copies = suites[k];
      const fs::path out = options.work_dir / ("cases-" + std::to_string(counts[k]));
      frames.push_back([&renderer, &copies, out] {
        runner::RunOptions run;
        run.mode = runner::Mode::render;
        run.out_dir = out;
        std::FILE* quiet = std::tmpfile();
        run.console = quiet ? quiet : stderr;
        try {
          runner::run_suite(copies, renderer, run);
        } catch (...) {
          if (quiet) std::fclose(quiet);
          throw;
        }
        if (quiet) std::fclose(quiet);
      });
    }
    measure("cases", sizes, frames, options.repeat, options.console, points);
    std::error_code ec;
    fs::remove_all(options.work_dir, ec);  // the renders were only timed
  }
  return points;
}

}  // namespace gooch::bench
