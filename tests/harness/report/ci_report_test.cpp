// Tests of harness/report/ci_report: GitHub's annotations and step summary.
#include "harness/report/ci_report.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/harness/report/sample_results.h"

namespace gooch::report {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CiReport, AutoDetectsGithubThenGitlab) {
  EXPECT_EQ(ci_system("auto", "true", nullptr), CiSystem::github);
  EXPECT_EQ(ci_system("auto", nullptr, "true"), CiSystem::gitlab);
  EXPECT_EQ(ci_system("auto", nullptr, nullptr), CiSystem::none);
  EXPECT_EQ(ci_system("auto", "false", "1"), CiSystem::none);
  EXPECT_EQ(ci_system("none", "true", "true"), CiSystem::none);
  EXPECT_EQ(ci_system("gitlab", "true", nullptr), CiSystem::gitlab);
}

TEST(CiReport, WorkflowCommandEscapes) {
  EXPECT_EQ(github_escape_data("50% a\r\nb:c,d"), "50%25 a%0D%0Ab:c,d");
  EXPECT_EQ(github_escape_property("50% a\nb:c,d"), "50%25 a%0Ab%3Ac%2Cd");
}

// One ::error per failing, missing-reference or error case, one ::warning
// per warn or flaky case, none for the others, at the case's suite line.
TEST(CiReport, AnnotationsAtTheSuiteLineOfEveryCaseThatDidNotPass) {
  RunResults run = testing::sample_run();
  run.cases.push_back(testing::sample_case("again", Status::flaky));
  for (CaseResult& c : run.cases) {
    if (c.suite_file.empty()) c.suite_file = "references/paper/suite.toml";
    if (c.line == 0) c.line = 7;
  }
  const std::vector<std::string> lines = lines_of(github_annotations(run, ""));
  ASSERT_EQ(lines.size(), 5u) << github_annotations(run, "");
  int errors = 0, warnings = 0;
  for (const std::string& l : lines) {
    errors += l.rfind("::error file=references/paper/suite.toml,line=", 0) == 0;
    warnings += l.rfind("::warning file=references/paper/suite.toml,line=7,", 0) == 0;
  }
  EXPECT_EQ(errors, 3);
  EXPECT_EQ(warnings, 2);
  // Worst first: the error case, then the missing reference, then the failure.
  EXPECT_EQ(lines[0],
            "::error file=references/paper/suite.toml,line=7,title=paper/broken (error)::error: cannot load mesh 'x.obj'");
  const std::string& fail = lines[2];
  EXPECT_EQ(fail.rfind("::error file=references/paper/suite.toml,line=42,title=paper/torus <metal> & \"quotes\" 'too' "
                       "(fail)::fail: 12 pixels differ",
                       0),
            0u)
      << fail;
  EXPECT_NE(fail.find("%0Arms 0.03333, max 0.031 at (10,20)"), std::string::npos) << fail;
  EXPECT_NE(fail.find("%0Abaseline: torus~20~3Cmetal~3E@llvmpipe-128.png (renderer key llvmpipe-128)"), std::string::npos)
      << fail;
}

TEST(CiReport, AnAbsoluteSuitePathIsMadeRelativeToTheWorkspace) {
  RunResults run;
  run.cases = {testing::sample_case("a", Status::fail)};
  run.cases[0].suite_file = "/home/runner/work/repo/repo/suites/s.toml";
  run.cases[0].line = 3;
  EXPECT_EQ(github_annotations(run, "/home/runner/work/repo/repo").rfind("::error file=suites/s.toml,line=3,", 0), 0u);
  EXPECT_EQ(github_annotations(run, "/elsewhere").rfind("::error file=/home/runner/work/repo/repo/suites/s.toml,", 0), 0u);
}

