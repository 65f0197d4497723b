// check / bless end to end on small suites written by the test.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "harness/image_io/image_io.h"
#include "harness/report/json_results.h"
#include "harness/report/shard_merge.h"
#include "harness/runner/case_hash.h"
#include "harness/runner/reference_prefetch.h"
#include "harness/runner/renderer_key.h"
#include "harness/runner/suite_runner.h"
#include "harness/suite/suite_file.h"
#include "tests/support/gl_test.h"
#include "tests/support/slurp.h"

namespace gooch::runner {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

class GlSuiteRunner : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    dir = fs::temp_directory_path() / ("gooch-runner-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "suite");
  }
  void TearDown() override {
    testing::GlTest::TearDown();
    fs::remove_all(dir);
  }
  // Three small cases; `gooch_b` is the b of the gooch cases.
  suite::Suite write_suite(double gooch_b) {
    std::ostringstream s;
    s << "name = \"mini\"\n[defaults]\nresolution = 40\nsamples = 1\n"
      << "tolerance = { threshold = 0.0118, shift_radius = 1 }\n"
      << "[[case]]\nname = \"sphere-lambert\"\nmodel = { procedural = \"sphere\", tessellation = 2 }\n"
      << "lighting = { model = \"lambert\" }\n"
      << "[[case]]\nname = \"sphere-gooch\"\nmodel = { procedural = \"sphere\", tessellation = 2 }\n"
      << "lighting = { model = \"gooch\", b = " << gooch_b << " }\nedges = true\n"
      << "[[case]]\nname = \"cube-gooch\"\nmodel = { procedural = \"cube\", tessellation = 1 }\n"
      << "lighting = { model = \"gooch\", b = " << gooch_b << " }\n";
    std::ofstream(dir / "suite" / "suite.toml") << s.str();
    return suite::load_suite(dir / "suite");
  }
  report::RunResults run(const suite::Suite& s, Mode mode, const fs::path& out, const std::string& glob = "",
                         int shard = 1, int shards = 1, bool all = false, bool incremental = false) {
    GlCaseRenderer renderer(*context);
    RunOptions o;
    o.incremental = incremental;
    o.mode = mode;
    o.out_dir = out;
    o.case_glob = glob;
    o.shard_index = shard;
    o.shard_count = shards;
    o.bless_all = all;
    o.console = std::tmpfile();
    report::RunResults r = run_suite(s, renderer, o);
    std::fclose(o.console);
    if (mode == Mode::check) write_reports(r, out);
    return r;
  }
  Status status_of(const report::RunResults& r, const std::string& name) {
    for (const auto& c : r.cases) {
      if (c.name == name) return c.status;
    }
    ADD_FAILURE() << "no case " << name;
    return Status::error;
  }
  fs::path dir;
};

TEST_F(GlSuiteRunner, MissingReferencesAreTheirOwnStatusAndCheckWritesNothingIntoTheSuite) {
  const suite::Suite s = write_suite(0.4);
  const report::RunResults r = run(s, Mode::check, dir / "out");
  EXPECT_EQ(r.worst(), Status::missing_reference);
  EXPECT_EQ(exit_code(r.worst()), ExitCode::missing_reference);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir / "suite")) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // only suite.toml
  EXPECT_TRUE(fs::exists(dir / "out" / "index.html"));
  EXPECT_TRUE(fs::exists(dir / "out" / "images" / "sphere-gooch.actual.png"));
}

