#pragma once
// `gooch bench`: what each quality knob of a case costs and what it buys.
// Around each case (at a fixed base resolution) one knob at a time is swept:
// resolution, MSAA samples, tessellation level (procedural models), per-vertex
// against per-pixel shading of the SIG98 section 6 two-light approximation,
// that approximation against the exact cool-to-warm model (SIG98 eq. 3), the
// colour target's format, the edge lines (ITI section 3) on or off, and how
// silhouettes are found (`silhouettes`: the exact per-view extraction drawn as
// capsules, harness/render/line_pass.h, against ITI's real-time back-face
// methods, harness/render/backface_silhouette_pass.h).
//
// Each configuration gets
// - the time of a frame (GlCaseRenderer::render: clear, passes, resolve and
//   readback, which waits for the GPU), median and minimum of `repeat` runs
//   after one warm-up run (shader compiles and target allocation stay out);
// - two floors measured the same way on the same target spec: the same mesh
//   drawn with a constant-colour shader (harness/bench/constant.frag) in as
//   many surface passes as the case draws, with the same depth test and
//   blend (two for the two-light approximation's highlight pass), and a
//   frame that only clears and reads back;
// - its error against the ground truth (harness/runner/case_truth.h) of the
//   case at that resolution: RMS, maximum and mean FLIP. The truth is computed
//   once per (case, resolution) from the case's own model and lines on the
//   finest mesh of the tessellation sweep (the analytic sphere for spheres
//   drawn without lines: a mesh's silhouette lines dip inside the exact
//   sphere, whose depth would hide them), so tessellation error shows, and it does not change with MSAA, format or
//   the two-light knobs, whose error is exactly what they cost. "lines off" is
//   measured against the truth with lines: the error is what dropping them
//   loses. The truth always draws exact silhouettes, so a silhouette method's
//   error is what it gets wrong;
// - for configurations with lines, the line coverage error
//   (compare/line_coverage.h): the coverage of its lines (its image against
//   its own render without lines) against the truth's (the truth with and
//   without its exact lines), as missed and extra pixels' worth of line over
//   the truth's.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "harness/runner/case_renderer.h"
#include "harness/suite/case_spec.h"

namespace gooch::bench {

struct BenchOptions {
  std::string case_glob;                     // comma-separated globs; empty: every case
  int repeat = 7;                            // timed runs a configuration, >= 5
  bool quick = false;                        // tiny resolutions and two values a knob (tests)
  std::vector<std::string> knobs;            // only these knobs (knob_names()); empty: every knob
  int truth_spp = 16;                        // ground truth samples a pixel (a square)
  std::filesystem::path truth_cache_dir;     // empty: no cache
  std::FILE* console = nullptr;              // one line per configuration, or nothing
};

// One point of a sweep: the case as rendered, and which knob made it.
struct Configuration {
  std::string case_name, knob, value;
  suite::CaseSpec spec;
};

// The sweep of one case: every knob that applies to it, one at a time around
// the base configuration (the case at the base resolution). Procedural models
// only get the tessellation knob; two_light and gooch cases get the shading
// and model knobs; cases with lines get the lines knob.
std::vector<Configuration> sweep_case(const suite::CaseSpec& spec, bool quick);

// Every knob's name, in sweep order.
const std::vector<std::string>& knob_names();

// The resolution every knob but resolution is measured at.
int base_resolution(bool quick);
// The finest tessellation level of the sweep; the truth mesh uses the finer
// of it and the case's own level.
int truth_tessellation(bool quick);

// Frame times in milliseconds.
struct Timing {
  double median_ms = 0, min_ms = 0;
};
// Median (mean of the middle two for an even count) and minimum; both 0 when empty.
Timing summarize_times(std::vector<double> times_ms);
// Runs each of several frames once to warm up, then `repeat` rounds, timing
// each frame with a steady clock, interleaved: each warms up once, then
// every round runs each frame in turn, so that drift in the machine's load or
// clock over a measurement reaches all of them alike and their ratios (a
// configuration against its floors) stay fair. One Timing a frame, in order.
std::vector<Timing> time_frames_interleaved(const std::vector<std::function<void()>>& frames, int repeat);
// Throws gooch::Error(ExitCode::usage) for fewer than 5 timed runs: the
// median and minimum of fewer say little. `per` is what one set of runs
// times ("a configuration", "a point").
void require_repeat(int repeat, const std::string& per);

struct BenchRow {
  // The frame's median over the constant-colour floor's: what the lighting
  // model, and the line pass if any, cost on top of the same geometry and
  // target. 0 when the floor was not measured.
  double shading_cost() const { return floor_constant_ms > 0 ? median_ms / floor_constant_ms : 0.0; }

  std::string case_name, knob, value;
  int width = 0, height = 0, samples = 1;
  std::string format;       // rgba8 | rgba16f | rgba32f
  int tessellation = 0;     // 0: not a procedural model
  bool per_vertex = false;
  std::string model;
  bool lines = false;
  std::string silhouettes;  // the silhouette method when silhouettes are drawn, else empty
  double median_ms = 0, min_ms = 0;
  double floor_constant_ms = 0, floor_constant_min_ms = 0, floor_clear_ms = 0;
  double rms = 0, max_error = 0, flip_mean = 0;
  // Line coverage against the truth's exact lines (missed + extra, over the
  // truth's line pixels); NaN without lines.
  double line_coverage_error = NAN, line_missed = NAN, line_extra = NAN;
  // On the case's Pareto front of (median_ms, rms) / (median_ms, flip_mean).
  bool pareto_rms = false, pareto_flip = false;
};

// Renders and measures every configuration of the selected cases (knob
// values shared by several knobs are measured once). Throws gooch::Error:
// ExitCode::usage for repeat < 5 or no case matching the glob.
std::vector<BenchRow> run_bench(const suite::Suite& suite, runner::GlCaseRenderer& renderer,
                                const BenchOptions& options);

}  // namespace gooch::bench
