#include "harness/runner/suite_runner.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <future>
#include <map>
#include <optional>

#include "harness/compare/flip.h"
#include "harness/compare/image_compare.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/core/profile.h"
#include "harness/image_io/image_io.h"
#include "harness/report/console.h"
#include "harness/report/html_report.h"
#include "harness/report/json_results.h"
#include "harness/report/junit.h"
#include "harness/runner/case_hash.h"
#include "harness/runner/case_truth.h"
#include "harness/runner/provenance.h"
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
std::optional<compare::CompareResults> header_size_mismatch(const suite::CaseSpec& spec) {
  const profile::Scope timed(profile::Stage::reference_decode);  // the header only
  const ImageFileInfo h = read_image_info(spec.reference.string());
  if (h.width == spec.width && h.height == spec.height) return std::nullopt;
  compare::CompareResults r;
  r.width = spec.width;
  r.height = spec.height;
  r.size_mismatch = true;
  r.message = "actual " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " vs reference " +
              std::to_string(h.width) + "x" + std::to_string(h.height) + " (from its header; not decoded)";
  return r;
}

// Compares one rendered case against its expected image and writes the
// images the report shows, into `batch` (durable when run_suite commits it,
// before it returns). Runs on the worker thread.
report::CaseResult finish_case(const suite::Suite& suite, const suite::CaseSpec& spec, const ImageF& actual,
                               const ReferenceSource& references, const RunOptions& options,
                               report::CaseResult result, DurableBatch* batch) {
  const auto t0 = std::chrono::steady_clock::now();
  const profile::Scope timed(profile::Stage::compare);  // what no inner stage (decode, encode, write) takes
  const fs::path images = options.out_dir / "images";
  const std::string stem = file_stem(spec.name);
  ImageF expected;
  std::string label;
  try {
    if (!options.against_truth && input_exists(spec.reference)) {
      // The stored reference (the truth is made at the case's size).
      if (auto mismatch = header_size_mismatch(spec)) {
        std::string why;
        result.status = report::to_status(compare::judge(*mismatch, spec.tolerance, &why));
        result.message = why;
        result.metrics = *mismatch;
        write_image((images / (stem + ".actual.png")).string(), actual, report_png(), batch);
        result.images["actual"] = "images/" + stem + ".actual.png";
        result.compare_ms = ms_since(t0);
        return result;
      }
    }
    if (!references(spec, expected, label)) {
      result.status = Status::missing_reference;
      result.message = "no reference image: " + label + " (run gooch bless to create it)";
      write_image((images / (stem + ".actual.png")).string(), actual, report_png(), batch);
      result.images["actual"] = "images/" + stem + ".actual.png";
      result.compare_ms = ms_since(t0);
      return result;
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
    if (label == spec.reference.string() && spec.reference.extension() == ".png") {
      write_file_atomically(ref_copy, read_input_file(spec.reference, kMaxImageFileBytes, "reference image"), batch);
    } else {
      write_image(ref_copy.string(), expected, report_png(), batch);
    }
    result.images["reference"] = "images/" + stem + ".reference.png";
    const bool failed = result.status != Status::pass;
    if (failed || options.write_all_images) {
      write_image((images / (stem + ".actual.png")).string(), actual, report_png(), batch);
      result.images["actual"] = "images/" + stem + ".actual.png";
    }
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
  } catch (const Error& e) {
    if (e.code() == ExitCode::output) throw;  // a write that failed ends the command (exit 7), see run_suite
    result.status = Status::error;
    result.message = e.what();
  }
  (void)suite;
  result.compare_ms = ms_since(t0);
  return result;
}

// The depth that holds a case's render as GL read it back, in a file of
// `extension`: EXR in half for rgba16f targets and in float otherwise (an
// 8-bit value k/255 is exact in float, not in half), bit for bit; PNG in 8
// bits for rgba8 targets (exact) and 16 bits for float ones (the closest a
// PNG holds). Other formats: as for EXR where OpenImageIO can.
WriteOptions exact_write_options(const suite::CaseSpec& spec, const std::string& extension) {
  WriteOptions w;
  const bool float_target = spec.color_format != scene::ColorFormat::rgba8;
  if (extension == ".png") {
    w.depth = float_target ? PixelDepth::u16 : PixelDepth::u8;
  } else {
    w.depth = spec.color_format == scene::ColorFormat::rgba16f ? PixelDepth::f16 : PixelDepth::f32;
  }
  return w;
}

// Written into every image of a case: how its values are to be read.
std::string colour_note(const suite::CaseSpec& spec) {
  return spec.srgb_output ? "linear shading, sRGB-encoded output"
                          : "display values, no transfer function (as SIG98 shades)";
}

report::CaseResult bless_case(const suite::Suite& suite, const suite::CaseSpec& spec, const ImageF& actual,
                              const RunOptions& options,
                              const Provenance& provenance, report::CaseResult result) {
  const auto t0 = std::chrono::steady_clock::now();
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
        result.message = "kept: within tolerance of the reference";
        result.compare_ms = ms_since(t0);
        return result;
      }
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s: rms %.5f, max %.4f, %zu pixels over threshold",
                    s == compare::Verdict::pass ? "rewritten (--all)" : "was failing", m.rms, m.max_error, m.count_fail);
      before = m.size_mismatch ? "was failing: " + m.message : buf;
    } catch (const Error& e) {
      before = std::string("old reference unreadable: ") + e.what();
    }
  }
  ensure_dir(spec.reference.parent_path());
  fs::path prov_path = spec.reference;
  prov_path.replace_extension(".provenance.json");
  // Checked again right before the writes: a symbolic link swapped in since
  // the suite was read cannot lead bless out of the suite's folder.
  require_inside(spec.reference, suite.dir, "bless");
  require_inside(prov_path, suite.dir, "bless");
  WriteOptions w;
  w.metadata["gooch:case"] = spec.name;
  w.metadata["gooch:colour"] = colour_note(spec);
  w.metadata["gooch:renderer"] = provenance.gl_renderer;
  const WriteOptions exact = exact_write_options(spec, spec.reference.extension().string());
  w.depth = exact.depth;
  write_image(spec.reference.string(), actual, w);  // atomic: temporary file, then rename
  nlohmann::json prov = to_json(provenance);
  prov["case"] = spec.name;
  prov["reference"] = spec.reference.filename().string();
  prov["parameters"] = spec.describe();
  write_text_atomically(prov_path, prov.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  result.status = Status::pass;
  result.message = "blessed (" + before + ")";
  result.compare_ms = ms_since(t0);
  return result;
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

std::vector<const suite::CaseSpec*> run_cases(const suite::Suite& suite, const RunOptions& options) {
  std::vector<const suite::CaseSpec*> cases = suite::select_cases(suite, options.case_glob);
  if (cases.empty()) {
    throw Error(ExitCode::usage, "--case '" + options.case_glob + "' matches no case of suite " + suite.name);
  }
  if (options.shard_count > 1 || options.shard_index != 1) {
    cases = suite::shard_cases(cases, options.shard_index, options.shard_count);
  }
  return cases;
}

report::RunResults run_suite(const suite::Suite& suite, GlCaseRenderer& renderer, const RunOptions& options,
                             const ReferenceSource& references) {
  const std::vector<const suite::CaseSpec*> cases = run_cases(suite, options);
  // Every case's mesh first (they are cached for the run anyway): a mesh over
  // the resource caps (models/mesh.h) ends the run before anything renders or
  // is written, exit 9; any other mesh error is its case's, reported when it
  // renders.
  for (const suite::CaseSpec* c : cases) {
    try {
      renderer.mesh(c->model);
    } catch (const Error& e) {
      if (e.code() == ExitCode::unsupported) throw Error(e.code(), "case " + c->name + ": " + e.what());
    }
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
  const Provenance provenance = current_provenance(renderer.context().info());

  report::RunResults run;
  run.suite = suite.name;
  run.tool_version = GOOCH_VERSION;
  run.renderer = provenance.gl_renderer + " (" + provenance.backend + ", " + provenance.driver + ")";
  run.started_at = utc_timestamp();
  run.shard = std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count);

  // Incremental state: case -> {inputs hash, reference hash} when it last passed.
  const bool incremental = options.incremental && options.mode == Mode::check;
  const fs::path state_path = options.out_dir / "incremental.json";
  nlohmann::json state = nlohmann::json::object();
  if (incremental && input_exists(state_path)) {
    // Not a regular file, or over the cap: an input error naming it (exit 6).
    const std::string text = read_input_file(state_path, kMaxResultsFileBytes, "incremental state");
    try {
      state = nlohmann::json::parse(text);
      if (!state.is_object()) state = nlohmann::json::object();
    } catch (const nlohmann::json::exception&) {
      state = nlohmann::json::object();  // a damaged state only costs a full run
    }
  }
  std::map<std::string, std::pair<std::string, std::string>> hashes;  // case -> {inputs, reference}

  // A user's shader is compiled and its bindings checked against what GL
  // reports before any case renders: a bad binding is the suite's error
  // (exit 6, naming its file:line), and nothing is rendered half.
  for (const suite::CaseSpec* spec : cases) renderer.prepare(*spec);

  // The report's images are made durable in batches (files.h: one syncfs
  // and cheap fsyncs instead of two fsyncs an image): the worker commits
  // each 16 as it writes them, and the rest are committed after the last
  // case, before run_suite returns and anything says the report exists.
  DurableBatch report_images;
  report::ConsoleProgress console(options.console, int(cases.size()));
  std::future<report::CaseResult> pending;
  const auto collect = [&]() {
    if (!pending.valid()) return;
    report::CaseResult r = [&] {
      const profile::Scope waiting(profile::Stage::wait);
      return pending.get();
    }();
    console.finish(r);
    run.cases.push_back(std::move(r));
  };

  for (std::size_t index = 0; index < cases.size(); ++index) {
    const suite::CaseSpec* spec = cases[index];
    const int case_index = int(index);
    const profile::CaseScope this_case(case_index);
    report::CaseResult result;
    result.suite = suite.name;
    result.name = spec->name;
    result.tolerance = options.against_truth ? spec->truth_tolerance : spec->tolerance;
    result.parameters = spec->describe();
    if (options.explain) std::fprintf(options.console, "%s:\n%s", spec->name.c_str(), renderer.plan(*spec).describe().c_str());
    console.start(result.id());
    if (incremental) {
      try {
        const profile::Scope hashing(profile::Stage::incremental);
        const std::string inputs = hash_inputs(case_inputs(*spec, renderer.mesh(spec->model), renderer.context().info()));
        const std::string reference = options.against_truth ? "truth" : file_hash(spec->reference);
        hashes[spec->name] = {inputs, reference};
        const auto it = state.find(spec->name);
        if (!options.force && !reference.empty() && it != state.end() && it->is_object() &&
            it->value("inputs", "") == inputs && it->value("reference", "") == reference) {
          result.status = Status::unchanged;
          result.message = "inputs and reference unchanged since it last passed";
          result.warnings = renderer.case_warnings(*spec);
          collect();
          console.finish(result);
          run.cases.push_back(std::move(result));
          continue;
        }
      } catch (const Error&) {
        // The render below reports what is wrong with the case.
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    ImageF image;
    const bool from_files = !options.images_dir.empty();
    try {
      image = from_files ? read_case_image(options.images_dir, *spec) : renderer.render(*spec);
    } catch (const Error& e) {
      result.status = Status::error;
      result.message = e.what();
      result.render_ms = ms_since(t0);
      collect();
      console.finish(result);
      run.cases.push_back(std::move(result));
      continue;
    }
    result.render_ms = ms_since(t0);  // with --images: the time to read the image
    if (!from_files) result.warnings = renderer.case_warnings(*spec);  // the mesh loaded (and cached) by the render
    collect();  // the previous case's comparison ran while this one rendered
    const suite::CaseSpec& c = *spec;
    switch (options.mode) {
      case Mode::check:
        pending = std::async(std::launch::async, [&suite, &c, &references, &options, &report_images, case_index,
                                                  img = std::move(image), r = std::move(result)]() mutable {
          const profile::CaseScope worker_case(case_index);
          return finish_case(suite, c, img, references, options, std::move(r), &report_images);
        });
        break;
      case Mode::bless:
        pending = std::async(std::launch::async, [&suite, &c, &options, &provenance, case_index,
                                                  img = std::move(image), r = std::move(result)]() mutable {
                               const profile::CaseScope worker_case(case_index);
                               try {
                                 return bless_case(suite, c, img, options, provenance, r);
                               } catch (const Error& e) {
                                 if (e.code() == ExitCode::output) throw;
                                 r.status = Status::error;
                                 r.message = e.what();
                                 return r;
                               }
                             });
        break;
      case Mode::render:
        pending = std::async(std::launch::async, [&c, &options, case_index, img = std::move(image),
                                                  r = std::move(result)]() mutable {
          const profile::CaseScope worker_case(case_index);
          try {
            const bool exr = options.render_format == RenderFormat::exr ||
                             (options.render_format == RenderFormat::automatic &&
                              c.color_format != scene::ColorFormat::rgba8);
            const char* suffix = exr ? ".exr" : ".png";
            const std::string path = output_file(options.out_dir, c.name, suffix).string();
            WriteOptions w = exact_write_options(c, suffix);
            w.metadata["gooch:case"] = c.name;
            w.metadata["gooch:colour"] = colour_note(c);
            write_image(path, img, w);
            r.images["actual"] = file_stem(c.name) + suffix;
            r.message = "wrote " + path;
          } catch (const Error& e) {
            if (e.code() == ExitCode::output) throw;
            r.status = Status::error;
            r.message = e.what();
          }
          return r;
        });
        break;
    }
  }
  collect();
  report_images.commit();
  if (incremental) {
    for (const report::CaseResult& c : run.cases) {
      const auto h = hashes.find(c.name);
      if ((c.status == Status::pass || c.status == Status::unchanged) && h != hashes.end()) {
        state[c.name] = {{"inputs", h->second.first}, {"reference", h->second.second}};
      } else {
        state.erase(c.name);
      }
    }
    const profile::Scope timed(profile::Stage::report);
    write_text_atomically(state_path, state.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  }
  std::fprintf(options.console, "%s\n", report::summary_line(run).c_str());
  return run;
}

void write_reports(const report::RunResults& results, const fs::path& out_dir) {
  const profile::Scope timed(profile::Stage::report);
  ensure_dir(out_dir);
  report::write_results((out_dir / "results.json").string(), results);
  report::write_junit((out_dir / "junit.xml").string(), results);
  report::write_html_report(out_dir.string(), results);
}

}  // namespace gooch::runner
