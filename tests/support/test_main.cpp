// Shared main of every test binary: keeps Mesa's shader cache inside the
// build tree (CTest sets MESA_SHADER_CACHE_DIR; this covers direct runs), so
// tests write nothing under the user's home. A run whose filter selects no
// test case fails: an entry that runs nothing asserts nothing (GoogleTest
// 1.12 has no --gtest_fail_if_no_test_selected; tests/check_test_entries.cmake
// also catches such an entry before anything runs).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  setenv("MESA_SHADER_CACHE_DIR", GOOCH_BINARY_DIR "/mesa-shader-cache", 0);
  // Tests set uniforms strictly (harness/render/program.h), run by CTest or not.
  setenv("GOOCH_STRICT_UNIFORMS", "1", 0);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  if (!GTEST_FLAG_GET(list_tests) && ::testing::UnitTest::GetInstance()->test_to_run_count() == 0) {
    std::fprintf(stderr, "%s: the filter '%s' selects no test case; a run that tests nothing fails\n", argv[0],
                 GTEST_FLAG_GET(filter).c_str());
    return 1;
  }
  return rc;
}
