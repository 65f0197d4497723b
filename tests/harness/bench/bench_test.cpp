// gooch bench (harness/bench): the Pareto front on hand-made points, the
// sweep's knobs, the timing summary, and a tiny end-to-end run whose CSV,
// JSON and plot are parsed back.
#include <algorithm>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <set>

#include "harness/bench/bench.h"
#include "harness/bench/bench_floor.h"
#include "harness/bench/bench_output.h"
#include "harness/bench/bench_scale.h"
#include "harness/core/error.h"
#include "harness/report/html_report.h"
#include "harness/suite/suite_file.h"
#include "tests/support/gl_test.h"
#include "tests/support/slurp.h"

namespace gooch::bench {
namespace {

namespace fs = std::filesystem;

std::vector<std::size_t> front(const std::vector<CostError>& p) { return pareto_front(p); }

TEST(BenchPareto, KeepsOnlyUndominatedPointsSortedByCost) {
  // (1,5) (2,3) (4,1) form the front; (3,4) is beaten by (2,3), (5,2) by (4,1).
  const std::vector<CostError> p{{3, 4}, {1, 5}, {4, 1}, {2, 3}, {5, 2}};
  EXPECT_EQ(front(p), (std::vector<std::size_t>{1, 3, 2}));
}

TEST(BenchPareto, EqualCostKeepsTheLowerErrorAndDuplicatesOnce) {
  // Same cost: the lower error dominates. Exact duplicates: the first stays.
  const std::vector<CostError> p{{1, 2}, {1, 1}, {2, 0.5}, {2, 0.5}};
  EXPECT_EQ(front(p), (std::vector<std::size_t>{1, 2}));
}

TEST(BenchPareto, EqualErrorKeepsTheCheaperAndNaNIsNeverOnTheFront) {
  const std::vector<CostError> p{{3, 1}, {2, 1}, {NAN, 0.0}, {0.5, NAN}};
  EXPECT_EQ(front(p), (std::vector<std::size_t>{1}));
  EXPECT_TRUE(front({}).empty());
}

TEST(BenchPareto, MarksEveryRowOfAFrontConfigurationPerCase) {
  const auto row = [](const char* c, const char* knob, double ms, double rms, double flip) {
    BenchRow r;
    r.case_name = c;
    r.knob = knob;
    r.median_ms = ms;
    r.rms = rms;
    r.flip_mean = flip;
    return r;
  };
  // Case a: (1, 0.3) and (2, 0.1) on both fronts; (3, 0.2) on neither; the
  // second (2, 0.1) row is the same configuration under another knob.
  // Case b is judged on its own: its only row is its front.
  std::vector<BenchRow> rows{row("a", "x", 1, 0.3, 0.3), row("a", "y", 2, 0.1, 0.1), row("a", "z", 3, 0.2, 0.05),
                             row("a", "w", 2, 0.1, 0.1), row("b", "x", 10, 0.9, 0.9)};
  mark_pareto_fronts(rows);
  EXPECT_TRUE(rows[0].pareto_rms);
  EXPECT_TRUE(rows[1].pareto_rms);
  EXPECT_FALSE(rows[2].pareto_rms);
  EXPECT_TRUE(rows[2].pareto_flip);  // lowest FLIP of case a
  EXPECT_TRUE(rows[3].pareto_rms);
  EXPECT_TRUE(rows[4].pareto_rms);
  EXPECT_TRUE(rows[4].pareto_flip);
}

TEST(BenchTiming, MedianAndMinimum) {
  const Timing odd = summarize_times({5, 1, 3, 9, 7});
  EXPECT_DOUBLE_EQ(odd.median_ms, 5);
  EXPECT_DOUBLE_EQ(odd.min_ms, 1);
  const Timing even = summarize_times({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(even.median_ms, 2.5);
  EXPECT_DOUBLE_EQ(even.min_ms, 1);
  int calls[2] = {0, 0};
  std::vector<int> order;
  const auto frame = [&](int id) { return [&, id] { ++calls[id], order.push_back(id); }; };
  const std::vector<Timing> t = time_frames_interleaved({frame(0), frame(1)}, 5);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(calls[0], 6);  // one warm-up run each, then five timed rounds
  EXPECT_EQ(calls[1], 6);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1}));  // interleaved, round by round
  EXPECT_LE(t[0].min_ms, t[0].median_ms);
}

TEST(BenchCsv, QuotesFieldsWithCommasAndQuotes) {
  BenchRow r;
  r.case_name = "a,b";
  r.knob = "say \"hi\"";
  const std::string csv = to_csv({r});
  EXPECT_NE(csv.find("\"a,b\",\"say \"\"hi\"\"\","), std::string::npos) << csv;
}

suite::Suite paper_suite() { return suite::load_suite(fs::path(GOOCH_TEST_SOURCE_DIR) / "references" / "paper"); }

std::set<std::string> knobs_of(const std::vector<Configuration>& configs) {
  std::set<std::string> k;
  for (const Configuration& c : configs) k.insert(c.knob);
  return k;
}

TEST(BenchSweep, KnobsFollowTheCase) {
  const suite::Suite s = paper_suite();
  // gooch with lines on a procedural sphere: every knob.
  const auto gooch = sweep_case(*s.find("sphere-gooch"), true);
  EXPECT_EQ(knobs_of(gooch),
            (std::set<std::string>{"resolution", "msaa", "tessellation", "shading", "model", "format", "lines",
                                   "silhouettes"}));
  for (const Configuration& c : gooch) {
    if (c.knob != "resolution") {
      EXPECT_EQ(c.spec.width, base_resolution(true)) << c.knob << "=" << c.value;
    }
    if (c.knob == "shading") {
      EXPECT_TRUE(std::holds_alternative<lighting::TwoLightParams>(c.spec.lighting));
      EXPECT_EQ(std::get<lighting::TwoLightParams>(c.spec.lighting).per_vertex, c.value == "per_vertex");
    }
    if (c.knob == "lines" && c.value == "off") {
      EXPECT_FALSE(c.spec.edges.any());
    }
    if (c.knob == "silhouettes") {
      EXPECT_EQ(scene::to_string(c.spec.edges.silhouette_method), c.value);
      EXPECT_TRUE(c.spec.edges.silhouettes);
    }
  }
  // Every silhouette method, once each.
  std::vector<std::string> methods;
  for (const Configuration& c : gooch) {
    if (c.knob == "silhouettes") methods.push_back(c.value);
  }
  EXPECT_EQ(methods, scene::silhouette_method_names());
  // Phong without lines: no two-light knobs, no lines knob.
  EXPECT_EQ(knobs_of(sweep_case(*s.find("sphere-phong"), true)),
            (std::set<std::string>{"resolution", "msaa", "tessellation", "format"}));
  // The full sweep: three resolutions, samples 1, 2, 4, levels 2..6.
  int resolutions = 0, levels = 0;
  for (const Configuration& c : sweep_case(*s.find("part-gooch"), false)) {
    resolutions += c.knob == "resolution";
    levels += c.knob == "tessellation";
  }
  EXPECT_EQ(resolutions, 3);
  EXPECT_EQ(levels, 5);
  EXPECT_EQ(truth_tessellation(false), 6);
}

TEST(BenchCli, RepeatBelowFiveIsUsage) {
  const std::string cmd = std::string(GOOCH_BINARY) + " bench " + GOOCH_TEST_SOURCE_DIR +
                          "/references/paper --repeat 4 >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), int(ExitCode::usage));
}

std::vector<std::string> split_csv_line(const std::string& line) {
  // The test's rows hold no quoted commas (case and knob names are plain).
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      out.push_back(field);
      field.clear();
    } else {
      field += ch;
    }
  }
  out.push_back(field);
  return out;
}