TEST_F(GlSuiteRunner, BlessWritesNewAndFailingCasesOnlyAndCheckThenPasses) {
  suite::Suite s = write_suite(0.4);
  report::RunResults r = run(s, Mode::bless, dir / "bless");
  EXPECT_EQ(r.worst(), Status::pass);
  for (const char* n : {"sphere-lambert", "sphere-gooch", "cube-gooch"}) {
    EXPECT_TRUE(fs::exists(dir / "suite" / (std::string(n) + ".png"))) << n;
    const std::string prov = slurp(dir / "suite" / (std::string(n) + ".provenance.json"));
    EXPECT_NE(prov.find("\"gl_renderer\""), std::string::npos);
    EXPECT_NE(prov.find("\"cpu_features\""), std::string::npos);
    EXPECT_NE(prov.find("\"date\""), std::string::npos);
  }
  EXPECT_EQ(run(s, Mode::check, dir / "check1").worst(), Status::pass);

  // A changed parameter: the gooch cases fail, the Lambert case does not.
  const std::string lambert_before = slurp(dir / "suite" / "sphere-lambert.png");
  const std::string gooch_before = slurp(dir / "suite" / "sphere-gooch.png");
  s = write_suite(0.9);
  r = run(s, Mode::check, dir / "check2");
  EXPECT_EQ(status_of(r, "sphere-lambert"), Status::pass);
  EXPECT_EQ(status_of(r, "sphere-gooch"), Status::fail);
  EXPECT_EQ(status_of(r, "cube-gooch"), Status::fail);
  EXPECT_EQ(exit_code(r.worst()), ExitCode::fail);
  const std::string html = slurp(dir / "check2" / "index.html");
  EXPECT_NE(html.find("sphere-gooch"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "check2" / "images" / "sphere-gooch.diff.png"));
  EXPECT_TRUE(fs::exists(dir / "check2" / "images" / "sphere-gooch.mask.png"));
  EXPECT_FALSE(fs::exists(dir / "check2" / "images" / "sphere-lambert.diff.png"));  // only failures get diffs
  // The failure comes before the pass in the report.
  const auto section = [&](const std::string& id) { return html.find("</span>" + id + "</h2>"); };
  ASSERT_NE(section("mini/sphere-gooch"), std::string::npos) << html.substr(0, 2000);
  ASSERT_NE(section("mini/sphere-lambert"), std::string::npos);
  EXPECT_LT(section("mini/sphere-gooch"), section("mini/sphere-lambert"));

  // bless rewrites the failing ones and keeps the passing one byte for byte.
  r = run(s, Mode::bless, dir / "bless2");
  EXPECT_EQ(slurp(dir / "suite" / "sphere-lambert.png"), lambert_before);
  EXPECT_NE(slurp(dir / "suite" / "sphere-gooch.png"), gooch_before);
  for (const auto& c : r.cases) {
    if (c.name == "sphere-lambert") {
      EXPECT_NE(c.message.find("kept"), std::string::npos) << c.message;
    } else {
      EXPECT_NE(c.message.find("was failing"), std::string::npos) << c.message;
    }
  }
  EXPECT_EQ(run(s, Mode::check, dir / "check3").worst(), Status::pass);
}

