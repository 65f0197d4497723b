// gooch check --profile end to end: the main thread's stages add up to the
// run's wall time, the other threads' are reported apart, and results.json
// and index.html carry the table.
//
// The margin: what no stage covers on the main thread is the loop between
// cases (building each case's record, the console line, starting the worker
// thread) and the set-up between stages; it must stay under 5% of the run
// after start-up, plus 20 ms. A stage left untimed (say, the read-back) would
// show as that much unaccounted time and fail; a worker's stage counted on
// the main thread would push the sum over the wall time and fail too.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

class GlProfile : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    dir = fs::temp_directory_path() / ("gooch-profile-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "suite");
    // Lines, MSAA, two models and meshes, a missing reference (encode and
    // write on the worker): every stage of a check.
    std::ofstream(dir / "suite" / "suite.toml")
        << "name = \"p\"\n[defaults]\nresolution = 96\nsamples = 4\n"
        << "[[case]]\nname = \"a\"\nmodel = { procedural = \"part\", tessellation = 2 }\n"
        << "lighting = { model = \"gooch\" }\nedges = true\n"
        << "[[case]]\nname = \"b\"\nmodel = { procedural = \"sphere\", tessellation = 3 }\n"
        << "lighting = { model = \"phong\" }\n"
        << "[[case]]\nname = \"c\"\nmodel = { procedural = \"teapot\", tessellation = 2 }\n"
        << "lighting = { model = \"metal\" }\nedges = true\n";
  }
  void TearDown() override {
    testing::GlTest::TearDown();
    fs::remove_all(dir);
  }
  fs::path dir;
};

double stage_ms(const nlohmann::json& stages, const std::string& name, const char* thread) {
  for (const nlohmann::json& s : stages) {
    if (s["stage"] == name) return s[thread].get<double>();
  }
  return -1.0;
}

TEST_F(GlProfile, MainThreadStagesAddUpToTheWallTime) {
  const auto t0 = std::chrono::steady_clock::now();
  const testing::GoochRun r =
      testing::run_gooch({"check", (dir / "suite").string(), "--out", (dir / "out").string(), "--profile"});
  const double outside_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 3) << r.err;  // missing references
  EXPECT_NE(r.out.find("profile: wall"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unaccounted"), std::string::npos);

  const nlohmann::json results = nlohmann::json::parse(testing::slurp(dir / "out" / "results.json"));
  ASSERT_TRUE(results.contains("profile"));
  const nlohmann::json& p = results["profile"];
  const double wall = p["wall_ms"].get<double>();
  double main = 0, other = 0;
  for (const nlohmann::json& s : p["stages"]) {
    main += s["main_ms"].get<double>();
    other += s["other_ms"].get<double>();
  }
  const double start_up = stage_ms(p["stages"], "start-up", "main_ms");
  ASSERT_GE(start_up, 0.0);
  // The wall clock is the process's own (from its start, to 10 ms); the
  // test's clock, started before fork, must see at least as much.
  EXPECT_LE(wall, outside_ms + 10.0);
  EXPECT_LE(main, wall + 1.0) << "a stage was counted twice";
  // At most 5% of the time after start-up outside every stage: gooch's own
  // glue, which the sanitizer build slows more than the GL driver's stages
  // (tests/support/sanitizer.h).
  EXPECT_GE(main, wall - 0.05 * testing::kTimeFactor * (wall - start_up) - 20.0)
      << "unaccounted: " << wall - main << " ms of " << wall << "\n" << r.out;
  // The GL stages ran on the main thread; decoding, comparing and encoding
  // on the worker; a case's edge work on its own thread while the surface
  // was drawn (the main thread only waited for it).
  for (const char* stage : {"context", "program compile", "mesh generate", "upload", "draw", "lines", "resolve",
                            "readback", "wait for worker"}) {
    EXPECT_GT(stage_ms(p["stages"], stage, "main_ms"), 0.0) << stage;
  }
  for (const char* stage : {"compare", "encode", "weld and adjacency", "edge classification", "silhouettes"}) {
    EXPECT_GT(stage_ms(p["stages"], stage, "other_ms"), 0.0) << stage;
  }
  for (const char* stage : {"weld and adjacency", "edge classification", "silhouettes"}) {
    EXPECT_EQ(stage_ms(p["stages"], stage, "main_ms"), 0.0) << stage;
  }
  EXPECT_GT(other, 0.0);

  // Per case: each case's own stages, in results.json and in the report.
  ASSERT_EQ(results["cases"].size(), 3u);
  for (const nlohmann::json& c : results["cases"]) {
    ASSERT_TRUE(c.contains("profile")) << c["name"];
    EXPECT_GT(stage_ms(c["profile"], "draw", "main_ms"), 0.0) << c["name"];
    EXPECT_GT(stage_ms(c["profile"], "readback", "main_ms"), 0.0) << c["name"];
    // The edge thread's time is its case's (per case, main_ms holds both threads').
    if (c["name"] == "b") {
      EXPECT_LE(stage_ms(c["profile"], "silhouettes", "main_ms"), 0.0);
    } else {
      EXPECT_GT(stage_ms(c["profile"], "silhouettes", "main_ms"), 0.0) << c["name"];
    }
  }
  const std::string html = testing::slurp(dir / "out" / "index.html");
  EXPECT_NE(html.find("class=\"profile\""), std::string::npos);
  EXPECT_NE(html.find("weld and adjacency"), std::string::npos);
}

TEST_F(GlProfile, WithoutTheFlagNothingIsRecorded) {
  const testing::GoochRun r = testing::run_gooch({"check", (dir / "suite").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.out.find("profile: wall"), std::string::npos);
  const nlohmann::json results = nlohmann::json::parse(testing::slurp(dir / "out" / "results.json"));
  EXPECT_FALSE(results.contains("profile"));
  EXPECT_FALSE(results["cases"][0].contains("profile"));
}

}  // namespace
}  // namespace gooch
