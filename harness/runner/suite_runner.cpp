#include "harness/runner/suite_runner.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <set>
#include <ctime>
#include <fstream>
#include <condition_variable>
#include <deque>
#include <future>
#include <map>
#include <optional>
#include <thread>

#include "harness/accept/manifest.h"
#include "harness/compare/flip.h"
#include "harness/compare/image_compare.h"
#include "harness/core/crash_guard.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/core/printf_text.h"
#include "harness/core/profile.h"
#include "harness/image_io/image_io.h"
#include "harness/report/console.h"
#include "harness/report/html_report.h"
#include "harness/report/json_results.h"
#include "harness/report/junit.h"
#include "harness/runner/case_hash.h"
#include "harness/runner/case_truth.h"
#include "harness/runner/provenance.h"
#include "harness/runner/reference_prefetch.h"
#include "harness/runner/renderer_key.h"
#include "harness/suite/suite_file.h"

namespace gooch::runner {

namespace fs = std::filesystem;

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}


void ensure_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(ExitCode::output, dir.string() + ": cannot create directory: " + ec.message());
}

WriteOptions report_png() {
  WriteOptions o;
  o.png_compression = 1;  // reports favour speed: level 1 is ~3x faster than 6 (zlib)
  return o;
}

// The stored reference's size from its header, without decoding a pixel:
// when it differs from the case's, the comparison's size mismatch (a 261 KB
// PNG can declare 16384x16384, which would be decoded first otherwise).
// nullopt when the sizes agree.
std::optional<compare::CompareResults> header_size_mismatch(const suite::CaseSpec& spec, const ImageFileInfo& h) {
  if (h.width == spec.width && h.height == spec.height) return std::nullopt;
  compare::CompareResults r;
  r.width = spec.width;
  r.height = spec.height;
  r.size_mismatch = true;
  r.message = "actual " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " vs reference " +
              std::to_string(h.width) + "x" + std::to_string(h.height) + " (from its header; not decoded)";
  return r;
}
std::optional<compare::CompareResults> header_size_mismatch(const suite::CaseSpec& spec) {
  const profile::Scope timed(profile::Stage::reference_decode);  // the header only
  return header_size_mismatch(spec, read_image_info(spec.reference.string()));
}

// Written into every image of a case: how its values are to be read.
std::string colour_note(const suite::CaseSpec& spec) {
  return spec.srgb_output ? "linear shading, sRGB-encoded output"
                          : "display values, no transfer function (as SIG98 shades)";
}

// The actual image of a case, as the report shows it (images/<stem>.actual.png);
// for a case a reviewer may accept (result.manifest, accept/manifest.h) written
// as its baseline would hold it, hashed, and named in the manifest.
void write_actual(const suite::CaseSpec& spec, const ImageF& actual, const Provenance& provenance,
                  const RunOptions& options, DurableBatch* batch, report::CaseResult& result) {
  const std::string display = "images/" + file_stem(spec.name) + ".actual.png";
  std::string candidate;
  if (result.manifest && accept::acceptable_status(result.status) && writable_image_path(spec.reference.string())) {
    std::map<std::string, std::string> metadata = {{"gooch:case", spec.name},
                                                   {"gooch:colour", colour_note(spec)},
                                                   {"gooch:renderer", provenance.gl_renderer},
                                                   {"gooch:renderer-key", result.manifest->renderer_key}};
    std::erase_if(metadata, [](const auto& kv) { return kv.second.empty(); });  // PNG text holds no empty value
    candidate = accept::write_candidate(spec, actual, options.out_dir, metadata, batch, *result.manifest);
  }
  if (candidate != display) write_image((options.out_dir / display).string(), actual, report_png(), batch);
  result.images["actual"] = display;
}

