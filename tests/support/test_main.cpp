// Shared main of every test binary: keeps Mesa's shader cache inside the
// build tree (CTest sets MESA_SHADER_CACHE_DIR; this covers direct runs), so
// tests write nothing under the user's home, and turns what ran into the exit
// status by the rules of tests/support/run_outcome.h: a run that selects no
// test fails, a GL skip under CI=true fails, a run that only skipped exits 77
// (CTest: skipped). tests/check_test_entries.cmake also catches a CTest entry
// that would select no test before anything runs; tests/support/main_probe.cmake
// runs this main to see each rule hold.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "tests/support/gl_suite.h"
#include "tests/support/run_outcome.h"

// Test binaries run from the build tree: the OpenImageIO module is in its
// top folder (harness/image_io/image_io.cpp looks here after $GOOCH_OIIO_MODULE).
extern "C" const char gooch_oiio_module_dir[] = GOOCH_BINARY_DIR;

int main(int argc, char** argv) {
  setenv("MESA_SHADER_CACHE_DIR", GOOCH_BINARY_DIR "/mesa-shader-cache", 0);
  // Tests set uniforms strictly (harness/render/program.h), run by CTest or not.
  setenv("GOOCH_STRICT_UNIFORMS", "1", 0);
  ::testing::InitGoogleTest(&argc, argv);
  const int status = RUN_ALL_TESTS();

  const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
  gooch::testing::RunTally tally;
  tally.listing = GTEST_FLAG_GET(list_tests);
  tally.selected = unit.test_to_run_count();
  tally.skipped = unit.skipped_test_count();
  tally.in_ci = gooch::testing::running_in_ci();
  for (int s = 0; s < unit.total_test_suite_count(); ++s) {
    const ::testing::TestSuite& suite = *unit.GetTestSuite(s);
    if (!gooch::testing::is_gl_suite(suite.name())) continue;
    for (int t = 0; t < suite.total_test_count(); ++t) {
      const ::testing::TestInfo& info = *suite.GetTestInfo(t);
      if (info.should_run() && info.result()->Skipped()) {
        tally.skipped_gl.push_back(std::string(suite.name()) + "." + info.name());
      }
    }
  }
  const gooch::testing::RunOutcome outcome =
      gooch::testing::run_outcome(status, tally, argv[0], GTEST_FLAG_GET(filter));
  if (!outcome.message.empty()) std::fprintf(stderr, "%s\n", outcome.message.c_str());
  return outcome.exit_code;
}
