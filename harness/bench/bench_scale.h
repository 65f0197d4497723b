#pragma once
// `gooch bench --scale`: how a case's cost grows with its size, so that a
// change in how cost grows (a quadratic step in mesh preparation, a per-case
// cost that creeps up) shows at a glance. Three sweeps around one case:
// - triangles: the case drawn on icospheres of 5 to 9 subdivisions (20k to
//   5.2M triangles; a suite accepts 8, 1.3M, so the sweep builds them through
//   the generator, models::make_procedural_past_suite_levels), with the
//   case's own lighting, edges, samples and a 512x512 target; the frame
//   includes per-view silhouettes and line setup where the case draws lines;
// - pixels: the case's own mesh at 256^2 to 4096^2;
// - cases: a suite of N copies of the case (1 to 32) through run_suite in
//   render mode, whole (render, encode, write), in one process;
// each point the median and minimum of `repeat` runs after a warm-up, the
// points of a sweep interleaved round by round (time_frames_interleaved).
// For each sweep, the slope of log(time) against log(size) by least squares
// (1 is linear; fixed costs pull it under 1 at the small end).

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/runner/case_renderer.h"
#include "harness/suite/case_spec.h"

namespace gooch::bench {

struct ScaleOptions {
  int repeat = 5;                       // timed runs a point, >= 5
  bool quick = false;                   // tiny sizes, two points a sweep (tests)
  std::filesystem::path work_dir;       // the cases sweep's renders (created, then removed)
  std::FILE* console = nullptr;         // one line a point, or nothing
};

struct ScalePoint {
  std::string sweep;   // "triangles", "pixels" or "cases"
  double size = 0;     // triangles, pixels (width x height) or cases
  double median_ms = 0, min_ms = 0;
};

// log10(time) = slope * log10(size) + intercept, least squares over the
// points of one sweep (medians); NaN slope with fewer than two sizes.
struct ScaleFit {
  double slope = 0, intercept = 0;
};
ScaleFit fit_log_log(const std::vector<ScalePoint>& points, const std::string& sweep);

// The icosphere subdivisions of the triangle sweep: 5 to 9, or 1 and 2 quick.
const std::vector<int>& triangle_levels(bool quick);

// The sweeps' names, in order.
const std::vector<std::string>& scale_sweeps();

// Sweeps `swept`, a case of `suite` (the cases sweep copies it into suites
// named after `suite`). Throws gooch::Error: ExitCode::usage for repeat < 5.
std::vector<ScalePoint> run_scale(const suite::Suite& suite, const suite::CaseSpec& swept,
                                  runner::GlCaseRenderer& renderer, const ScaleOptions& options);

}  // namespace gooch::bench
