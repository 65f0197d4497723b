#pragma once
// Runs a suite: `render` writes one image per case, `check` compares every
// case with its reference and writes the reports, `bless` rewrites the
// references of new and failing cases (all with --all), atomically, with a
// provenance file beside each. One process, one GL context, for the whole
// suite; the comparison and file writes of each case run on a worker thread
// while GL renders the next, and check's references are read and decoded
// ahead on another (RunOptions::pipeline).
//
// Baselines per renderer (renderer_key.h): check judges each case against
// the most specific baseline kept for the running renderer's key, with the
// case's keyed tolerance where one matches, and every report names the
// baseline used.
//
// check never writes into the suite's folder: its images and reports go to
// RunOptions::out_dir.
//
// Every file goes through write_file_atomically (harness/core/files.h). A
// case that cannot be rendered or compared is that case's error (exit 4); a
// file that cannot be written ends the run: run_suite throws that
// gooch::Error(ExitCode::output) (exit 7), naming the file and the OS error,
// after the cases before it were reported.

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "harness/report/junit.h"
#include "harness/report/results.h"
#include "harness/runner/case_renderer.h"
#include "harness/suite/case_spec.h"
#include "harness/suite/shard_plan.h"

namespace gooch::runner {

class ReferencePrefetch;

enum class Mode { render, check, bless };

// What `render` writes: PNG for rgba8 targets and EXR for float ones
// (`automatic`), or one format for every case. EXR holds what GL read back
// bit for bit (half for rgba16f, float otherwise); PNG holds 8 bits.
enum class RenderFormat { automatic, png, exr };

struct RunOptions {
  Mode mode = Mode::check;
  std::string case_glob;                // comma-separated globs; empty: all
  int shard_index = 1, shard_count = 1;  // --shard I/N
  // --durations FILE: recorded milliseconds by case name, which cut the
  // shards by time (harness/suite/shard_plan.h); nullopt: by count.
  std::optional<std::map<std::string, double>> shard_durations;
  std::filesystem::path out_dir;        // images and reports
  bool bless_all = false;               // bless: rewrite passing cases too
  // bless --for-renderer [KEY]: write each case's baseline for this renderer
  // key (the running renderer's key or the first fields of it; "" the whole
  // key) beside the default reference, never the default or another key's;
  // a case that passes against the baseline check would pick is kept.
  // nullopt: a plain bless, which writes the default references.
  std::optional<std::string> bless_for_renderer;
  // check --retries N: a failing case is rendered and compared again, up to
  // N times, in the same context (GL state is set per case, and llvmpipe
  // renders a case bit for bit alike every time), after the other cases;
  // `flaky` when a retry's verdict is not a failure (its first, failing
  // images stay in the report), still `fail` when every attempt fails.
  int retries = 0;
  // Test-only hooks (the hidden options --test-crash-case and
  // --test-flaky-case; README, "Test-only options"): SIGSEGV raised inside
  // that case's render; that case's first render altered (a magenta block),
  // its retries not.
  std::string test_crash_case, test_flaky_case;
  // Only these cases (exact names) of those the globs and shard select: the
  // children of an isolated run (isolated_run.h). Empty: all of them.
  std::vector<std::string> only_cases;
  // Called on the rendering thread as a case starts (also for each retry)
  // and when its result is final, in case order.
  std::function<void(const std::string& case_name)> on_case_start;
  std::function<void(const report::CaseResult&)> on_case_result;
  bool write_all_images = false;        // check: write the actual image of passing cases too
  bool explain = false;                 // print each case's render plan
  bool against_truth = false;           // check: judge with each case's truth_tolerance
  // check --incremental: skip cases whose inputs (case_hash.h) and reference
  // bytes are unchanged since they last passed, reported as `unchanged`; the
  // state lives in out_dir/incremental.json. force renders every case anyway.
  bool incremental = false;
  bool force = false;
  // check --images DIR: judge the images another program rendered instead
  // of rendering, one a case, named as `gooch render` names its outputs
  // (DIR/<case>.png, or DIR/<case>.exr); a missing, ambiguous or unreadable
  // image is that case's error (exit 4), the other cases are judged.
  std::filesystem::path images_dir;
  // check --images --renderer-key KEY: the key the images were rendered
  // under, so that keyed baselines judge them; empty: each image's own, from
  // the provenance file `gooch render` writes beside it
  // (<case>.provenance.json), else none (the default references judge it).
  std::string images_renderer_key;
  RenderFormat render_format = RenderFormat::automatic;  // render: the files written
  // Each case's finishing (compare, bless or write) on a worker thread while
  // the next cases render, and check's stored references read ahead on
  // another (reference_prefetch.h). false: everything on the calling
  // thread, case by case, with the same results (tested).
  bool pipeline = true;
  // check: the references of run_cases(suite, options), already being read
  // (the CLI starts it before the GL context); null, or another list of
  // cases: run_suite reads them ahead itself (not with --incremental).
  ReferencePrefetch* prefetch = nullptr;
  std::FILE* console = stdout;
  // check --against truth: the truth's region map of a case
  // (render_case_regions, case_truth.h), for the failure message to say
  // where the failing pixels lie; empty: no regions.
  std::function<ImageF(const suite::CaseSpec&)> regions;
};

// Where a check --against truth gets its expected image (the ground-truth
// renderer); without against_truth a check compares with each case's stored
// reference file, read once (reference_prefetch.h), and `references` is
// not called. Returns false when there is none (missing reference).
using ReferenceSource = std::function<bool(const suite::CaseSpec&, ImageF& out, std::string& label)>;
ReferenceSource stored_references();

report::RunResults run_suite(const suite::Suite& suite, GlCaseRenderer& renderer, const RunOptions& options,
                             const ReferenceSource& references = stored_references());

// The cases a run covers: the --case globs, then the shard.
std::vector<const suite::CaseSpec*> run_cases(const suite::Suite& suite, const RunOptions& options);
// The plan that cuts the cases the --case globs select into the run's shards.
suite::ShardPlan run_shard_plan(const suite::Suite& suite, const RunOptions& options);

// Writes results.json, junit.xml and index.html into options.out_dir.
void write_reports(const report::RunResults& results, const std::filesystem::path& out_dir,
                   const report::JunitOptions& junit = {});

}  // namespace gooch::runner