// Compares one rendered case against its expected image and writes the
// images the report shows, into `batch` (durable when run_suite commits it,
// before it returns). Runs on the worker thread; what it throws becomes the
// case's result in as_case_result.
// `stored`: the case's stored reference, read once (reference_prefetch.h);
// null against the truth, whose image `references` makes.
void check_case(const suite::CaseSpec& spec, const ImageF& actual, StoredReference* stored,
                const ReferenceSource& references, const RunOptions& options, const Provenance& provenance,
                DurableBatch* batch, report::CaseResult& result) {
  const profile::Scope timed(profile::Stage::compare);  // what no inner stage (decode, encode, write) takes
  const fs::path images = options.out_dir / "images";
  const std::string stem = file_stem(spec.name);
  ImageF expected;
  std::string label;
  if (stored && stored->exists) {
    // The stored reference (the truth is made at the case's size).
    complete(*stored, spec);
    if (auto mismatch = header_size_mismatch(spec, stored->info)) {
      std::string why;
      result.status = report::to_status(compare::judge(*mismatch, spec.tolerance, &why));
      result.message = why;
      result.metrics = *mismatch;
      write_actual(spec, actual, provenance, options, batch, result);
      return;
    }
  }
  const bool found = stored ? stored->exists : references(spec, expected, label);
  if (stored) {
    label = spec.reference.string();
    expected = std::move(stored->image);
  }
  if (!found) {
    result.status = Status::missing_reference;
    result.message = "no reference image: " + label + " (run gooch bless to create it)";
    write_actual(spec, actual, provenance, options, batch, result);
    return;
  }
  ImageF flip_map;
  const compare::Tolerance& tolerance = options.against_truth ? spec.truth_tolerance : spec.tolerance;
  // Against the truth, a user's shader also gets FLIP's heatmap beside the
  // difference: where it departs from the model, weighted as people see it.
  const bool want_flip = tolerance.wants_flip() || (options.against_truth && spec.shader.has_value());
  const compare::CompareResults metrics =
      compare::compare_images(actual, expected, tolerance, want_flip ? &flip_map : nullptr);
  std::string why;
  result.status = report::to_status(compare::judge(metrics, tolerance, &why));
  result.message = why;
  result.metrics = metrics;
  // The reference is shown for every case: copy it (no re-encode) when it
  // is a file, else encode it.
  const fs::path ref_copy = images / (stem + ".reference.png");
  if (stored && spec.reference.extension() == ".png") {
    write_file_atomically(ref_copy, stored->bytes, batch);  // the bytes compared, read once
  } else if (label == spec.reference.string() && spec.reference.extension() == ".png") {
    write_file_atomically(ref_copy, read_input_file(spec.reference, kMaxImageFileBytes, "reference image"), batch);
  } else {
    write_image(ref_copy.string(), expected, report_png(), batch);
  }
  result.images["reference"] = "images/" + stem + ".reference.png";
  const bool failed = result.status != Status::pass;
  if (failed || options.write_all_images) write_actual(spec, actual, provenance, options, batch, result);
  if (failed && !metrics.size_mismatch) {
    write_image((images / (stem + ".diff.png")).string(), compare::difference_image(actual, expected),
                report_png(), batch);
    const ImageF mask = compare::error_mask(actual, expected, tolerance);
    write_image((images / (stem + ".mask.png")).string(), mask, report_png(), batch);
    result.images["diff"] = "images/" + stem + ".diff.png";
    result.images["mask"] = "images/" + stem + ".mask.png";
    if (options.regions) {
      // Where the failing pixels lie by what the truth knows of them.
      const ImageF regions = options.regions(spec);
      if (const std::string where = failing_regions(regions, mask, actual, expected); !where.empty()) {
        result.message += (result.message.empty() ? "" : "; ") + where;
      }
      write_image((images / (stem + ".regions.png")).string(), region_colours(regions), report_png(), batch);
      result.images["regions"] = "images/" + stem + ".regions.png";
    }
  }
  if (want_flip && !flip_map.empty() && (failed || options.write_all_images)) {
    write_image((images / (stem + ".flip.png")).string(), compare::magma(flip_map), report_png(), batch);
    result.images["flip"] = "images/" + stem + ".flip.png";
  }
}


// Writes `actual` as the case's reference and its provenance, unless the
// old reference still passes (and --all was not given). Runs on the worker
// thread; what it throws becomes the case's result in as_case_result.
//
// `spec.reference` is the baseline judged against and `target` the file
// written: the same for a plain bless; with --for-renderer the keyed file,
// judged against the baseline check would pick for that key.
void bless_case(const suite::Suite& suite, const suite::CaseSpec& spec, const fs::path& target, const ImageF& actual,
                const RunOptions& options, const Provenance& provenance, report::CaseResult& result) {
  const profile::Scope timed(profile::Stage::compare);
  std::string before = "new";
  if (input_exists(spec.reference)) {
    try {
      // A size the header already gives away is a failing comparison, found
      // without decoding the old reference.
      const std::optional<compare::CompareResults> mismatch = header_size_mismatch(spec);
      const compare::CompareResults m = mismatch ? *mismatch : [&] {
        const ImageF old = [&] {
          const profile::Scope decoding(profile::Stage::reference_decode);
          return read_image(spec.reference.string());
        }();
        return compare::compare_images(actual, old, spec.tolerance);
      }();
      const compare::Verdict s = compare::judge(m, spec.tolerance);
      result.metrics = m;
      if (s == compare::Verdict::pass && !options.bless_all) {
        result.status = Status::pass;
        result.message = target == spec.reference
                             ? "kept: within tolerance of the reference"
                             : "kept: within tolerance of " + spec.reference.filename().string() +
                                   ", no keyed baseline needed";
        return;
      }
      before = m.size_mismatch ? "was failing: " + m.message
                               : printf_text("%s: rms %.5f, max %.4f, %zu pixels over threshold",
                                             s == compare::Verdict::pass ? "rewritten (--all)" : "was failing", m.rms,
                                             m.max_error, m.count_fail);
    } catch (const Error& e) {
      before = std::string("old reference unreadable: ") + e.what();
    }
  }
  ensure_dir(target.parent_path());
  fs::path prov_path = target;
  prov_path.replace_extension(".provenance.json");
  // Checked again right before the writes: a symbolic link swapped in since
  // the suite was read cannot lead bless out of the suite's folder.
  require_inside(target, suite.dir, "bless");
  require_inside(prov_path, suite.dir, "bless");
  WriteOptions w;
  w.metadata["gooch:case"] = spec.name;
  w.metadata["gooch:colour"] = colour_note(spec);
  w.metadata["gooch:renderer"] = provenance.gl_renderer;
  w.metadata["gooch:renderer-key"] = provenance.renderer_key;
  const WriteOptions exact = accept::exact_write_options(spec, target.extension().string());
  w.depth = exact.depth;
  write_image(target.string(), actual, w);  // atomic: temporary file, then rename
  nlohmann::json prov = to_json(provenance);
  prov["case"] = spec.name;
  prov["reference"] = target.filename().string();
  if (options.bless_for_renderer) prov["for_renderer_key"] = result.baseline_key;
  prov["parameters"] = spec.describe();
  write_text_atomically(prov_path, prov.dump(2) + "\n");
  result.status = Status::pass;
  result.message = target == spec.reference
                       ? "blessed (" + before + ")"
                       : "blessed " + target.filename().string() + " (" + before +
                             (before == "new" ? "" : ", against " + spec.reference.filename().string()) + ")";
}