TEST(BenchScale, FitRecoversThePowerOfAPowerLawPerSweep) {
  std::vector<ScalePoint> points;
  for (double size : {1e3, 1e4, 1e5, 1e6}) points.push_back({"pixels", size, 3.0 * std::pow(size, 1.5), 0});
  for (double size : {1.0, 2.0, 4.0}) points.push_back({"cases", size, 7.0 * size, 0});
  points.push_back({"triangles", 100, 5, 0});  // one size: no slope
  const ScaleFit pixels = fit_log_log(points, "pixels");
  EXPECT_NEAR(pixels.slope, 1.5, 1e-12);
  EXPECT_NEAR(pixels.intercept, std::log10(3.0), 1e-12);
  EXPECT_NEAR(fit_log_log(points, "cases").slope, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(fit_log_log(points, "triangles").slope));
}

class GlBench : public testing::GlTest {};

// The three sweeps at tiny sizes: each size measured, growing where it must
// (more triangles and cases cost more work, so their minimum grows), files written.
TEST_F(GlBench, ScaleModeSweepsTrianglesPixelsAndCasesAndPlotsThem) {
  const suite::Suite s = paper_suite();
  runner::GlCaseRenderer renderer(*context);
  const fs::path out = fs::temp_directory_path() / ("gooch-bench-scale-" + std::to_string(getpid()));
  fs::remove_all(out);
  ScaleOptions o;
  o.quick = true;
  o.repeat = 5;
  o.work_dir = out / "renders";
  const std::vector<ScalePoint> points = run_scale(s, *s.find("sphere-gooch"), renderer, o);
  std::map<std::string, std::vector<ScalePoint>> by_sweep;
  for (const ScalePoint& p : points) by_sweep[p.sweep].push_back(p);
  ASSERT_EQ(by_sweep.size(), scale_sweeps().size());
  for (const auto& [sweep, ps] : by_sweep) {
    ASSERT_EQ(ps.size(), 2u) << sweep;
    EXPECT_LT(ps[0].size, ps[1].size) << sweep;
    for (const ScalePoint& p : ps) EXPECT_GT(p.min_ms, 0.0) << sweep;
  }
  EXPECT_EQ(by_sweep["triangles"][0].size, 80.0);   // icosphere, 1 subdivision: 20 * 4
  EXPECT_EQ(by_sweep["triangles"][1].size, 320.0);  // 2 subdivisions
  EXPECT_EQ(by_sweep["pixels"][1].size, 32.0 * 32.0);
  EXPECT_EQ(by_sweep["cases"][1].size, 2.0);
  EXPECT_FALSE(fs::exists(o.work_dir));  // the renders were only timed
  const ScaleFiles files = write_scale_outputs(points, s.name, "sphere-gooch", out);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(files.json));
  EXPECT_EQ(j.at("points").size(), points.size());
  for (const std::string& sweep : scale_sweeps()) {
    EXPECT_NEAR(j.at("fits").at(sweep).at("slope").get<double>(), fit_log_log(points, sweep).slope, 1e-9) << sweep;
  }
  std::ifstream png(files.plot, std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_TRUE(fs::exists(out / "scale.csv"));
  fs::remove_all(out);
}

