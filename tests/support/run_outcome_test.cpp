// tests/support/run_outcome.h: how the shared test main turns what ran into
// the binary's exit status. tests/support/main_probe.cmake runs the real main.
#include "tests/support/run_outcome.h"

#include <gtest/gtest.h>

namespace gooch::testing {
namespace {

RunTally tally(int selected, int skipped, std::vector<std::string> gl = {}, bool ci = false) {
  RunTally t;
  t.selected = selected;
  t.skipped = skipped;
  t.skipped_gl = std::move(gl);
  t.in_ci = ci;
  return t;
}

TEST(RunOutcome, ARunThatSelectsNoTestFailsAndSaysWhy) {
  const RunOutcome o = run_outcome(0, tally(0, 0), "build/ci/tests/compare_tests", "Absent.Case");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.message,
            "build/ci/tests/compare_tests: the filter 'Absent.Case' selects no test case; "
            "a run that tests nothing fails");
}

TEST(RunOutcome, AListingRunsNothingByDesign) {
  RunTally t = tally(0, 0);
  t.listing = true;
  EXPECT_EQ(run_outcome(0, t, "t", "Absent.*").exit_code, 0);
}

TEST(RunOutcome, ARunOfTestsKeepsGoogleTestsStatus) {
  EXPECT_EQ(run_outcome(0, tally(1, 0), "t", "A.B").exit_code, 0);
  EXPECT_EQ(run_outcome(0, tally(250, 3), "t", "*").exit_code, 0);  // some skipped, others ran
  EXPECT_EQ(run_outcome(1, tally(250, 0), "t", "*").exit_code, 1);
  EXPECT_EQ(run_outcome(1, tally(2, 1), "t", "*").exit_code, 1);  // a failure outranks the skip
}

TEST(RunOutcome, EveryTestSkippedIsExit77) {
  const RunOutcome o = run_outcome(0, tally(4, 4), "t", "Gl*");
  EXPECT_EQ(o.exit_code, 77);
  EXPECT_NE(o.message.find("all 4 selected test(s) skipped"), std::string::npos) << o.message;
}

TEST(RunOutcome, AGlSkipFailsInCiOnly) {
  EXPECT_EQ(run_outcome(0, tally(3, 1, {"GlA.B"}, false), "t", "Gl*").exit_code, 0);
  const RunOutcome o = run_outcome(0, tally(3, 1, {"GlA.B"}, true), "t", "Gl*");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.message.find("CI=true and 1 GL test(s) skipped"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("\n  GlA.B"), std::string::npos) << o.message;
  EXPECT_EQ(run_outcome(0, tally(3, 1, {}, true), "t", "*").exit_code, 0);  // a unit skip may stand in CI
}

}  // namespace
}  // namespace gooch::testing