// render: writes the case's image into the output folder. Runs on the
// worker thread; what it throws becomes the case's result in as_case_result.
void write_render(const suite::CaseSpec& spec, const ImageF& image, const RunOptions& options,
                  const Provenance& provenance, report::CaseResult& result) {
  const bool exr = options.render_format == RenderFormat::exr ||
                   (options.render_format == RenderFormat::automatic &&
                    spec.color_format != scene::ColorFormat::rgba8);
  const char* suffix = exr ? ".exr" : ".png";
  const std::string path = output_file(options.out_dir, spec.name, suffix).string();
  WriteOptions w = accept::exact_write_options(spec, suffix);
  w.metadata["gooch:case"] = spec.name;
  w.metadata["gooch:colour"] = colour_note(spec);
  write_image(path, image, w);
  // What rendered it, for check --images to pick the keyed baselines of its renderer key.
  nlohmann::json prov = to_json(provenance);
  prov["case"] = spec.name;
  prov["image"] = file_stem(spec.name) + suffix;
  write_text_atomically(output_file(options.out_dir, spec.name, ".provenance.json"), prov.dump(2) + "\n");
  result.images["actual"] = file_stem(spec.name) + suffix;
  result.message = "wrote " + path;
}

// check --images: the image another program rendered for `spec`.
ImageF read_case_image(const fs::path& dir, const suite::CaseSpec& spec) {
  const fs::path png = output_file(dir, spec.name, ".png"), exr = output_file(dir, spec.name, ".exr");
  const bool has_png = input_exists(png), has_exr = input_exists(exr);
  if (has_png && has_exr) {
    throw Error(ExitCode::input, "--images: both " + png.string() + " and " + exr.string() +
                                     " exist for case '" + spec.name + "'; keep the one to judge");
  }
  if (!has_png && !has_exr) {
    throw Error(ExitCode::input, "--images: no image for case '" + spec.name + "': " + png.string() +
                                     " (or .exr) does not exist");
  }
  return read_image((has_png ? png : exr).string());
}

// The one place an exception becomes a case's result: `job` fills in
// `result`; a gooch::Error it throws makes the case `error` with the error's
// message (what the job had filled in stays). A write that failed
// (ExitCode::output) is not the case's but the command's: it ends the run
// (exit 7), as does anything that is not a gooch::Error. `ms`, when given,
// receives the job's time, thrown or not.
template <typename Job>
report::CaseResult as_case_result(report::CaseResult result, double* ms, Job&& job) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    job(result);
  } catch (const Error& e) {
    if (e.code() == ExitCode::output) throw;
    result.status = Status::error;
    result.message = e.what();
  }
  if (ms) *ms = ms_since(t0);
  return result;
}
template <typename Job>
report::CaseResult as_case_result(report::CaseResult result, double report::CaseResult::*ms, Job&& job) {
  double elapsed = 0;
  result = as_case_result(std::move(result), &elapsed, std::forward<Job>(job));
  result.*ms = elapsed;
  return result;
}

// check --incremental: case -> {inputs hash, reference hash} when it last
// passed, kept in out_dir/incremental.json.
class IncrementalState {
 public:
  explicit IncrementalState(const RunOptions& options)
      : enabled_(options.incremental && options.mode == Mode::check), force_(options.force),
        against_truth_(options.against_truth), path_(options.out_dir / "incremental.json") {
    if (!enabled_ || !input_exists(path_)) return;
    // Not a regular file, or over the cap: an input error naming it (exit 6).
    const std::string text = read_input_file(path_, kMaxResultsFileBytes, "incremental state");
    try {
      state_ = nlohmann::json::parse(text);
      if (!state_.is_object()) state_ = nlohmann::json::object();
    } catch (const nlohmann::json::exception&) {
      state_ = nlohmann::json::object();  // a damaged state only costs a full run
    }
  }

  // True when `spec` may be skipped: its inputs and reference hash as they
  // did when it last passed (never with --force). Remembers the hashes for
  // save(). A case whose inputs cannot be hashed is not skipped: its render
  // reports what is wrong with it.
  bool unchanged(const suite::CaseSpec& spec, GlCaseRenderer& renderer) {
    if (!enabled_) return false;
    try {
      const profile::Scope hashing(profile::Stage::incremental);
      const std::string inputs = hash_inputs(case_inputs(spec, renderer.mesh(spec.model), renderer.context().info()));
      const std::string reference = against_truth_ ? "truth" : file_hash(spec.reference);
      hashes_[spec.name] = {inputs, reference};
      const auto it = state_.find(spec.name);
      return !force_ && !reference.empty() && it != state_.end() && it->is_object() &&
             it->value("inputs", "") == inputs && it->value("reference", "") == reference;
    } catch (const Error&) {
      return false;
    }
  }