// A case without lines on `model` (procedural), 48x48 at `samples`, seen
// along `gaze`.
suite::CaseSpec floor_case(const std::string& lighting, const std::string& model, int samples,
                           const std::string& gaze) {
  const std::string text = "[[case]]\nname = \"c\"\nmodel = { procedural = \"" + model +
                           "\", tessellation = 2 }\nresolution = 48\nsamples = " + std::to_string(samples) +
                           "\nlighting = { model = \"" + lighting + "\" }\nedges = false\ncamera = { view_direction = " +
                           gaze + " }\n";
  return suite::parse_suite(text, "/tmp/floor/suite.toml").cases.at(0);
}

// The fair floor draws what the case draws, as GL counts it: the same
// primitives (GL_PRIMITIVES_GENERATED: the mesh once a surface pass, so two
// passes for two-light's highlights and one for a one-pass model, and the
// resolve's triangle when multisampled) and the
// same samples passing the depth test (GL_SAMPLES_PASSED), which holds only
// with the same depth test, culling and pass order. Seen from below (+z),
// the sphere's rings are drawn far side first, so a floor that drew the back
// faces the case culls would count the samples they pass (checked by
// breaking the floor's culling: the counts then differ).
TEST_F(GlBench, FairFloorDrawsTheCasesPassesWithItsDepthTestAndCulling) {
  runner::GlCaseRenderer renderer(*context);
  FloorRenderer floors;
  // The sphere is closed (back faces culled), the cylinder open (drawn).
  for (const std::string model : {"sphere", "cylinder"}) {
    for (const std::string gaze : {"[0, 0, -1]", "[0, 0, 1]"}) {
      for (const auto& [lighting, passes] :
           {std::pair<std::string, int>{"two_light", 2}, {"gooch", 1}, {"metal", 1}}) {
        for (int samples : {1, 4}) {
          const suite::CaseSpec c = floor_case(lighting, model, samples, gaze);
          const std::string what = model + " " + gaze + " " + lighting + " " + std::to_string(samples);
          const models::Mesh& mesh = renderer.mesh(c.model);
          const std::function<void()> floor = floors.constant_frame(c, mesh);
          renderer.context().make_current();
          testing::GlWorkQuery case_query;
          renderer.render(c);
          const testing::GlWork drawn = case_query.finish();
          testing::GlWorkQuery floor_query;
          floor();
          const testing::GlWork floor_drawn = floor_query.finish();
          // And at 4 samples the MSAA resolve's one triangle (a draw, render_target.h), in both.
          const std::uint64_t resolve = samples > 1 ? 1 : 0;
          EXPECT_EQ(drawn.primitives, std::uint64_t(passes) * mesh.triangle_count() + resolve) << what;
          EXPECT_EQ(floor_drawn.primitives, drawn.primitives) << what;
          EXPECT_GT(drawn.samples, 0u) << what;
          EXPECT_EQ(floor_drawn.samples, drawn.samples) << what;
        }
      }
    }
  }
}

