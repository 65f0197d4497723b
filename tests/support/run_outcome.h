#pragma once
// The rule of tests/support/test_main.cpp: a run of a test binary whose
// filter selects no test case fails, because an entry that runs nothing
// asserts nothing (GoogleTest 1.12 has no --gtest_fail_if_no_test_selected).
// A listing (--gtest_list_tests) runs nothing by design and is not failed.

#include <string>
#include <string_view>

namespace gooch::testing {

// Why the run of `program` fails for testing nothing, or "" when it runs a
// test (or only lists them).
inline std::string empty_run_reason(std::string_view program, bool listing, int tests_to_run,
                                    std::string_view filter) {
  if (listing || tests_to_run > 0) return "";
  return std::string(program) + ": the filter '" + std::string(filter) +
         "' selects no test case; a run that tests nothing fails";
}

}  // namespace gooch::testing
