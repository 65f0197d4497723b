// Shared main of every test binary: keeps Mesa's shader cache inside the
// build tree (CTest sets MESA_SHADER_CACHE_DIR; this covers direct runs), so
// tests write nothing under the user's home. A run whose filter selects no
// test case fails (tests/support/empty_run.h; tests/check_test_entries.cmake
// also catches a CTest entry that would select none before anything runs).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/support/empty_run.h"

int main(int argc, char** argv) {
  setenv("MESA_SHADER_CACHE_DIR", GOOCH_BINARY_DIR "/mesa-shader-cache", 0);
  // Tests set uniforms strictly (harness/render/program.h), run by CTest or not.
  setenv("GOOCH_STRICT_UNIFORMS", "1", 0);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  const std::string why = gooch::testing::empty_run_reason(argv[0], GTEST_FLAG_GET(list_tests),
                                                           ::testing::UnitTest::GetInstance()->test_to_run_count(),
                                                           GTEST_FLAG_GET(filter));
  if (!why.empty()) {
    std::fprintf(stderr, "%s\n", why.c_str());
    return 1;
  }
  return rc;
}
