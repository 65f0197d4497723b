// gooch render / check / bless / figures / report merge: the suite commands.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>

#include "harness/accept/bless_from.h"
#include "harness/cli/ci_outputs.h"
#include "harness/cli/commands.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/core/profile.h"
#include "harness/image_io/image_backend.h"
#include "harness/image_io/image_io.h"
#include "harness/report/html_report.h"
#include "harness/report/json_results.h"
#include "harness/report/shard_merge.h"
#include "harness/report/console.h"
#include "harness/report/profile_report.h"
#include "harness/runner/case_renderer.h"
#include "harness/runner/case_truth.h"
#include "harness/runner/contact_sheet.h"
#include "harness/runner/isolated_run.h"
#include "harness/runner/reference_prefetch.h"
#include "harness/runner/suite_runner.h"
#include "harness/suite/suite_file.h"

namespace gooch::cli {

namespace fs = std::filesystem;

namespace {

struct SuiteOptions {
  gl::ContextOptions context;
  std::string suite;
  runner::RunOptions run;
  std::string out;
  std::string shard;
  std::string against = "reference";
  int spp = 0;
  std::string images;  // check --images DIR
  std::string format = "auto";  // render --format
  bool analytic_sphere = false;  // truth, check --against truth
  suite::LoadOptions load;
  bool profile = false;
  bool isolate = false;  // --isolate (harness/runner/isolated_run.h)
  std::string ci = "auto";       // check --ci
  std::string durations;         // --durations FILE
  std::string write_durations;   // check --write-durations FILE
};

void add_profile_option(CLI::App& app, bool& profile) {
  app.add_flag("--profile", profile,
               "time every stage (context, programs, meshes, edges, draws, read-back, decode, compare, encode, "
               "writes, fsync, reports), summed over the run and per case: printed at the end, and in "
               "results.json and index.html");
}

// The stages so far into the run's results: the run's table and each case's.
void attach_profile(report::RunResults& results) {
  const profile::Snapshot snapshot = profile::snapshot();
  results.profile = report::run_profile(snapshot);
  for (std::size_t i = 0; i < results.cases.size(); ++i) {
    results.cases[i].profile = report::case_profile(snapshot, int(i));
  }
}

void print_profile(const report::RunResults& results) {
  std::printf("%s", report::profile_table(report::run_profile(profile::snapshot()), results.cases).c_str());
}

void add_suite_options(CLI::App& app, SuiteOptions& o, bool needs_suite = true) {
  add_context_options(app, o.context);
  if (needs_suite) app.add_option("suite", o.suite, "suite.toml, or the folder that holds it")->required();
  app.add_option("--case", o.run.case_glob, "only cases whose names match these globs (comma-separated)");
  app.add_option("--shard", o.shard,
                 "run share I of N of the cases (deterministic), e.g. 2/4; auto: from the CI's parallelism "
                 "(GOOCH_SHARD=I/N, GitLab CI_NODE_INDEX/CI_NODE_TOTAL, CircleCI CIRCLE_NODE_INDEX/CIRCLE_NODE_TOTAL, "
                 "Buildkite BUILDKITE_PARALLEL_JOB/BUILDKITE_PARALLEL_JOB_COUNT)")
      ->check(shard_spec());
  app.add_option("--durations", o.durations,
                 "cut the shards by the case times FILE recorded (a results.json, or a --write-durations file): "
                 "greedy least-loaded, the same on every shard; a FILE that does not exist cuts by count");
  app.add_flag("--explain", o.run.explain, "print each case's render plan");
  add_read_outside_suite_option(app, o.load);
  add_profile_option(app, o.profile);
  app.add_flag("--isolate", o.isolate,
               "run the cases in a child process: a GL driver that crashes makes the case it was rendering an "
               "error (naming the signal and the driver) and the cases left run in a new one");
  // Test-only hooks (README, "Test-only options"), hidden from --help.
  app.add_option("--test-crash-case", o.run.test_crash_case, "raise SIGSEGV inside this case's render")->group("");
  app.add_option("--test-flaky-case", o.run.test_flaky_case, "alter this case's first render")->group("");
}

void apply_shard(const SuiteOptions& o, runner::RunOptions& run) {
  if (o.shard.empty()) return;
  if (o.shard == "auto") {
    apply_shard_from_environment(run);
    return;
  }
  std::string why;
  const std::optional<Shard> shard = parse_shard(o.shard, &why);
  if (!shard) throw Error(ExitCode::usage, "--shard: " + why);  // the option's validator said so first
  run.shard_index = shard->index;
  run.shard_count = shard->count;
}

// Whether a run reads or writes an image that is not a PNG.
bool needs_image_backend(const suite::Suite& s, bool against_truth) {
  if (against_truth) return true;
  for (const suite::CaseSpec& c : s.cases) {
    if (c.reference.extension() != ".png") return true;
  }
  return false;
}

report::RunResults run_here(SuiteOptions& o, const suite::Suite& s, runner::RunOptions& run,
                            runner::ChildChannel* channel);

int run_mode(SuiteOptions& o, runner::Mode mode, const char* what) {
  if (o.profile) profile::enable();
  const suite::Suite s = [&] {
    const profile::Scope timed(profile::Stage::suite_read);
    return suite::load_suite(o.suite, o.load);
  }();
  runner::RunOptions run = o.run;
  run.mode = mode;
  run.render_format = o.format == "png" ? runner::RenderFormat::png
                      : o.format == "exr" ? runner::RenderFormat::exr
                                          : runner::RenderFormat::automatic;
  if (o.analytic_sphere && o.against != "truth") {
    throw Error(ExitCode::usage, "--analytic-sphere: only with --against truth");
  }
  apply_shard(o, run);
  apply_durations(o.durations, s, run);
  // Read before anything renders: a bad --ci value is a usage error up front.
  const report::CiSystem ci = ci_system_from(o.ci);
  if (o.against == "truth") runner::check_truth_caps("--spp", o.spp, runner::run_cases(s, run));
  // bless writes only references and provenance, inside the suite's folder;
  // the others only into their output folder, never the suite's.
  if (mode != runner::Mode::bless) run.out_dir = output_folder(s, o.out, what);
  if (!run.images_renderer_key.empty() && o.images.empty()) {
    throw Error(ExitCode::usage, "--renderer-key: only with --images (a render's key is the renderer's own)");
  }
  if (!o.images.empty()) {
    if (run.incremental) throw Error(ExitCode::usage, "--incremental: not with --images (nothing is rendered)");
    std::error_code ec;
    if (!fs::is_directory(o.images, ec)) {
      throw Error(ExitCode::input, "--images " + o.images + ": not a folder" + (ec ? ": " + ec.message() : ""));
    }
    run.images_dir = o.images;
  }
  if (o.isolate && (o.profile || run.explain)) {
    throw Error(ExitCode::usage, std::string("--isolate: not with ") + (o.profile ? "--profile" : "--explain") +
                                     " (the child process renders; its stages and plans stay there)");
  }
  report::RunResults results;
  if (!o.isolate) {
    results = run_here(o, s, run, nullptr);
  } else {
    std::vector<std::string> names;
    for (const suite::CaseSpec* c : runner::run_cases(s, run)) names.push_back(c->name);
    const runner::IsolatedOutcome outcome = runner::run_isolated(
        names,
        [&](const std::vector<std::string>& only, runner::ChildChannel& channel) {
          return run_reporting_errors(what, [&] {
            runner::RunOptions child = run;
            child.only_cases = only;
            std::FILE* quiet = std::fopen("/dev/null", "w");  // the parent prints every case's line
            child.console = quiet ? quiet : stdout;
            child.on_case_start = [&channel](const std::string& name) { channel.case_started(name); };
            child.on_case_result = [&channel](const report::CaseResult& c) { channel.case_finished(c); };
            const report::RunResults r = run_here(o, s, child, &channel);
            channel.run_finished(r);
            return int(exit_code(r.worst()));
          });
        },
        stdout);
    if (outcome.child_exit >= 0) return outcome.child_exit;
    results = outcome.results;
    std::printf("%s\n", report::summary_line(results).c_str());
    if (mode != runner::Mode::render && o.against != "truth") {
      std::printf("%s\n", report::baseline_summary_line(results).c_str());
    }
    std::printf("isolated: %d child process%s\n", outcome.children, outcome.children == 1 ? "" : "es");
  }
  if (o.profile) attach_profile(results);
  if (mode == runner::Mode::check) {
    runner::write_reports(results, run.out_dir, junit_options(ci, run.out_dir));
    std::printf("report: %s\n", (run.out_dir / "index.html").string().c_str());
    write_durations_file(o.write_durations, results);
    hand_to_ci(ci, results, run.out_dir, "check");
  }
  if (o.profile) print_profile(results);
  return int(exit_code(results.worst()));
}

// The run from the GL context on: in this process, or in an isolated run's
// child (which says when its context exists through `channel`).
report::RunResults run_here(SuiteOptions& o, const suite::Suite& s, runner::RunOptions& run,
                            runner::ChildChannel* channel) {
  const char* what = run.mode == runner::Mode::check ? "check" : run.mode == runner::Mode::bless ? "bless" : "render";
  // The references are read and decoded ahead on a thread of their own from
  // here on: creating the GL context keeps one core busy and leaves the
  // other idle (reference_prefetch.h).
  std::optional<runner::ReferencePrefetch> prefetch;
  if (run.mode == runner::Mode::check && o.against != "truth" && !run.incremental && run.pipeline) {
    run.prefetch = &prefetch.emplace(runner::run_cases(s, run));
  }
  // GL is needed to render, and for the ground truth at GL's own sample
  // positions (--spp 0). check --images against the references, or against
  // a truth of --spp N, needs none: no context is opened, so an engine's
  // images can be judged on a machine without a GL backend (the report's
  // renderer then says where the images came from).
  const bool needs_gl = o.images.empty() || (o.against == "truth" && o.spp == 0);
  std::unique_ptr<gl::Context> ctx;
  if (needs_gl) {
    const profile::Scope timed(profile::Stage::context);
    try {
      ctx = gl::create_context(o.context);
    } catch (const Error& e) {
      if (e.code() != ExitCode::no_context || o.images.empty()) throw;
      throw Error(e.code(), std::string(e.what()) +
                                "\n(check --images --against truth samples the truth where this machine's GL puts "
                                "a target's samples; --spp N needs no GL)");
    }
  }
  if (channel) {
    channel->context_made(s.name, ctx ? ctx->info().gl_renderer + " (" + ctx->info().backend + ")"
                                      : std::string("no GL context (check --images)"));
  }
  // PNG needs no OpenImageIO (image_io.h). When the run will need it (EXR
  // of the ground truth's cache, references in other formats), it loads on
  // a worker while the first cases render (after the context: both would
  // hold the dynamic loader's lock), unless an incremental check may need no
  // image at all.
  if (!run.incremental && needs_image_backend(s, o.against == "truth")) preload_image_backend();
  std::optional<runner::GlCaseRenderer> renderer_storage;
  if (ctx) {
    renderer_storage.emplace(*ctx);
  } else {
    renderer_storage.emplace();  // meshes and edges only (the truth's, the caps')
  }
  runner::GlCaseRenderer& renderer = *renderer_storage;
  renderer.set_mesh_cache(mesh_cache_folder(s, what));
  runner::ReferenceSource references = runner::stored_references();
  if (o.against == "truth") {
    run.against_truth = true;
    runner::TruthSettings truth;
    truth.spp = o.spp;
    truth.analytic_sphere = o.analytic_sphere;
    truth.cache_dir = truth_cache_folder(s, what);
    if (o.spp == 0) {
      // Sample where GL does: coverage at silhouettes and lines then compares like for like.
      for (int n : {1, 2, 4}) truth.sample_positions[n] = renderer.sample_positions(n);
    }
    references = [&renderer, truth](const suite::CaseSpec& spec, ImageF& out, std::string& label) {
      const profile::Scope timed(profile::Stage::truth);
      const runner::RenderPlan plan = runner::plan_case(spec);
      const models::EdgeClassification* edges =
          plan.lines() ? &renderer.edges(spec.model, spec.edges.crease_angle_degrees) : nullptr;
      out = runner::render_case_truth(spec, renderer.mesh(spec.model), edges, truth);
      label = truth.spp == 0 ? std::string("ground truth at GL's sample positions")
                             : "ground truth, " + std::to_string(truth.spp) + " samples a pixel";
      return true;
    };
    run.regions = [&renderer, truth](const suite::CaseSpec& spec) {
      const runner::RenderPlan plan = runner::plan_case(spec);
      const models::EdgeClassification* edges =
          plan.lines() ? &renderer.edges(spec.model, spec.edges.crease_angle_degrees) : nullptr;
      return runner::render_case_regions(spec, renderer.mesh(spec.model), edges, truth);
    };
  }
  return runner::run_suite(s, renderer, run, references);
}

struct BlessFrom {
  std::string run;
  std::vector<std::string> statuses;
  bool write_default = false, force = false;
};

// bless --from RUN: the run's images accepted (harness/accept/bless_from.h).
int bless_from(const SuiteOptions& o, const BlessFrom& from) {
  if (o.run.bless_all || !o.shard.empty() || o.isolate || o.profile || o.run.explain) {
    throw Error(ExitCode::usage, "bless --from: renders nothing; --all, --shard, --isolate, --profile and --explain "
                                 "are not for it");
  }
  const suite::Suite s = suite::load_suite(o.suite, o.load);
  const accept::RunManifest run = accept::read_run(from.run);
  accept::BlessFromOptions options;
  options.case_glob = o.run.case_glob;
  for (const std::string& st : from.statuses) options.statuses.push_back(parse_status(st));
  options.for_renderer = o.run.bless_for_renderer;
  if (options.for_renderer && options.for_renderer->empty()) {
    throw Error(ExitCode::usage, "bless --from --for-renderer: name the key (the run's key is the default)");
  }
  options.write_default = from.write_default;
  options.force = from.force;
  const std::vector<accept::Acceptance> plan = accept::plan_acceptance(s, run, options);
  if (plan.empty()) {
    std::printf("bless --from %s: nothing to accept (no case warned, failed or lacked a reference)\n",
                run.results_file.string().c_str());
    return 0;
  }
  const std::vector<accept::Accepted> done = accept::accept(s, plan);
  for (const accept::Accepted& a : done) std::printf("%s\n", accept::accepted_line(a, s).c_str());
  std::printf("accepted %zu case%s from %s (run of %s)\n", done.size(), done.size() == 1 ? "" : "s",
              run.results_file.string().c_str(), run.results.started_at.c_str());
  return 0;
}

}  // namespace

Run add_render_command(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  add_suite_options(app, *o);
  app.add_option("--out", o->out, "folder for the images (default out/render/<suite>)");
  app.add_option("--format", o->format,
                 "auto: <case>.png for rgba8 targets, <case>.exr for rgba16f/rgba32f (half/float, bit for bit as "
                 "read back); png or exr: that format for every case")
      ->check(CLI::IsMember({"auto", "png", "exr"}))
      ->capture_default_str();
  return [o]() { return run_mode(*o, runner::Mode::render, "render"); };
}

Run add_check_command(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  add_suite_options(app, *o);
  app.add_option("--out", o->out, "folder for the report and images (default out/check/<suite>)");
  app.add_flag("--write-images", o->run.write_all_images, "write the actual image of passing cases too");
  add_ci_option(app, o->ci);
  app.add_option("--write-durations", o->write_durations,
                 "write the cases' times to FILE, for a later run's --durations");
  app.add_option("--retries", o->run.retries,
                 "render a failing case again up to N times; one that then passes is `flaky` (exit 1, as warn), "
                 "not `fail`")
      ->check(whole_number(0, 100))
      ->capture_default_str();
  app.add_flag("--incremental", o->run.incremental,
               "skip cases whose inputs and reference are unchanged since they last passed (state in --out)");
  app.add_flag("--force", o->run.force, "with --incremental: render every case anyway (and refresh the state)");
  app.add_option("--renderer-key", o->run.images_renderer_key,
                 "with --images: the renderer key the images were rendered under, so that its keyed baselines "
                 "judge them (default: each image's provenance file beside it, as gooch render writes it)");
  app.add_option("--images", o->images,
                 "judge the images another program rendered, one a case (DIR/<case>.png or .exr, named as "
                 "`gooch render` names them), instead of rendering; a missing one is that case's error");
  app.add_option("--against", o->against,
                 "compare with the stored references, or with the ground truth computed now (truth_tolerance)")
      ->check(CLI::IsMember({"reference", "truth"}))
      ->capture_default_str();
  app.add_option("--spp", o->spp,
                 "ground truth: samples a pixel (a square: 1, 4, 9, 16, ...); 0: at the GL target's own sample "
                 "positions")
      ->check(perfect_square("at the GL target's own sample positions"))
      ->capture_default_str();
  app.add_flag("--analytic-sphere", o->analytic_sphere,
               "with --against truth: trace the exact sphere instead of the mesh (sphere models only; lines still "
               "come from the mesh's edges)");
  return [o]() { return run_mode(*o, runner::Mode::check, "check"); };
}

Run add_bless_command(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  add_suite_options(app, *o);
  app.add_flag("--all", o->run.bless_all, "rewrite every selected reference, not only new and failing ones");
  auto for_renderer = std::make_shared<std::string>();
  CLI::Option* keyed =
      app.add_option("--for-renderer", *for_renderer,
                     "write baselines kept for this renderer's key (gooch info), <case>@<key>.png beside the default "
                     "reference, only where the render fails against the baseline check would pick; KEY: the key's "
                     "first fields instead (e.g. llvmpipe-128); the default and other keys' files are never written")
          ->expected(0, 1);
  auto from = std::make_shared<BlessFrom>();
  app.add_option("--from", from->run,
                 "accept a check's own images as baselines, without rendering: RUN is its --out folder or its "
                 "results.json (a CI artifact); writes the run's keyed baselines (or --for-renderer KEY's, or "
                 "the default with --default); refuses (exit 6, naming the case) an image whose hash is not the "
                 "manifest's, or a case or suite changed since the run");
  app.add_option("--status", from->statuses, "with --from: only cases of these statuses (comma-separated: warn, "
                                             "flaky, fail, missing-reference)")
      ->delimiter(',')
      ->check(CLI::IsMember({"warn", "flaky", "fail", "missing-reference"}));
  app.add_flag("--default", from->write_default, "with --from: write the default reference, not a keyed baseline");
  app.add_flag("--force", from->force, "with --from: accept a case whose spec changed since the run (never another "
                                       "suite's, never an image the run did not produce)");
  return [o, keyed, for_renderer, from]() {
    if (keyed->count() > 0) o->run.bless_for_renderer = *for_renderer;
    if (!from->run.empty()) return bless_from(*o, *from);
    if (!from->statuses.empty() || from->write_default || from->force) {
      throw Error(ExitCode::usage, "--status, --default and --force are options of bless --from RUN");
    }
    return run_mode(*o, runner::Mode::bless, "bless");
  };
}

Run add_truth_command(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  app.add_option("suite", o->suite, "suite.toml, or the folder that holds it")->required();
  app.add_option("--case", o->run.case_glob, "only cases whose names match these globs (comma-separated)");
  o->spp = 16;
  app.add_option("--spp", o->spp, "samples a pixel (a square: 1, 4, 9, 16, ...)")
      ->check(perfect_square())
      ->capture_default_str();
  app.add_option("--out", o->out, "folder for the EXR images (default out/truth/<suite>)");
  app.add_flag("--analytic-sphere", o->analytic_sphere,
               "trace the exact sphere instead of the mesh, so tessellation error and shading error can be told "
               "apart (sphere models only; lines still come from the mesh's edges)");
  add_read_outside_suite_option(app, o->load);
  add_profile_option(app, o->profile);
  return [o]() {
    if (o->profile) profile::enable();
    const suite::Suite s = [&] {
      const profile::Scope timed(profile::Stage::suite_read);
      return suite::load_suite(o->suite, o->load);
    }();
    const std::vector<const suite::CaseSpec*> cases = suite::require_cases(s, o->run.case_glob);
    runner::check_truth_caps("--spp", o->spp, cases);
    const fs::path out = output_folder(s, o->out, "truth");
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw Error(ExitCode::output, out.string() + ": cannot create: " + ec.message());
    runner::TruthSettings truth;
    truth.spp = o->spp;
    truth.analytic_sphere = o->analytic_sphere;
    truth.cache_dir = truth_cache_folder(s, "truth");
    const fs::path mesh_cache_dir = mesh_cache_folder(s, "truth");
    const runner::MeshCache mesh_cache(mesh_cache_dir);
    report::RunResults results;
    for (std::size_t index = 0; index < cases.size(); ++index) {
      const suite::CaseSpec* c = cases[index];
      const profile::CaseScope this_case{int(index)};
      report::CaseResult result;
      result.suite = s.name;
      result.name = c->name;
      results.cases.push_back(result);
      std::string mesh_key;
      const runner::MeshCache* cache = mesh_cache_dir.empty() ? nullptr : &mesh_cache;
      const models::Mesh mesh = runner::load_case_mesh(c->model, cache, &mesh_key);
      for (const std::string& w : mesh.warnings) std::printf("%s: warning: %s\n", c->name.c_str(), w.c_str());
      std::optional<models::EdgeClassification> edges;
      if (runner::plan_case(*c).lines()) {
        models::EdgeOptions eo;
        eo.crease_angle_degrees = c->edges.crease_angle_degrees;
        edges = runner::case_edges(mesh, eo, cache, mesh_key);
      }
      const ImageF image = [&] {
        const profile::Scope timed(profile::Stage::truth);
        return runner::render_case_truth(*c, mesh, edges ? &*edges : nullptr, truth);
      }();
      WriteOptions w;
      w.depth = PixelDepth::f32;
      w.metadata["gooch:truth"] = "spp " + std::to_string(truth.spp) + (truth.analytic_sphere ? ", analytic sphere" : "");
      const std::string path = output_file(out, c->name, ".exr").string();
      write_image(path, image, w);
      std::printf("wrote %s\n", path.c_str());
    }
    if (o->profile) {
      attach_profile(results);
      print_profile(results);
    }
    return 0;
  };
}

// A shard's report image, copied into the merged report's folder under the
// same relative path, so that the merged report is one folder (an artifact
// of its own) and its paths are an unsharded run's. Only a path inside the
// shard's images/ folder is copied; any other is made relative to the
// merged folder and left where it is.
std::string merged_image(const fs::path& shard_dir, const std::string& path, const fs::path& out_dir,
                         DurableBatch& batch) {
  const fs::path rel = fs::path(path).lexically_normal();
  const bool inside = !rel.is_absolute() && !rel.empty() && *rel.begin() == "images" &&
                      std::none_of(rel.begin(), rel.end(), [](const fs::path& part) { return part == ".."; });
  if (!inside) return (shard_dir / path).lexically_normal().lexically_relative(out_dir).string();
  const fs::path from = shard_dir / rel, to = out_dir / rel;
  if (from.lexically_normal() != to.lexically_normal()) {
    write_file_atomically(to, read_input_file(from, kMaxImageFileBytes, "report image"), &batch);
  }
  return rel.generic_string();
}

Run add_report_command(CLI::App& app) {
  CLI::App* merge = app.add_subcommand("merge", "merge the results.json of a run's shards into one report");
  app.require_subcommand(1);
  struct MergeArgs {
    std::vector<std::string> inputs;
    std::string out = "out/merged";
    std::string ci = "auto";
    std::string write_durations;
    report::MergeOptions options;
  };
  auto a = std::make_shared<MergeArgs>();
  merge->add_option("results", a->inputs, "results.json files of the shards, one each")->required();
  merge->add_option("--out", a->out, "folder for the merged report")->capture_default_str();
  merge->add_flag("--allow-mixed-renderers", a->options.allow_mixed_renderers,
                  "merge shards of different renderer keys, the cases grouped by key (refused otherwise)");
  add_ci_option(*merge, a->ci);
  merge->add_option("--write-durations", a->write_durations,
                    "write the cases' times to FILE, for the next run's --durations");
  return [a]() {
    const report::CiSystem ci = ci_system_from(a->ci);
    std::vector<report::ShardInput> parts;
    for (const std::string& f : a->inputs) parts.push_back({f, report::read_results(f)});
    report::RunResults merged = report::merge_shards(parts, a->options);
    // Image paths are relative to each shard's folder: the images come along.
    const fs::path out_dir = fs::absolute(a->out).lexically_normal();
    std::error_code ec;
    fs::create_directories(out_dir / "images", ec);
    if (ec) throw Error(ExitCode::output, (out_dir / "images").string() + ": cannot create: " + ec.message());
    std::map<std::string, fs::path> shard_of_case;
    for (const report::ShardInput& p : parts) {
      for (const report::CaseResult& c : p.results.cases) {
        shard_of_case[c.id()] = fs::absolute(p.source).lexically_normal().parent_path();
      }
    }
    DurableBatch batch;
    for (report::CaseResult& c : merged.cases) {
      for (auto& [role, path] : c.images) path = merged_image(shard_of_case.at(c.id()), path, out_dir, batch);
    }
    batch.commit();
    runner::write_reports(merged, a->out, junit_options(ci, a->out));
    std::printf("merged %zu shards, %zu cases: %s\n", parts.size(), merged.cases.size(),
                (fs::path(a->out) / "index.html").string().c_str());
    write_durations_file(a->write_durations, merged);
    hand_to_ci(ci, merged, a->out, "report merge");
    return int(exit_code(merged.worst()));
  };
}

}  // namespace gooch::cli