TEST_F(GlBench, TinyRunWritesWellFormedTablesAndPlot) {
  const suite::Suite s = paper_suite();
  runner::GlCaseRenderer renderer(*context);
  BenchOptions o;
  o.case_glob = "sphere-gooch";
  o.quick = true;
  o.repeat = 5;
  o.truth_spp = 4;
  const std::vector<BenchRow> rows = run_bench(s, renderer, o);
  const std::size_t configurations = sweep_case(*s.find("sphere-gooch"), true).size();
  ASSERT_EQ(rows.size(), configurations);

  const fs::path out = fs::temp_directory_path() / ("gooch-bench-test-" + std::to_string(getpid()));
  fs::remove_all(out);
  const OutputFiles files = write_bench_outputs(rows, s.name, out);

  // CSV: the header, then one row a configuration, numbers where numbers belong.
  std::ifstream csv(files.csv);
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(split_csv_line(line), csv_columns());
  const std::set<std::string> numeric{"width", "height", "samples", "tessellation", "median_ms", "min_ms",
                                      "floor_constant_ms", "floor_constant_min_ms", "floor_clear_ms",
                                      "shading_cost", "rms", "max", "flip_mean"};
  const auto column = [](const std::string& name) {
    const auto& c = csv_columns();
    return std::size_t(std::find(c.begin(), c.end(), name) - c.begin());
  };
  std::size_t count = 0;
  bool any_front = false;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    ASSERT_EQ(f.size(), csv_columns().size()) << line;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!numeric.count(csv_columns()[i])) continue;
      char* end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      EXPECT_TRUE(end != f[i].c_str() && *end == '\0') << csv_columns()[i] << " = '" << f[i] << "'";
      EXPECT_TRUE(std::isfinite(v) && v >= 0) << csv_columns()[i] << " = " << v;
    }
    EXPECT_EQ(f[0], "sphere-gooch");
    any_front = any_front || f.at(column("pareto_rms")) == "true";
    // The shading cost is the frame's median over the constant floor's.
    EXPECT_NEAR(std::stod(f.at(column("shading_cost"))),
                std::stod(f.at(column("median_ms"))) / std::stod(f.at(column("floor_constant_ms"))), 1e-6);
    ++count;
  }
  EXPECT_EQ(count, rows.size());
  EXPECT_TRUE(any_front);

  // JSON: the same rows, every column a key.
  std::ifstream jf(files.json);
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j.at("suite"), "paper");
  ASSERT_EQ(j.at("rows").size(), rows.size());
  for (const nlohmann::json& r : j.at("rows")) {
    for (const std::string& c : csv_columns()) EXPECT_TRUE(r.contains(c)) << c;
    EXPECT_GT(r.at("median_ms").get<double>(), 0.0);
    EXPECT_GE(r.at("median_ms").get<double>(), r.at("min_ms").get<double>());
    EXPECT_GT(r.at("floor_constant_ms").get<double>(), 0.0);
    EXPECT_GE(r.at("floor_constant_ms").get<double>(), r.at("floor_constant_min_ms").get<double>());
    EXPECT_GT(r.at("floor_clear_ms").get<double>(), 0.0);
    EXPECT_GE(r.at("rms").get<double>(), 0.0);
    EXPECT_LE(r.at("rms").get<double>(), 1.0);
    EXPECT_LE(r.at("flip_mean").get<double>(), 1.0);
  }
  // Dropping the lines must cost accuracy against a truth that has them.
  double on = -1, off = -1;
  for (const BenchRow& r : rows) {
    if (r.knob == "lines") (r.value == "on" ? on : off) = r.rms;
  }
  EXPECT_GT(off, on);

  // The plot: a PNG file.
  std::ifstream png(files.plot, std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_TRUE(fs::exists(files.index));
  // The index page is styled by the one report style sheet, and by nothing else.
  const std::string index = testing::slurp(files.index);
  EXPECT_NE(index.find(std::string(report::report_asset("report.css"))), std::string::npos);
  EXPECT_NE(index.find("table.bench"), std::string::npos);
  EXPECT_EQ(index.find("<style"), index.rfind("<style")) << "one style element";
  EXPECT_NE(index.find("<table class=\"bench\">"), std::string::npos);

  // The silhouette methods: each row with lines has a line coverage error
  // against the truth's exact lines, and the offset method, whose line lies
  // inside the outline only, misses at least half of it by construction
  // while the exact method is near the truth.
  std::map<std::string, double> coverage_error, missed;
  for (const BenchRow& r : rows) {
    EXPECT_EQ(std::isnan(r.line_coverage_error), !r.lines) << r.knob << "=" << r.value;
    if (r.knob == "silhouettes") coverage_error[r.value] = r.line_coverage_error, missed[r.value] = r.line_missed;
  }
  ASSERT_EQ(coverage_error.size(), 3u);
  EXPECT_LT(coverage_error.at("exact"), coverage_error.at("backface_offset"));
  EXPECT_GE(missed.at("backface_offset"), 0.45);
  std::ifstream line_png(files.line_plot, std::ios::binary);
  char line_sig[8] = {};
  line_png.read(line_sig, 8);
  EXPECT_EQ(std::string(line_sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  fs::remove_all(out);
}

TEST_F(GlBench, KnobsSelectTheSweep) {
  const suite::Suite s = paper_suite();
  runner::GlCaseRenderer renderer(*context);
  BenchOptions o;
  o.case_glob = "part-lines-exact";
  o.quick = true;
  o.repeat = 5;
  o.truth_spp = 4;
  o.knobs = {"silhouettes"};
  const std::vector<BenchRow> rows = run_bench(s, renderer, o);
  ASSERT_EQ(rows.size(), 3u);
  for (const BenchRow& r : rows) {
    EXPECT_EQ(r.knob, "silhouettes");
    EXPECT_EQ(r.silhouettes, r.value);
  }
  o.knobs = {"colour"};
  try {
    run_bench(s, renderer, o);
    FAIL() << "an unknown knob must be a usage error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::usage);
    EXPECT_NE(std::string(e.what()).find("unknown knob 'colour'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gooch::bench
