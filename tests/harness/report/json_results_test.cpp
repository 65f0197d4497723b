// Tests of harness/report/json_results: exact round trips, errors that name
// the file and field.
#include "harness/report/json_results.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness/core/error.h"
#include "tests/harness/report/sample_results.h"

namespace gooch::report {
namespace {

using testing::sample_case;
using testing::sample_run;

TEST(JsonResults, RoundTripIsExact) {
  const RunResults run = sample_run();
  const RunResults back = results_from_json(results_to_json(run), "memory");
  EXPECT_EQ(back, run);
  ASSERT_TRUE(back.cases[1].metrics);
  EXPECT_TRUE(std::isinf(back.cases[1].metrics->psnr));
  EXPECT_EQ(back.cases[0].metrics->rms, 0.1 / 3.0);
  EXPECT_EQ(back.cases[0].warnings.size(), 2u);  // equal above, and not vacuously
}

// The failing fraction is written under the name of what it holds:
// count_fail / pixels, after the shift test (it was "fraction_over", which
// read as count_over / pixels).
TEST(JsonResults, TheFailingFractionIsNamedForWhatItHolds) {
  RunResults run = sample_run();
  CompareResults& m = *run.cases[0].metrics;
  m.count_over = 30;
  m.count_fail = 12;
  m.fraction_failing = 12.0 / 100.0;
  const nlohmann::json j = nlohmann::json::parse(results_to_json(run));
  const nlohmann::json& metrics = j.at("cases").at(0).at("metrics");
  EXPECT_EQ(metrics.at("fraction_failing").get<double>(), 0.12);
  EXPECT_EQ(metrics.at("count_fail").get<std::size_t>(), 12u);
  EXPECT_FALSE(metrics.contains("fraction_over"));
}

TEST(JsonResults, RoundTripThroughAFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gooch-json-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "results.json").string();
  write_results(path, sample_run());
  EXPECT_EQ(read_results(path), sample_run());
  std::filesystem::remove_all(dir);
}

std::string error_of(const std::string& text) {
  try {
    results_from_json(text, "shard2.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    return e.what();
  }
  return "(no error)";
}

TEST(JsonResults, MalformedInputNamesFileAndField) {
  EXPECT_NE(error_of("{not json").find("shard2.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("[]").find("shard2.json: (top level): expected an object"), std::string::npos);
  EXPECT_NE(error_of("{}").find("shard2.json: cases: missing"), std::string::npos);
  EXPECT_NE(error_of(R"({"cases": [{"suite": "s", "name": "n", "status": "great"}]})").find("cases[0].status"),
            std::string::npos);
  const std::string bad_metric = R"({"cases": [{"suite": "s", "name": "n", "status": "pass",
      "metrics": {"width": 1, "height": 1, "size_mismatch": false, "mean_abs": 0, "rms": "x"}}]})";
  EXPECT_NE(error_of(bad_metric).find("shard2.json: cases[0].metrics.rms: expected a number"), std::string::npos)
      << error_of(bad_metric);
  EXPECT_NE(error_of(R"({"version": 99, "cases": []})").find("version"), std::string::npos);
  EXPECT_THROW(read_results("/nonexistent/results.json"), Error);
}

// A version 1 file (written before the rename) held the same value as
// "fraction_over" and still reads; a version 2 file must use the new name.
TEST(JsonResults, VersionOneFilesReadTheirFailingFraction) {
  RunResults run = sample_run();
  run.cases[0].metrics->fraction_failing = 0.25;
  nlohmann::json j = nlohmann::json::parse(results_to_json(run));
  EXPECT_EQ(j.at("version").get<int>(), 2);
  for (nlohmann::json& c : j["cases"]) {
    if (!c.contains("metrics")) continue;
    nlohmann::json& metrics = c["metrics"];
    metrics["fraction_over"] = metrics.at("fraction_failing");
    metrics.erase("fraction_failing");
  }
  EXPECT_NE(error_of(j.dump()).find("cases[0].metrics.fraction_failing"), std::string::npos) << error_of(j.dump());
  j["version"] = 1;
  const RunResults back = results_from_json(j.dump(), "v1.json");
  EXPECT_EQ(back.cases[0].metrics->fraction_failing, 0.25);
  EXPECT_EQ(back, run);
}

TEST(JsonResults, WarningsAreAnArrayOfStringsAndOptional) {
  const nlohmann::json j = nlohmann::json::parse(results_to_json(sample_run()));
  EXPECT_EQ(j["cases"][0]["warnings"][0], "faces are wound <inward> & \"odd\"");
  EXPECT_TRUE(j["cases"][1]["warnings"].is_array());
  EXPECT_TRUE(j["cases"][1]["warnings"].empty());
  // Files written before warnings existed read with none; a wrong type is named.
  EXPECT_TRUE(results_from_json(R"({"cases": [{"suite": "s", "name": "a", "status": "pass"}]})", "old.json")
                  .cases[0]
                  .warnings.empty());
  EXPECT_NE(error_of(R"({"cases": [{"suite": "s", "name": "a", "status": "pass", "warnings": [1]}]})")
                .find("shard2.json: cases[0].warnings[0]: expected a string"),
            std::string::npos);
}

TEST(JsonResults, WorstAndCounts) {
  const RunResults run = sample_run();
  EXPECT_EQ(run.worst(), Status::error);
  const auto counts = run.counts();
  EXPECT_EQ(counts.at(Status::pass), 2);
  EXPECT_EQ(counts.at(Status::fail), 1);
  EXPECT_EQ(counts.at(Status::unchanged), 1);
  EXPECT_EQ(RunResults{}.worst(), Status::pass);
}

}  // namespace
}  // namespace gooch::report