TEST(CiReport, SummaryCountsTheKeyTheReportAndATableOfWhatDidNotPass) {
  const RunResults run = testing::sample_run();
  SummaryOptions o;
  o.report = "out/check/paper/index.html";
  o.run_url = "https://github.com/o/r/actions/runs/5";
  o.blob_url = "https://github.com/o/r/blob/abc";
  const std::string md = github_summary(run, o);
  EXPECT_EQ(md.rfind("## gooch check: paper: error\n", 0), 0u) << md;
  EXPECT_NE(md.find("| pass | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| fail | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| all | 7 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Renderer key: llvmpipe-256-avx2-mesa22.3.6\n"), std::string::npos) << md;
  EXPECT_NE(md.find("Report: out/check/paper/index.html, in the artifacts of [this run](https://github.com/o/r/actions/runs/5)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### Cases that did not pass (4)"), std::string::npos) << md;
  // The failing case's row: its suite line linked into the repository, the
  // metrics, the baseline, the reason.
  EXPECT_NE(md.find("[references/paper/suite.toml:42](https://github.com/o/r/blob/abc/references/paper/suite.toml#L42)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("rms 0.03333, max 0.031 at \\(10,20\\)"), std::string::npos) << md;
  EXPECT_EQ(md.find("more cases that did not pass are not listed"), std::string::npos);
}

// Names and messages come from a suite: nothing in them becomes an image,
// a link, HTML or a new table cell.
TEST(CiReport, SummaryEscapesWhatTheSuiteWrote) {
  RunResults run;
  run.suite = "s";
  CaseResult c = testing::sample_case("![x](data:image/png;base64,AAAA)", Status::fail);
  c.message = "<img src=x onerror=alert(1)> | cell `code` *em* [l](http://e) &amp; $x$\nsecond line";
  run.cases = {c};
  const std::string md = github_summary(run, {});
  EXPECT_EQ(md.find("!["), std::string::npos) << md;
  EXPECT_EQ(md.find("](data:"), std::string::npos) << md;
  for (std::size_t at = md.find('<'); at != std::string::npos; at = md.find('<', at + 1)) {
    EXPECT_EQ(md[at - 1], '\\') << "unescaped < at " << at << ": " << md;
  }
  EXPECT_NE(md.find("\\!\\[x\\]\\(data:image/png;base64,AAAA\\)"), std::string::npos) << md;
  EXPECT_NE(md.find("\\<img src=x onerror=alert\\(1\\)\\> \\| cell \\`code\\` \\*em\\* \\[l\\]\\(http://e\\) \\&amp; "
                    "\\$x\\$ second line"),
            std::string::npos)
      << md;
  // Every row still has its 7 cell borders (6 columns): no '|' of the text split a cell.
  for (const std::string& line : lines_of(md)) {
    if (line.rfind("| \\!", 0) != 0) continue;
    int borders = 0;
    for (std::size_t i = 0; i < line.size(); ++i) borders += line[i] == '|' && (i == 0 || line[i - 1] != '\\');
    EXPECT_EQ(borders, 7) << line;
  }
}

TEST(CiReport, MarkdownCellCutsAtACharacterBoundary) {
  EXPECT_EQ(markdown_cell("abc", 10), "abc");
  EXPECT_EQ(markdown_cell("abcdefghijkl", 8), "abcde...");
  // "é" is two bytes: never half of it.
  const std::string cut = markdown_cell("aaaaaé€xyz", 9);
  EXPECT_LE(cut.size(), 9u);
  EXPECT_EQ(cut.substr(cut.size() - 3), "...");
  EXPECT_TRUE(cut == "aaaaaé..." || cut == "aaaaa...") << cut;
  // Never a lone backslash before the mark.
  EXPECT_EQ(markdown_cell("aaaa*bbbb", 8), "aaaa...");
}

// A run of 10,000 cases with 1,000 failures, each with a long message:
// the summary stays within GitHub's 1 MiB and says how many it left out.
RunResults big_run(int cases, int failing, std::size_t message_bytes) {
  RunResults run;
  run.suite = "big";
  run.renderer_key = "llvmpipe-256-avx512-mesa22.3.6";
  for (int i = 0; i < cases; ++i) {
    CaseResult c = testing::sample_case("case-" + std::to_string(i), i < failing ? Status::fail : Status::pass);
    c.suite = "big";
    c.suite_file = "suites/big/suite.toml";
    c.line = 4 * i + 1;
    if (i < failing) {
      c.message = std::string(message_bytes, 'x');
      CompareResults m;
      m.rms = 0.01;
      m.max_error = 0.5;
      m.fraction_failing = 0.02;
      c.metrics = m;
      c.baseline = "case-" + std::to_string(i) + ".png";
    }
    run.cases.push_back(std::move(c));
  }
  return run;
}

int listed_rows(const std::string& md) {
  int rows = 0;
  for (const std::string& line : lines_of(md)) rows += line.rfind("| big/case-", 0) == 0;
  return rows;
}

TEST(CiReport, SummaryStaysWithinTheBudgetWhateverTheSuiteSize) {
  SummaryOptions o;
  o.blob_url = "https://github.com/o/r/blob/abc";
  // Short messages: all 1,000 rows fit.
  const std::string all = github_summary(big_run(10000, 1000, 60), o);
  EXPECT_LE(all.size(), kGithubSummaryLimit);
  EXPECT_EQ(listed_rows(all), 1000);
  EXPECT_NE(all.find("| fail | 1000 |"), std::string::npos);
  EXPECT_NE(all.find("| pass | 9000 |"), std::string::npos);

  // Messages of 5 KB are cut to a cell's 400 bytes, and rows stop at the budget.
  const std::string cut = github_summary(big_run(10000, 1000, 5000), o);
  EXPECT_LE(cut.size(), kGithubSummaryLimit);
  const int shown = listed_rows(cut);
  EXPECT_EQ(shown, 1000);  // 1,000 rows of ~0.6 KB fit in 1 MiB
  for (const std::string& line : lines_of(cut)) EXPECT_LE(line.size(), 4u * 400 + 400) << line.substr(0, 80);

  // A tighter budget (what a file already half full leaves): fewer rows,
  // the count of the others, and never a byte over.
  for (std::size_t budget : {std::size_t(1) << 16, std::size_t(5000), std::size_t(700)}) {
    o.budget = budget;
    const std::string md = github_summary(big_run(10000, 1000, 5000), o);
    EXPECT_LE(md.size(), budget);
    const int rows = listed_rows(md);
    EXPECT_LT(rows, 1000);
    EXPECT_NE(md.find(std::to_string(1000 - rows) + " more cases that did not pass are not listed"), std::string::npos)
        << budget << "\n" << md.substr(0, 2000);
  }
  o.budget = 40;  // not even the heading
  EXPECT_EQ(github_summary(big_run(10, 1, 10), o), "");
}

}  // namespace
}  // namespace gooch::report
