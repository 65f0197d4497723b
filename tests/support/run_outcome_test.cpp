// tests/support/empty_run.h: the shared test main fails a run that selects
// no test case, and only that.
#include "tests/support/empty_run.h"

#include <gtest/gtest.h>

namespace gooch::testing {
namespace {

TEST(EmptyRun, ARunThatSelectsNoTestFailsAndSaysWhy) {
  EXPECT_EQ(empty_run_reason("build/ci/tests/compare_tests", false, 0, "Absent.Case"),
            "build/ci/tests/compare_tests: the filter 'Absent.Case' selects no test case; "
            "a run that tests nothing fails");
}

TEST(EmptyRun, ARunOfOneTestOrAListingDoesNotFail) {
  EXPECT_EQ(empty_run_reason("t", false, 1, "A.B"), "");
  EXPECT_EQ(empty_run_reason("t", false, 250, "*"), "");
  EXPECT_EQ(empty_run_reason("t", true, 0, "Absent.*"), "");  // --gtest_list_tests runs nothing by design
}

}  // namespace
}  // namespace gooch::testing
