// Tests of harness/report/durations: recorded times from a results.json or
// a durations file, by suite.
#include "harness/report/durations.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/report/json_results.h"
#include "tests/harness/report/sample_results.h"

namespace gooch::report {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("gooch-durations-test-" + std::to_string(getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(Durations, ARunRecordsRenderPlusCompareOfEveryCaseItRan) {
  const RunResults run = testing::sample_run();
  const Durations d = durations_of(run);
  EXPECT_EQ(d.size(), run.cases.size() - 1);  // the unchanged case did not run
  EXPECT_EQ(d.count("paper/skipped"), 0u);
  EXPECT_DOUBLE_EQ(d.at("paper/sphere-gooch"), 12.25 + 0.5);
}

TEST(Durations, ReadFromResultsJsonOrADurationsFile) {
  const TempDir dir;
  RunResults run = testing::sample_run();
  run.cases[0].render_ms = 800;
  write_results((dir.path / "results.json").string(), run);
  const Durations from_results = read_durations((dir.path / "results.json").string());
  EXPECT_DOUBLE_EQ(from_results.at("paper/sphere-gooch"), 800.5);

  Durations d = from_results;
  d["other/x"] = 3;
  write_durations((dir.path / "durations.json").string(), d);
  EXPECT_EQ(read_durations((dir.path / "durations.json").string()), d);
  const auto paper = suite_durations(d, "paper");
  EXPECT_EQ(paper.size(), from_results.size());
  EXPECT_DOUBLE_EQ(paper.at("sphere-gooch"), 800.5);
  EXPECT_EQ(suite_durations(d, "other").size(), 1u);
  EXPECT_TRUE(suite_durations(d, "pap").empty());  // a prefix of a suite's name is not that suite
}

TEST(Durations, MalformedFilesNameTheFileAndField) {
  const TempDir dir;
  const auto error_of = [&](const std::string& text) {
    const fs::path p = dir.path / "bad.json";
    write_text_atomically(p, text);
    try {
      read_durations(p.string());
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input);
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(error_of("{").find("bad.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"format": "gooch-durations", "version": 1, "cases": {"s/a": "fast"}})")
                .find("bad.json: cases.s/a: expected milliseconds >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "gooch-durations", "version": 1, "cases": {"s/a": -4}})")
                .find("expected milliseconds >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "gooch-durations", "version": 7, "cases": {}})").find("bad.json: version"),
            std::string::npos);
  // Anything else is read as results.json, whose reader names the field.
  EXPECT_NE(error_of("{}").find("bad.json: cases: missing"), std::string::npos);
}

}  // namespace
}  // namespace gooch::report