  // Keeps the cases that passed (or were unchanged) with their hashes and
  // forgets the others.
  void save(const std::vector<report::CaseResult>& cases) {
    if (!enabled_) return;
    for (const report::CaseResult& c : cases) {
      const auto h = hashes_.find(c.name);
      if ((c.status == Status::pass || c.status == Status::unchanged) && h != hashes_.end()) {
        state_[c.name] = {{"inputs", h->second.first}, {"reference", h->second.second}};
      } else {
        state_.erase(c.name);
      }
    }
    const profile::Scope timed(profile::Stage::report);
    write_text_atomically(path_, state_.dump(2) + "\n");
  }

 private:
  bool enabled_, force_, against_truth_;
  fs::path path_;
  nlohmann::json state_ = nlohmann::json::object();
  std::map<std::string, std::pair<std::string, std::string>> hashes_;  // case -> {inputs, reference}
};

// Cases in order, each one's finishing (compare, bless or write) on one
// worker thread while the main thread renders the next ones; results reach
// the console and the run in case order. At most kPipelineDepth rendered
// cases wait for or are in their finishing (each holds its image): one, so
// that a write that fails (exit 7) ends the run before any later case is
// finished (bless must not rewrite a reference after one did not fit; the
// full-disk tests hold it to that). Without a worker
// (RunOptions::pipeline false) every job runs on the calling thread at once:
// the sequential runner the pipelined one is tested against.
class CasePipeline {
 public:
  static constexpr std::size_t kPipelineDepth = 1;

  CasePipeline(const RunOptions& options, int cases, report::RunResults& run, bool worker)
      : options_(options), console_(options.console, cases), run_(run) {
    if (worker) worker_.emplace([this](std::stop_token stop) { work(stop); });
  }
  // A job not started yet is dropped (the run ends with an exception: a
  // case after a failed write is not finished); the one running is waited
  // for; then the worker stops.
  ~CasePipeline() {
    if (!worker_) return;
    {
      const std::lock_guard lock(mutex_);
      jobs_.clear();
      closing_ = true;
    }
    queued_.notify_all();
    worker_->join();
  }

  void start(const std::string& case_id, const std::string& case_name) {
    console_.start(case_id);
    if (options_.on_case_start) options_.on_case_start(case_name);
  }
  // A result known now (unchanged, or an error before finishing).
  void done(report::CaseResult result) {
    drain();
    report(std::move(result));
  }
  // A result that `job` finishes on the worker, after the ones queued.
  void finish_on_worker(std::function<report::CaseResult()> job) {
    if (!worker_) {
      report(job());
      return;
    }
    while (pending_.size() >= kPipelineDepth) report_first();
    std::packaged_task<report::CaseResult()> task(std::move(job));
    pending_.push_back(task.get_future());
    {
      const std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(task));
    }
    queued_.notify_one();
  }
  // Waits for every pending result; what a job threw is thrown here.
  void drain() {
    while (!pending_.empty()) report_first();
  }

 private:
  void report(report::CaseResult r) {
    // A manifest entry only for a case whose image was kept to accept.
    if (r.manifest && (r.manifest->actual.empty() || !accept::acceptable_status(r.status))) r.manifest.reset();
    console_.finish(r);
    if (options_.on_case_result) options_.on_case_result(r);
    run_.cases.push_back(std::move(r));
  }
  void report_first() {
    std::future<report::CaseResult> first = std::move(pending_.front());
    pending_.pop_front();
    report::CaseResult r = [&] {
      const profile::Scope waiting(profile::Stage::wait);
      return first.get();
    }();
    report(std::move(r));
  }
  void work(std::stop_token) {
    for (;;) {
      std::packaged_task<report::CaseResult()> task;
      {
        std::unique_lock lock(mutex_);
        queued_.wait(lock, [&] { return closing_ || !jobs_.empty(); });
        if (jobs_.empty()) return;  // closing, nothing left
        task = std::move(jobs_.front());
        jobs_.pop_front();
      }
      task();  // what the job throws goes to its future
    }
  }
  const RunOptions& options_;
  report::ConsoleProgress console_;
  report::RunResults& run_;
  std::deque<std::future<report::CaseResult>> pending_;  // the main thread's, in case order
  std::mutex mutex_;
  std::condition_variable queued_;
  std::deque<std::packaged_task<report::CaseResult()>> jobs_;  // guarded by mutex_
  bool closing_ = false;                                       // guarded by mutex_
  std::optional<std::jthread> worker_;                         // last: stopped first
};

// What one run shares with the jobs that finish its cases.
struct RunShared {
  const suite::Suite& suite;
  const RunOptions& options;
  const ReferenceSource& references;
  const Provenance& provenance;
  DurableBatch& report_images;
  ReferencePrefetch* prefetch;  // the stored references read ahead, or null: read when compared
  const std::vector<const suite::CaseSpec*>& selected;  // each case as the suite writes it, by case index
};

// The job that finishes a rendered case in the run's mode, on the worker.
std::function<report::CaseResult()> finishing_job(const RunShared& run, const suite::CaseSpec& spec,
                                                  const fs::path& bless_target, int case_index, ImageF image,
                                                  report::CaseResult result) {
  return [&run, &spec, &bless_target, case_index, image = std::move(image), result = std::move(result)]() {
    const profile::CaseScope worker_case(case_index);
    return as_case_result(result, &report::CaseResult::compare_ms, [&](report::CaseResult& r) {
      switch (run.options.mode) {
        case Mode::check: {
          std::optional<StoredReference> stored;
          if (!run.options.against_truth) {
            stored = run.prefetch ? run.prefetch->take(std::size_t(case_index), spec) : read_stored_reference(spec);
          }
          check_case(spec, image, stored ? &*stored : nullptr, run.references, run.options, run.provenance,
                     &run.report_images, r);
          if (r.manifest && !r.manifest->actual.empty()) {
            r.manifest->spec_hash = accept::spec_hash(*run.selected[std::size_t(case_index)], run.suite.dir);
          }
          break;
        }
        case Mode::bless: bless_case(run.suite, spec, bless_target, image, run.options, run.provenance, r); break;
        case Mode::render: write_render(spec, image, run.options, run.provenance, r); break;
      }
    });
  };
}