// Baselines per renderer: bless --for-renderer writes the running key's
// file only, check then judges by it and every report names it.
TEST_F(GlSuiteRunner, BlessForRendererWritesOnlyTheCurrentKeyAndCheckNamesTheBaselineUsed) {
  suite::Suite s = write_suite(0.4);
  run(s, Mode::bless, dir / "bless");
  const std::string key = renderer_key(context->info()).text();
  const fs::path suite_dir = dir / "suite";
  const auto bless_for = [&](const std::optional<std::string>& k) {
    GlCaseRenderer renderer(*context);
    RunOptions o;
    o.mode = Mode::bless;
    o.bless_for_renderer = k;
    o.console = std::tmpfile();
    report::RunResults r = run_suite(s, renderer, o);
    std::fclose(o.console);
    return r;
  };
  // Another renderer's baseline, which nothing here may touch.
  const std::string foreign = "someone_elses_gpu-driver1.0";
  fs::copy_file(suite_dir / "sphere-gooch.png", suite_dir / ("sphere-gooch@" + foreign + ".png"));
  const std::string foreign_before = slurp(suite_dir / ("sphere-gooch@" + foreign + ".png"));

  // Everything passes against the default: nothing keyed is written.
  report::RunResults r = bless_for(std::string());
  for (const auto& c : r.cases) EXPECT_NE(c.message.find("no keyed baseline needed"), std::string::npos) << c.message;
  EXPECT_FALSE(fs::exists(suite_dir / ("sphere-gooch@" + key + ".png")));

  // This renderer now renders the gooch cases differently (b changed):
  // bless --for-renderer writes their keyed files, not the defaults.
  const std::string default_before = slurp(suite_dir / "sphere-gooch.png");
  const std::string lambert_before = slurp(suite_dir / "sphere-lambert.png");
  s = write_suite(0.9);
  r = bless_for(std::string());
  EXPECT_EQ(r.worst(), Status::pass);
  EXPECT_TRUE(fs::exists(suite_dir / ("sphere-gooch@" + key + ".png")));
  EXPECT_TRUE(fs::exists(suite_dir / ("cube-gooch@" + key + ".png")));
  EXPECT_TRUE(fs::exists(suite_dir / ("sphere-gooch@" + key + ".provenance.json")));
  EXPECT_NE(slurp(suite_dir / ("sphere-gooch@" + key + ".provenance.json")).find("\"renderer_key\": \"" + key + "\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(suite_dir / ("sphere-lambert@" + key + ".png")));  // it still passes against the default
  EXPECT_EQ(slurp(suite_dir / "sphere-gooch.png"), default_before);
  EXPECT_EQ(slurp(suite_dir / "sphere-lambert.png"), lambert_before);
  EXPECT_EQ(slurp(suite_dir / ("sphere-gooch@" + foreign + ".png")), foreign_before);

  // check picks the keyed baselines, and the reports say so.
  r = run(s, Mode::check, dir / "check");
  EXPECT_EQ(r.worst(), Status::pass);
  EXPECT_EQ(r.renderer_key, key);
  for (const auto& c : r.cases) {
    const bool keyed = c.name != "sphere-lambert";
    EXPECT_EQ(c.baseline, keyed ? c.name + "@" + key + ".png" : c.name + ".png") << c.name;
    EXPECT_EQ(c.baseline_key, keyed ? key : "") << c.name;
  }
  const std::string json = slurp(dir / "check" / "results.json");
  EXPECT_NE(json.find("\"renderer_key\": \"" + key + "\""), std::string::npos);
  EXPECT_NE(json.find("\"file\": \"sphere-gooch@" + key + ".png\""), std::string::npos);
  EXPECT_NE(slurp(dir / "check" / "junit.xml").find("sphere-gooch@" + key + ".png (renderer key " + key + ")"),
            std::string::npos);
  EXPECT_NE(slurp(dir / "check" / "index.html").find("baseline: sphere-gooch@" + key + ".png"), std::string::npos);
  EXPECT_NE(slurp(dir / "check" / "index.html").find("baseline: sphere-lambert.png (default)"), std::string::npos);

  // A prefix of the key writes <case>@<prefix>; another renderer's key is refused.
  const std::string first_field = key.substr(0, key.find('-'));
  s = write_suite(0.2);
  r = bless_for(first_field);
  EXPECT_TRUE(fs::exists(suite_dir / ("sphere-gooch@" + first_field + ".png")));
  EXPECT_EQ(slurp(suite_dir / "sphere-gooch.png"), default_before);
  try {
    bless_for(foreign);
    ADD_FAILURE() << "bless --for-renderer " << foreign << " was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::usage);
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
  // A plain bless keeps today's behaviour: the defaults, nothing keyed.
  const std::string keyed_before = slurp(suite_dir / ("sphere-gooch@" + key + ".png"));
  run(s, Mode::bless, dir / "bless2");
  EXPECT_NE(slurp(suite_dir / "sphere-gooch.png"), default_before);
  EXPECT_EQ(slurp(suite_dir / ("sphere-gooch@" + key + ".png")), keyed_before);
}

TEST_F(GlSuiteRunner, AKeyedToleranceJudgesOnlyTheRenderersItMatches) {
  suite::Suite s = write_suite(0.4);
  run(s, Mode::bless, dir / "bless");
  const std::string key = renderer_key(context->info()).text();
  const std::string first_field = key.substr(0, key.find('-'));
  const auto with_tolerance_for = [&](const std::string& k) {
    write_suite(0.9);
    std::ofstream(dir / "suite" / "suite.toml", std::ios::app)
        << "tolerance_for.\"" << k << "\" = { threshold = 1.0 }\n";  // the last case: cube-gooch
    return suite::load_suite(dir / "suite");
  };
  report::RunResults r = run(with_tolerance_for(first_field), Mode::check, dir / "check1");
  EXPECT_EQ(status_of(r, "cube-gooch"), Status::pass);
  EXPECT_EQ(status_of(r, "sphere-gooch"), Status::fail);
  for (const auto& c : r.cases) EXPECT_EQ(c.tolerance_key, c.name == "cube-gooch" ? first_field : "") << c.name;
  r = run(with_tolerance_for("someone_elses_gpu"), Mode::check, dir / "check2");
  EXPECT_EQ(status_of(r, "cube-gooch"), Status::fail);
}

// The results less what differs run to run (the times), as results.json.
std::string less_times(report::RunResults r) {
  r.started_at.clear();
  r.profile.reset();
  for (report::CaseResult& c : r.cases) {
    c.render_ms = c.compare_ms = c.prepare_ms = 0;
    c.profile.clear();
  }
  return report::results_to_json(r);
}

// Shards cut by count and by recorded durations cover the suite once, and
// their merge is the unsharded run's results less the times, a failing
// case (and its images) included.
TEST_F(GlSuiteRunner, MergedShardsEqualTheUnshardedRunLessTimes) {
  run(write_suite(0.4), Mode::bless, dir / "bless");
  const suite::Suite s = write_suite(0.9);  // sphere-gooch now fails against its reference
  const report::RunResults whole = run(s, Mode::check, dir / "whole");
  ASSERT_EQ(whole.worst(), Status::fail);
  EXPECT_GT(whole.cases.front().line, 0);
  EXPECT_EQ(whole.shard_plan, "");

  std::vector<report::ShardInput> by_count;
  for (int k = 1; k <= 2; ++k) {
    const fs::path out = dir / ("count" + std::to_string(k));
    run(s, Mode::check, out, "", k, 2);
    by_count.push_back({out.string(), report::read_results((out / "results.json").string())});
  }
  EXPECT_EQ(by_count[0].results.shard_by, "count");
  EXPECT_EQ(by_count[0].results.shard_plan, by_count[1].results.shard_plan);
  EXPECT_EQ(by_count[0].results.cases.size() + by_count[1].results.cases.size(), whole.cases.size());
  EXPECT_EQ(less_times(report::merge_shards(by_count)), less_times(whole));

  // By the unsharded run's times, in 3 shards: one case each.
  std::map<std::string, double> recorded;
  for (const report::CaseResult& c : whole.cases) recorded[c.name] = c.prepare_ms + c.render_ms + c.compare_ms;
  std::vector<report::ShardInput> by_time;
  for (int k = 1; k <= 3; ++k) {
    GlCaseRenderer renderer(*context);
    RunOptions o;
    o.out_dir = dir / ("time" + std::to_string(k));
    o.shard_index = k;
    o.shard_count = 3;
    o.shard_durations = recorded;
    o.console = std::tmpfile();
    const report::RunResults r = run_suite(s, renderer, o);
    std::fclose(o.console);
    EXPECT_EQ(r.cases.size(), 1u);
    EXPECT_EQ(r.shard_by, "durations");
    by_time.push_back({"time" + std::to_string(k), r});
  }
  EXPECT_NE(by_time[0].results.shard_plan, by_count[0].results.shard_plan);
  EXPECT_EQ(less_times(report::merge_shards(by_time)), less_times(whole));
  // A count shard and a time shard are not one run's.
  EXPECT_THROW(report::merge_shards({by_count[0], by_count[1], by_time[2]}), Error);
}

TEST_F(GlSuiteRunner, IncrementalSkipsExactlyTheUnchangedCases) {
  // A mesh-file case too, so that a changed file is an input.
  {
    std::ofstream obj(dir / "suite" / "tri.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  const auto suite_with = [&](double gooch_b) {
    write_suite(gooch_b);
    std::ofstream(dir / "suite" / "suite.toml", std::ios::app)
        << "[[case]]\nname = \"tetra\"\nmodel = { file = \"tri.obj\" }\nlighting = { model = \"lambert\" }\n";
    return suite::load_suite(dir / "suite");
  };
  suite::Suite s = suite_with(0.4);
  run(s, Mode::bless, dir / "bless");
  const fs::path out = dir / "inc";
  const auto statuses = [&](const report::RunResults& r) {
    std::map<std::string, Status> m;
    for (const auto& c : r.cases) m[c.name] = c.status;
    return m;
  };
  auto r = statuses(run(s, Mode::check, out, "", 1, 1, false, true));
  for (const auto& [name, st] : r) EXPECT_EQ(st, Status::pass) << name;
  r = statuses(run(s, Mode::check, out, "", 1, 1, false, true));
  for (const auto& [name, st] : r) EXPECT_EQ(st, Status::unchanged) << name;

  // A parameter: exactly the cases that use it re-render.
  s = suite_with(0.5);
  r = statuses(run(s, Mode::check, out, "", 1, 1, false, true));
  EXPECT_EQ(r["sphere-lambert"], Status::unchanged);
  EXPECT_EQ(r["tetra"], Status::unchanged);
  EXPECT_NE(r["sphere-gooch"], Status::unchanged);
  EXPECT_NE(r["cube-gooch"], Status::unchanged);
  s = suite_with(0.4);
  run(s, Mode::check, out, "", 1, 1, false, true);  // back to passing: state refreshed

  // The mesh file.
  {
    std::ofstream obj(dir / "suite" / "tri.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 2\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  s = suite::load_suite(dir / "suite");
  r = statuses(run(s, Mode::check, out, "", 1, 1, false, true));
  EXPECT_NE(r["tetra"], Status::unchanged);
  EXPECT_EQ(r["sphere-lambert"], Status::unchanged);
  run(s, Mode::bless, dir / "bless");
  run(s, Mode::check, out, "", 1, 1, false, true);

  // A deleted reference, and an edited one.
  fs::remove(dir / "suite" / "sphere-lambert.png");
  write_image((dir / "suite" / "cube-gooch.png").string(), ImageF(40, 40, 4, 0.25f));
  r = statuses(run(s, Mode::check, out, "", 1, 1, false, true));
  EXPECT_EQ(r["sphere-lambert"], Status::missing_reference);
  EXPECT_EQ(r["cube-gooch"], Status::fail);
  EXPECT_EQ(r["sphere-gooch"], Status::unchanged);
}

// The pipelined runner (finishing on a worker, references read ahead,
// whether the caller started reading them or run_suite did, with a budget
// that holds one reference at a time) gives what the sequential one gives:
// every case's status, message, metrics and images, and the same report
// files byte for byte. The suite has a case of each outcome.
TEST_F(GlSuiteRunner, PipelinedRunnerGivesTheSameResultsAsTheSequentialOne) {
  // write_suite's cases and three more, of other models and another shape.
  const auto write_suite_of_five = [&](double warmth) {
    write_suite(warmth);
    std::ofstream(dir / "suite" / "suite.toml", std::ios::app)
        << "[[case]]\nname = \"cube-lambert\"\nmodel = { procedural = \"cube\", tessellation = 1 }\n"
        << "lighting = { model = \"lambert\" }\n"
        << "[[case]]\nname = \"sphere-tone\"\nmodel = { procedural = \"sphere\", tessellation = 2 }\n"
        << "lighting = { model = \"tone\" }\n"
        << "[[case]]\nname = \"sphere-phong\"\nmodel = { procedural = \"sphere\", tessellation = 2 }\n"
        << "lighting = { model = \"phong\" }\n";
    return suite::load_suite(dir / "suite");
  };
  suite::Suite s = write_suite_of_five(0.4);
  ASSERT_EQ(run(s, Mode::bless, dir / "bless").worst(), Status::pass);
  s = write_suite_of_five(0.9);  // the gooch cases now fail
  fs::remove(dir / "suite" / "sphere-lambert.png");                                  // missing
  write_image((dir / "suite" / "cube-lambert.png").string(), ImageF(20, 40, 4, 0.5f));  // another size
  std::ofstream(dir / "suite" / "sphere-tone.png") << "not a PNG";                    // unreadable: error

  struct Way {
    std::string name;
    bool pipeline;
    int prefetch;  // 0: none given; 1: started by the caller; 2: started by the caller, budget of one
  };
  const std::vector<Way> ways{{"sequential", false, 0}, {"pipelined", true, 0}, {"prefetched", true, 1},
                              {"one-at-a-time", true, 2}};
  std::vector<report::RunResults> results;
  for (const Way& w : ways) {
    GlCaseRenderer renderer(*context);
    RunOptions o;
    o.mode = Mode::check;
    o.out_dir = dir / w.name;
    o.pipeline = w.pipeline;
    o.console = std::tmpfile();
    std::optional<ReferencePrefetch> prefetch;
    if (w.prefetch) prefetch.emplace(run_cases(s, o), w.prefetch == 2 ? std::size_t(1) : std::size_t(64) << 20);
    if (prefetch) o.prefetch = &*prefetch;
    results.push_back(run_suite(s, renderer, o));
    std::fclose(o.console);
    write_reports(results.back(), o.out_dir);
  }
  const std::map<std::string, Status> expected{{"sphere-lambert", Status::missing_reference},
                                               {"sphere-gooch", Status::fail},
                                               {"cube-gooch", Status::fail},
                                               {"cube-lambert", Status::fail},
                                               {"sphere-tone", Status::error},
                                               {"sphere-phong", Status::pass}};
  const report::RunResults& sequential = results[0];
  ASSERT_EQ(sequential.cases.size(), expected.size());
  for (const auto& c : sequential.cases) EXPECT_EQ(c.status, expected.at(c.name)) << c.name << ": " << c.message;
  // What results.json says of each case, less the times.
  const auto without_times = [](const fs::path& file) {
    nlohmann::json j = nlohmann::json::parse(slurp(file));
    nlohmann::json cases = nlohmann::json::array();
    for (nlohmann::json c : j.at("cases")) {
      for (const char* k : {"render_ms", "compare_ms", "prepare_ms", "profile"}) c.erase(k);
      cases.push_back(c);
    }
    return cases;
  };
  const nlohmann::json sequential_json = without_times(dir / "sequential" / "results.json");
  ASSERT_EQ(sequential_json.size(), expected.size());
  const auto images = [](const fs::path& folder) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(folder)) files[e.path().filename().string()] = slurp(e.path());
    return files;
  };
  const std::map<std::string, std::string> sequential_images = images(dir / "sequential" / "images");
  EXPECT_TRUE(sequential_images.count("sphere-gooch.diff.png"));
  EXPECT_TRUE(sequential_images.count("sphere-phong.reference.png"));
  for (std::size_t w = 1; w < ways.size(); ++w) {
    SCOPED_TRACE(ways[w].name);
    const report::RunResults& r = results[w];
    ASSERT_EQ(r.cases.size(), sequential.cases.size());
    for (std::size_t i = 0; i < r.cases.size(); ++i) {
      const report::CaseResult &a = r.cases[i], &b = sequential.cases[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.status, b.status) << a.name;
      EXPECT_EQ(a.message, b.message) << a.name;
      ASSERT_EQ(a.metrics.has_value(), b.metrics.has_value()) << a.name;
      if (a.metrics) {
        EXPECT_EQ(a.metrics->rms, b.metrics->rms) << a.name;
        EXPECT_EQ(a.metrics->max_error, b.metrics->max_error) << a.name;
        EXPECT_EQ(a.metrics->count_fail, b.metrics->count_fail) << a.name;
        EXPECT_EQ(a.metrics->size_mismatch, b.metrics->size_mismatch) << a.name;
      }
      EXPECT_EQ(a.images, b.images) << a.name;
    }
    EXPECT_EQ(without_times(dir / ways[w].name / "results.json"), sequential_json);
    EXPECT_EQ(images(dir / ways[w].name / "images"), sequential_images);
  }
}

// The read-ahead on its own: references come out as read_stored_reference
// reads them, a skipped one is dropped, a damaged one's error comes out of
// take(), and a budget smaller than one reference still reads them all, one at a time.
TEST(ReferencePrefetch, TakesInOrderDropsSkippedOnesAndKeepsErrorsForTheirCase) {
  const fs::path d = fs::temp_directory_path() / ("gooch-prefetch-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::vector<suite::CaseSpec> specs(7);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].name = "c" + std::to_string(i);
    specs[i].width = 8;
    specs[i].height = 8;
    specs[i].reference = d / (specs[i].name + ".png");
    write_image(specs[i].reference.string(), ImageF(8, i == 3 ? 4 : 8, 4, float(i) / 10.0f));
  }
  fs::remove(specs[2].reference);                      // missing
  std::ofstream(specs[4].reference) << "\x89PNG\r\n\x1a\n damaged";  // a PNG's signature, then damage
  std::vector<const suite::CaseSpec*> cases;
  for (const auto& c : specs) cases.push_back(&c);
  for (const std::size_t budget : {std::size_t(1), std::size_t(64) << 20}) {
    SCOPED_TRACE(budget);
    ReferencePrefetch prefetch(cases, budget);
    EXPECT_TRUE(prefetch.covers(cases));
    const StoredReference r0 = prefetch.take(0, specs[0]);
    EXPECT_TRUE(r0.exists);
    EXPECT_EQ(r0.bytes, slurp(specs[0].reference));
    ASSERT_EQ(r0.image.width, 8);
    EXPECT_EQ(r0.image.at(1, 1, 0), 0.0f);
    // Case 1 is skipped (as an unchanged case is): taking 2 drops it.
    const StoredReference r2 = prefetch.take(2, specs[2]);
    EXPECT_FALSE(r2.exists);
    const StoredReference r3 = prefetch.take(3, specs[3]);  // another size: the header, no pixels
    EXPECT_TRUE(r3.header_read);
    EXPECT_EQ(r3.info.height, 4);
    EXPECT_TRUE(r3.image.empty());
    try {
      prefetch.take(4, specs[4]);
      ADD_FAILURE() << "a damaged reference was taken";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("c4.png"), std::string::npos) << e.what();
    }
    const StoredReference r5 = prefetch.take(5, specs[5]);
    ASSERT_FALSE(r5.image.empty());
    EXPECT_FLOAT_EQ(r5.image.at(0, 0, 0), std::round(0.5f * 255.0f) / 255.0f);
    // The run judges case 6 against another file (a keyed baseline): that one is read.
    suite::CaseSpec keyed = specs[6];
    keyed.reference = specs[5].reference;
    EXPECT_EQ(prefetch.take(6, keyed).bytes, slurp(specs[5].reference));
    EXPECT_THROW(prefetch.take(1, specs[1]), Error);  // behind what was taken
  }
  {
    ReferencePrefetch unused(cases, 1);  // destroyed with everything untaken: stops and joins
  }
  fs::remove_all(d);
}

// An interrupted bless (the writer killed mid-write) leaves the old reference intact.
TEST(ReferenceWrite, InterruptedWriteLeavesTheOldFileIntact) {
  const fs::path dir = fs::temp_directory_path() / ("gooch-interrupt-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path ref = dir / "case.png";
  write_image(ref.string(), ImageF(8, 8, 4, 0.5f));
  const std::string before = slurp(ref);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ImageF big(4096, 4096, 4);
    for (size_t i = 0; i < big.pixels.size(); ++i) big.pixels[i] = float((i * 2654435761u) % 1000) / 1000.0f;
    WriteOptions slow;
    slow.png_compression = 9;  // seconds of zlib: plenty of time to be killed
    write_image(ref.string(), big, slow);
    _exit(0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer finished before it was killed; the test proves nothing";
  EXPECT_EQ(slurp(ref), before);
  EXPECT_EQ(read_image(ref.string()).width, 8);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gooch::runner
