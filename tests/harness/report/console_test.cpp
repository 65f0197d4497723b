// Tests of harness/report/console: the case line, the summary phrase CI
// greps for, and no progress output on a non-terminal.
#include "harness/report/console.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

#include "tests/harness/report/sample_results.h"

namespace gooch::report {
namespace {

TEST(Console, CaseLine) {
  const RunResults run = testing::sample_run();
  // sample: rms 0.1/3, max 0.031 at (10,20) in channel 1, 12.25 + 0.5 ms.
  EXPECT_EQ(case_line(run.cases[0]), "PASS  paper/sphere-gooch  rms 0.03333 max 0.031 @ (10,20) G flip 0.015  12.8 ms");
  EXPECT_EQ(case_line(run.cases[4]), "ERROR paper/broken  12.8 ms  - cannot load mesh 'x.obj'");
}

TEST(Console, OnlyKeyedBaselinesAreNamedOnTheCaseLine) {
  CaseResult c;
  c.suite = "paper";
  c.name = "sphere";
  c.baseline = "sphere.png";
  EXPECT_EQ(case_line(c).find("baseline"), std::string::npos) << case_line(c);
  c.baseline = "sphere@softpipe.png";
  c.baseline_key = "softpipe";
  EXPECT_NE(case_line(c).find("[baseline sphere@softpipe.png (renderer key softpipe)]"), std::string::npos)
      << case_line(c);
  c.baseline_key.clear();
  c.baseline = "sphere.png";
  c.tolerance_key = "llvmpipe-128";
  EXPECT_NE(case_line(c).find("[baseline sphere.png (default); tolerance for llvmpipe-128]"), std::string::npos)
      << case_line(c);
}

TEST(Console, SummaryLineFormat) {
  const RunResults run = testing::sample_run();
  const std::string line = summary_line(run);
  EXPECT_EQ(line, "2 passed, 1 failed, 1 warned, 1 missing references, 1 errors, 1 unchanged");
  EXPECT_TRUE(std::regex_search(line, std::regex("^[0-9]+ passed, [0-9]+ failed")));
  EXPECT_EQ(summary_line(RunResults{}).rfind("0 passed, 0 failed", 0), 0u);
}

std::string captured(bool terminal) {
  std::FILE* f = std::tmpfile();
  {
    ConsoleProgress progress(f, 2, terminal);
    CaseResult c = testing::sample_case("a", Status::pass);
    progress.start(c.id());
    progress.finish(c);
    progress.start("paper/b");
  }
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  std::fclose(f);
  return out;
}

TEST(Console, WarningsFollowTheirCaseLine) {
  std::FILE* f = std::tmpfile();
  {
    ConsoleProgress progress(f, 1, false);
    progress.finish(testing::sample_run().cases[0]);
  }
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  std::fclose(f);
  EXPECT_NE(out.find("PASS  paper/sphere-gooch"), std::string::npos) << out;
  EXPECT_NE(out.find("\n      warning: faces are wound <inward> & \"odd\"\n      warning: 2 edges have more than two faces\n"),
            std::string::npos)
      << out;
}

TEST(Console, ProgressOnlyOnATerminal) {
  std::FILE* file = std::tmpfile();
  EXPECT_FALSE(ConsoleProgress(file, 1).terminal());  // a file is not a terminal
  std::fclose(file);
  EXPECT_EQ(captured(false), "PASS  paper/a  12.8 ms\n");
  const std::string tty = captured(true);
  EXPECT_NE(tty.find("[1/2] paper/a"), std::string::npos);
  EXPECT_NE(tty.find("\r\033[KPASS  paper/a"), std::string::npos);
}

}  // namespace
}  // namespace gooch::report

namespace gooch::report {
namespace {

TEST(Console, SkipAndFlakyHaveTheirLabelsAndAreCountedWhereThereAreSome) {
  EXPECT_STREQ(status_label(Status::skip), "SKIP");
  EXPECT_STREQ(status_label(Status::flaky), "FLAKY");
  EXPECT_STREQ(status_label(Status::unchanged), "SAME");
  RunResults run;
  for (Status s : {Status::pass, Status::flaky, Status::skip, Status::skip}) {
    CaseResult c;
    c.status = s;
    run.cases.push_back(c);
  }
  EXPECT_EQ(summary_line(run), "1 passed, 0 failed, 0 warned, 0 missing references, 0 errors, 0 unchanged, 1 flaky, 2 skipped");
  // The worst status decides the exit code: flaky as warn, skip as pass.
  EXPECT_EQ(run.worst(), Status::flaky);
  EXPECT_EQ(exit_code(Status::flaky), ExitCode::warn);
  EXPECT_EQ(exit_code(Status::skip), ExitCode::ok);
  EXPECT_EQ(worst(Status::skip, Status::warn), Status::warn);
  EXPECT_EQ(worst(Status::flaky, Status::fail), Status::fail);
  EXPECT_EQ(worst(Status::pass, Status::skip), Status::skip);
  EXPECT_EQ(parse_status("flaky"), Status::flaky);
  EXPECT_EQ(parse_status("skip"), Status::skip);
}

TEST(Console, WhatWasChangedFollowsTheCaseLine) {
  CaseResult c;
  c.suite = "paper";
  c.name = "sphere";
  c.adjustments = {"samples 4 -> 1: GL_MAX_SAMPLES is 1"};
  std::FILE* f = std::tmpfile();
  ConsoleProgress progress(f, 1, false);
  progress.finish(c);
  std::rewind(f);
  char buf[512] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_NE(std::string(buf, n).find("\n      changed: samples 4 -> 1: GL_MAX_SAMPLES is 1\n"), std::string::npos)
      << std::string(buf, n);
}

// A case that did not pass names the suite line that defines it; one that
// passed does not.
TEST(Console, CasesThatDidNotPassNameTheirSuiteLine) {
  RunResults run = testing::sample_run();
  CaseResult c = run.cases[2];  // fail, at references/paper/suite.toml:42
  EXPECT_EQ(case_line(c).substr(case_line(c).size() - 35), "  at references/paper/suite.toml:42") << case_line(c);
  c.status = Status::warn;
  EXPECT_NE(case_line(c).find("  at references/paper/suite.toml:42"), std::string::npos);
  c.status = Status::pass;
  EXPECT_EQ(case_line(c).find(" at references"), std::string::npos) << case_line(c);
  c.status = Status::fail;
  c.suite_file.clear();  // results read from an older file: nothing to name
  EXPECT_EQ(case_line(c).find(" at "), std::string::npos) << case_line(c);
}

}  // namespace
}  // namespace gooch::report