// Before anything renders: every case's mesh (cached for the run anyway),
// so a mesh over the resource caps (models/mesh.h) ends the run, exit 9,
// before anything is written; any other mesh error is its case's, reported
// when it renders. Then the folders the mode writes into. Returns the time
// spent on each case here (its mesh, built or read the first time a case
// needs it, and its programs), which its render_ms does not hold.
std::map<const suite::CaseSpec*, double> prepare_run(const suite::Suite& suite,
                                                     const std::vector<const suite::CaseSpec*>& cases,
                                                     GlCaseRenderer& renderer, const RunOptions& options) {
  std::map<const suite::CaseSpec*, double> spent;
  for (const suite::CaseSpec* c : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      renderer.mesh(c->model);
    } catch (const Error& e) {
      if (e.code() == ExitCode::unsupported) throw Error(e.code(), "case " + c->name + ": " + e.what());
    }
    spent[c] += ms_since(t0);
  }
  if (options.mode == Mode::bless) {
    // bless writes references and provenance, and only inside the suite's
    // folder: with --read-outside-suite a reference may lie outside it, and
    // then nothing is rendered or written (require_inside checks each write
    // again).
    for (const suite::CaseSpec* c : cases) {
      require_inside(c->reference, suite.dir, "bless (case '" + c->name + "')");
    }
  } else {
    ensure_dir(options.out_dir);  // bless has no output folder
  }
  if (options.mode == Mode::check) ensure_dir(options.out_dir / "images");
  // A user's shader is compiled and its bindings checked against what GL
  // reports before any case renders: a bad binding is the suite's error
  // (exit 6, naming its file:line), and nothing is rendered half. With
  // --images nothing renders: no program is built (and no GL is needed).
  if (options.images_dir.empty()) {
    for (const suite::CaseSpec* spec : cases) {
      const auto t0 = std::chrono::steady_clock::now();
      renderer.prepare(*spec);
      spent[spec] += ms_since(t0);
    }
  }
  return spent;
}

report::RunResults new_run(const suite::Suite& suite, const RunOptions& options, const Provenance& provenance) {
  report::RunResults run;
  run.suite = suite.name;
  run.tool_version = GOOCH_VERSION;
  run.renderer = provenance.backend == "none"
                     ? provenance.gl_renderer + " (no GL context)"
                     : provenance.gl_renderer + " (" + provenance.backend + ", " + provenance.driver + ")";
  run.renderer_key = provenance.renderer_key;
  run.started_at = utc_timestamp();
  run.shard = std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count);
  run.suite_hash = file_hash(suite.file);
  if (options.shard_count > 1) {
    const suite::ShardPlan plan = run_shard_plan(suite, options);
    run.shard_by = plan.method;
    run.shard_plan = plan.digest;
    run.shard_cases_total = int(plan.shard_of.size());
  }
  return run;
}

// A case as this renderer judges it (renderer_key.h): `spec` with the
// baseline check picks as its reference and the keyed tolerance that
// matches; for bless, the file written.
struct ResolvedCase {
  suite::CaseSpec spec;
  fs::path bless_target;
  std::string baseline_key, tolerance_key;
  std::vector<std::string> adjustments;  // what was changed to run it here
  std::string not_run;                   // why it is not run, with not_run_status
  Status not_run_status = Status::pass;
  std::string running_key;               // the key it is rendered (or its image judged) under
};

// What keeps `spec` from running as written on this context, or "": the
// sample count, and what the case requires.
std::string unsupported_reason(const suite::CaseSpec& spec, const gl::ContextInfo& info) {
  std::string why;
  const auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
  if (spec.samples > std::max(info.max_samples, 1)) {
    add("samples " + std::to_string(spec.samples) + " exceeds GL_MAX_SAMPLES " + std::to_string(info.max_samples));
  }
  const suite::Requirements& req = spec.requires_gl;
  if (req.gl_major * 10 + req.gl_minor > info.gl_major * 10 + info.gl_minor) {
    add("needs GL " + std::to_string(req.gl_major) + "." + std::to_string(req.gl_minor) + ", the context has " +
        std::to_string(info.gl_major) + "." + std::to_string(info.gl_minor));
  }
  for (const std::string& e : req.extensions) {
    if (!info.has_extension(e)) add("needs " + e + ", which the context lacks");
  }
  // Edge lines test coverage per sample (GLSL 4.00's gl_SamplePosition);
  // a GL 3.3 context draws them single-sampled only (render/line_pass.h).
  if (spec.samples > 1 && info.gl_major < 4 && plan_case(spec).lines()) {
    add("edge lines at " + std::to_string(spec.samples) + " samples need per-sample shading (GL 4.0), the context has " +
        std::to_string(info.gl_major) + "." + std::to_string(info.gl_minor));
  }
  return why;
}

