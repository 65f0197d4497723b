#pragma once
// The rules of tests/support/test_main.cpp, which turn what GoogleTest ran
// into the binary's exit status as CTest reads it:
//   - a run whose filter selects no test case fails (1): an entry that runs
//     nothing asserts nothing (GoogleTest 1.12 has no
//     --gtest_fail_if_no_test_selected); a listing (--gtest_list_tests) runs
//     nothing by design and is not failed;
//   - under CI=true a skipped test of a GL suite (named Gl*) fails (1): CI
//     must prove the GL paths, never skip them;
//   - a run that fails keeps GoogleTest's status;
//   - a run in which every selected test skipped exits 77, which CTest
//     reports as skipped (SKIP_RETURN_CODE, cmake/GoochTesting.cmake), never
//     as passed.

#include <string>
#include <string_view>
#include <vector>

namespace gooch::testing {

inline constexpr int kSkipExitCode = 77;

struct RunTally {
  bool listing = false;                   // --gtest_list_tests
  int selected = 0;                       // test cases the filter selected
  int skipped = 0;                        // of those, skipped
  std::vector<std::string> skipped_gl;    // the skipped ones of Gl* suites, as Suite.Name
  bool in_ci = false;                     // CI=true
};

struct RunOutcome {
  int exit_code = 0;
  std::string message;  // why the status differs from GoogleTest's; "" when it does not
};

// `gtest_status` is RUN_ALL_TESTS()'s result; `program` and `filter` name the run in messages.
inline RunOutcome run_outcome(int gtest_status, const RunTally& t, std::string_view program,
                              std::string_view filter) {
  const std::string who(program);
  if (t.listing) return {gtest_status, ""};
  if (t.selected == 0) {
    return {1, who + ": the filter '" + std::string(filter) + "' selects no test case; a run that tests nothing fails"};
  }
  if (t.in_ci && !t.skipped_gl.empty()) {
    std::string names;
    for (const std::string& n : t.skipped_gl) names += "\n  " + n;
    return {1, who + ": CI=true and " + std::to_string(t.skipped_gl.size()) +
                   " GL test(s) skipped; in CI every GL test must run:" + names};
  }
  if (gtest_status != 0) return {gtest_status, ""};
  if (t.skipped == t.selected) {
    return {kSkipExitCode, who + ": all " + std::to_string(t.selected) + " selected test(s) skipped (exit " +
                               std::to_string(kSkipExitCode) + ": CTest reports the entry as skipped)"};
  }
  return {0, ""};
}

}  // namespace gooch::testing