// The suite's policy for a case this renderer cannot run as written.
void apply_unsupported_policy(ResolvedCase& c, const suite::CaseSpec& original, const std::string& key,
                              const gl::ContextInfo& info, const RunOptions& options) {
  const std::string why = unsupported_reason(original, info);
  if (why.empty()) return;
  const std::string policy = std::string("unsupported = \"") + suite::to_string(original.unsupported) + "\"";
  const bool only_samples = unsupported_reason([&] {
                              suite::CaseSpec s = original;
                              s.samples = 1;
                              return s;
                            }(), info).empty();
  switch (original.unsupported) {
    case suite::UnsupportedPolicy::skip:
      c.not_run = "skipped on " + key + ": " + why + " (" + policy + ")";
      c.not_run_status = Status::skip;
      return;
    case suite::UnsupportedPolicy::reduce_samples:
      if (only_samples) {
        int samples = 1;
        for (int s : {4, 2, 1}) {
          if (s <= original.samples && s <= std::max(info.max_samples, 1)) {
            samples = s;
            break;
          }
        }
        c.spec.samples = samples;
        c.adjustments.push_back("samples " + std::to_string(original.samples) + " -> " + std::to_string(samples) +
                                ": GL_MAX_SAMPLES is " + std::to_string(info.max_samples) + " on " + key + " (" +
                                policy + "); judged only by a keyed baseline");
        return;
      }
      [[fallthrough]];
    case suite::UnsupportedPolicy::error:
      c.not_run = "cannot run as written on " + key + ": " + why + " (" + policy + "; the suite may say " +
                  "unsupported = \"skip\" or \"reduce_samples\")";
      c.not_run_status = Status::error;
      return;
  }
  (void)options;
}

// `info`: the context's, or null where none was opened (check --images:
// nothing renders, so nothing is unsupported).
ResolvedCase resolve_for_renderer(const suite::CaseSpec& original, const std::string& running,
                                  const gl::ContextInfo* info, const RunOptions& options) {
  ResolvedCase c{original, original.reference, "", "", {}, "", Status::pass, running};
  if (info) apply_unsupported_policy(c, original, running, *info, options);
  const bool reduced = !c.adjustments.empty();
  if (reduced && options.mode == Mode::bless && !options.bless_for_renderer) {
    c.not_run = "a plain bless never writes a default reference from a render with fewer samples (" +
                c.adjustments.front() + "); bless --for-renderer writes its keyed baseline";
    c.not_run_status = Status::error;
  }
  if (options.against_truth || options.mode == Mode::render) return c;
  // bless --for-renderer judges as check would on a renderer of the key it writes.
  const std::string key = options.mode == Mode::bless && options.bless_for_renderer
                              ? (options.bless_for_renderer->empty() ? running : *options.bless_for_renderer)
                              : running;
  if (options.mode == Mode::bless && !options.bless_for_renderer) {
    // A plain bless judges against and writes the default reference, as it always has.
  } else {
    const Baseline b = select_baseline(original.reference, key);
    c.spec.reference = b.path;
    c.baseline_key = b.key;
    if (reduced && b.key.empty()) {
      // A render with fewer samples is never judged by the default: only a
      // keyed file (none yet: missing, and bless --for-renderer writes it).
      c.spec.reference = keyed_reference(original.reference, key);
      c.baseline_key = key;
    }
  }
  if (const auto keyed = select_tolerance(original.tolerance_for, key)) {
    c.tolerance_key = keyed->first;
    c.spec.tolerance = keyed->second;
  }
  if (options.mode == Mode::bless && options.bless_for_renderer) {
    c.bless_target = keyed_reference(original.reference, key);
    c.baseline_key = key;
  }
  return c;
}

// The suite file as reports name it: relative to the directory gooch runs
// in when it lies inside it (as CI systems want annotation paths, relative
// to the checkout), otherwise absolute.
std::string suite_location(const fs::path& suite_file) {
  std::error_code ec;
  const fs::path here = fs::current_path(ec);
  if (ec) return suite_file.string();
  const fs::path rel = suite_file.lexically_relative(here);
  if (rel.empty() || *rel.begin() == "..") return suite_file.string();
  return rel.string();
}

report::CaseResult new_case_result(const suite::Suite& suite, const ResolvedCase& resolved, const RunOptions& options) {
  const suite::CaseSpec& spec = resolved.spec;
  report::CaseResult result;
  result.suite = suite.name;
  result.name = spec.name;
  result.suite_file = suite_location(suite.file);
  result.line = spec.line;
  if (options.mode != Mode::render) {
    result.baseline = options.against_truth ? "ground truth"
                      : options.mode == Mode::bless ? resolved.bless_target.filename().string()
                                                    : spec.reference.filename().string();
    result.baseline_key = resolved.baseline_key;
    result.tolerance_key = resolved.tolerance_key;
  }
  result.adjustments = resolved.adjustments;
  result.tolerance = options.against_truth ? spec.truth_tolerance : spec.tolerance;
  result.parameters = spec.describe();
  return result;
}

}  // namespace

ReferenceSource stored_references() {
  return [](const suite::CaseSpec& spec, ImageF& out, std::string& label) {
    const profile::Scope timed(profile::Stage::reference_decode);
    label = spec.reference.string();
    if (!input_exists(spec.reference)) return false;
    out = read_image(spec.reference.string());
    return true;
  };
}

namespace {

// The test-only flaky hook: a magenta block in the middle of the image.
void alter_for_test(ImageF& image) {
  for (int y = image.height / 2 - 4; y < image.height / 2 + 4; ++y) {
    for (int x = image.width / 2 - 4; x < image.width / 2 + 4; ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      for (int ch = 0; ch < std::min(image.channels, 3); ++ch) image.at(x, y, ch) = ch == 1 ? 0.0f : 1.0f;
    }
  }
}

// check --retries: each failing case rendered and judged again, up to
// options.retries times; the first attempt that does not fail makes it
// flaky. Nothing is written: the report keeps the failing attempt's images.
void retry_failures(const std::vector<const suite::CaseSpec*>& cases, GlCaseRenderer& renderer,
                    const RunOptions& options, const ReferenceSource& references, report::RunResults& run) {
  for (std::size_t i = 0; i < cases.size() && i < run.cases.size(); ++i) {
    report::CaseResult& r = run.cases[i];
    const suite::CaseSpec& spec = *cases[i];
    if (r.status != Status::fail || r.name != spec.name) continue;
    const std::string first = r.message;
    std::string verdicts = "fail";
    for (int attempt = 2; attempt <= options.retries + 1; ++attempt) {
      if (options.on_case_start) options.on_case_start(spec.name);
      Status verdict = Status::fail;
      try {
        ImageF actual = [&] {
          const crash::Scope guard("rendering case " + r.id() + " again (--retries)", ExitCode::case_error);
          return renderer.render(spec);
        }();
        ImageF expected;
        std::string label;
        if (references(spec, expected, label)) {
          const compare::Tolerance& tolerance = options.against_truth ? spec.truth_tolerance : spec.tolerance;
          verdict = report::to_status(compare::judge(compare::compare_images(actual, expected, tolerance), tolerance));
        }
      } catch (const Error& e) {
        if (e.code() == ExitCode::output) throw;
        verdict = Status::error;
      }
      verdicts += std::string(", ") + to_string(verdict);
      if (verdict == Status::pass || verdict == Status::warn) {
        r.status = Status::flaky;
        r.message = "flaky: attempts " + verdicts + " (first: " + first + ")";
        break;
      }
    }
    if (r.status == Status::fail) r.message += " (attempts " + verdicts + ")";
    std::fprintf(options.console, "%s\n", report::case_line(r).c_str());
    if (options.on_case_result) options.on_case_result(r);
  }
}

}  // namespace

std::vector<const suite::CaseSpec*> run_cases(const suite::Suite& suite, const RunOptions& options) {
  std::vector<const suite::CaseSpec*> cases = suite::require_cases(suite, options.case_glob);
  if (options.shard_count > 1 || options.shard_index != 1) {
    if (options.shard_index < 1 || options.shard_index > options.shard_count) {
      throw Error(ExitCode::usage, "--shard " + std::to_string(options.shard_index) + "/" +
                                       std::to_string(options.shard_count) + ": expected I/N with 1 <= I <= N");
    }
    const suite::ShardPlan plan = suite::plan_shards(
        cases, options.shard_count, options.shard_durations ? &*options.shard_durations : nullptr);
    cases = suite::cases_of_shard(cases, plan, options.shard_index);
  }
  if (!options.only_cases.empty()) {
    const std::set<std::string> only(options.only_cases.begin(), options.only_cases.end());
    std::erase_if(cases, [&](const suite::CaseSpec* c) { return !only.count(c->name); });
  }
  return cases;
}

suite::ShardPlan run_shard_plan(const suite::Suite& suite, const RunOptions& options) {
  return suite::plan_shards(suite::require_cases(suite, options.case_glob), options.shard_count,
                            options.shard_durations ? &*options.shard_durations : nullptr);
}

report::RunResults run_suite(const suite::Suite& suite, GlCaseRenderer& renderer, const RunOptions& options,
                             const ReferenceSource& references) {
  const std::vector<const suite::CaseSpec*> selected = run_cases(suite, options);
  // check --images opens no GL context (nothing renders): its provenance
  // says where the images came from instead of naming this machine's GL,
  // and its renderer key is empty (the images' renderer is not known here),
  // so the default references judge them.
  Provenance provenance = renderer.has_context() ? current_provenance(renderer.context().info())
                                                 : images_provenance(options.images_dir.string());
  if (!options.images_dir.empty() && !options.images_renderer_key.empty()) {
    if (const std::string why = key_problem(options.images_renderer_key); !why.empty()) {
      throw Error(ExitCode::usage, "--renderer-key " + options.images_renderer_key + ": " + why);
    }
    provenance.renderer_key = options.images_renderer_key;
  }
  if (options.mode == Mode::bless && options.bless_for_renderer && !options.bless_for_renderer->empty()) {
    const std::string& key = *options.bless_for_renderer;
    if (const std::string why = key_problem(key); !why.empty()) throw Error(ExitCode::usage, "--for-renderer: " + why);
    if (!key_match(key, provenance.renderer_key)) {
      throw Error(ExitCode::usage, "--for-renderer " + key + ": not this renderer's key or its first fields (" +
                                       provenance.renderer_key + "); bless writes only what this renderer rendered");
    }
  }
  // Each case as this renderer judges it; the pointers stay valid for the run.
  std::vector<ResolvedCase> resolved;
  resolved.reserve(selected.size());
  for (const suite::CaseSpec* c : selected) {
    const std::string key = provenance.renderer_key.empty() && !options.images_dir.empty()
                                ? accept::image_renderer_key(options.images_dir, c->name)
                                : provenance.renderer_key;
    resolved.push_back(resolve_for_renderer(*c, key,
                                            renderer.has_context() ? &renderer.context().info() : nullptr, options));
  }
  std::vector<const suite::CaseSpec*> cases, runnable;
  for (const ResolvedCase& c : resolved) {
    cases.push_back(&c.spec);
    if (c.not_run.empty()) runnable.push_back(&c.spec);
  }
  // Only what will render is prepared (a user shader this GL cannot compile
  // would end the run before a case is skipped).
  const std::map<const suite::CaseSpec*, double> prepare_ms = prepare_run(suite, runnable, renderer, options);
  report::RunResults run = new_run(suite, options, provenance);
  const std::string suite_hash = [&] {
    const profile::Scope timed(profile::Stage::suite_read);  // of the suite; OpenSSL's first use sets it up
    return accept::suite_hash(suite);
  }();
  IncrementalState incremental(options);
  // The report's images are made durable in batches (files.h: one syncfs
  // and cheap fsyncs instead of two fsyncs an image): the worker commits
  // each 16 as it writes them, and the rest are committed after the last
  // case, before run_suite returns and anything says the report exists.
  DurableBatch report_images;
  // check's stored references are read ahead on their own thread (started
  // by the caller before the GL context where it can: options.prefetch, for
  // the cases as selected, before the renderer's key chose a keyed baseline
  // for some: take() reads those itself), except where a case may need none
  // (--incremental) or in the sequential runner.
  std::optional<ReferencePrefetch> own_prefetch;
  ReferencePrefetch* prefetch = nullptr;
  if (options.mode == Mode::check && !options.against_truth && options.pipeline) {
    if (options.prefetch && options.prefetch->covers(selected)) {
      prefetch = options.prefetch;
    } else if (!options.incremental) {
      prefetch = &own_prefetch.emplace(cases);
    }
  }
  const RunShared shared{suite, options, references, provenance, report_images, prefetch, selected};
  {
    CasePipeline pipeline(options, int(cases.size()), run, options.pipeline);
    for (std::size_t index = 0; index < cases.size(); ++index) {
      const suite::CaseSpec& spec = *cases[index];
      const int case_index = int(index);
      const profile::CaseScope this_case(case_index);
      report::CaseResult result = new_case_result(suite, resolved[index], options);
      if (const auto it = prepare_ms.find(&spec); it != prepare_ms.end()) result.prepare_ms = it->second;
      if (options.mode == Mode::check && !options.against_truth) {
        result.manifest = accept::case_manifest(suite, *selected[index], resolved[index].running_key,
                                                !resolved[index].adjustments.empty(), suite_hash);
      }
      if (options.explain) {
        std::fprintf(options.console, "%s:\n%s", spec.name.c_str(), renderer.plan(spec).describe().c_str());
      }
      pipeline.start(result.id(), spec.name);
      if (!resolved[index].not_run.empty()) {
        // The suite's policy for what this renderer cannot run: skip or error, with the reason.
        result.status = resolved[index].not_run_status;
        result.message = resolved[index].not_run;
        pipeline.done(std::move(result));
        continue;
      }
      if (incremental.unchanged(spec, renderer)) {
        result.status = Status::unchanged;
        result.message = "inputs and reference unchanged since it last passed";
        result.warnings = renderer.case_warnings(spec);
        pipeline.done(std::move(result));
        continue;
      }
      // With --images the image is read, not rendered, and render_ms is the time to read it.
      const bool from_files = !options.images_dir.empty();
      std::optional<ImageF> image;
      result = as_case_result(std::move(result), &report::CaseResult::render_ms, [&](report::CaseResult& r) {
        const crash::Scope guard("rendering case " + r.id() + " (" + provenance.renderer_key + ")",
                                 ExitCode::case_error);
        if (spec.name == options.test_crash_case) std::raise(SIGSEGV);  // test-only: a driver crash
        image = from_files ? read_case_image(options.images_dir, spec) : renderer.render(spec);
        if (spec.name == options.test_flaky_case) alter_for_test(*image);
        if (!from_files) r.warnings = renderer.case_warnings(spec);  // the mesh loaded (and cached) by the render
      });
      if (!image) {
        pipeline.done(std::move(result));
        continue;
      }
      // The previous case's finishing ran while this one rendered.
      pipeline.finish_on_worker(
          finishing_job(shared, spec, resolved[index].bless_target, case_index, std::move(*image), std::move(result)));
    }
    pipeline.drain();
  }
  if (options.retries > 0 && options.mode == Mode::check && options.images_dir.empty()) {
    retry_failures(cases, renderer, options, references, run);
  }
  report_images.commit();
  incremental.save(run.cases);
  std::fprintf(options.console, "%s\n", report::summary_line(run).c_str());
  if (options.mode != Mode::render && !options.against_truth) {
    std::fprintf(options.console, "%s\n", report::baseline_summary_line(run).c_str());
  }
  return run;
}

void write_reports(const report::RunResults& results, const fs::path& out_dir, const report::JunitOptions& junit) {
  const profile::Scope timed(profile::Stage::report);
  ensure_dir(out_dir);
  report::write_results((out_dir / "results.json").string(), results);
  report::write_junit((out_dir / "junit.xml").string(), results, junit);
  report::write_html_report(out_dir.string(), results);
}

}  // namespace gooch::runner
