// Cases for tests/support/main_probe.cmake, which runs this binary (built
// with the shared test main) under chosen filters and checks the exit status
// the main gives each run. Not a CTest entry of its own: the probe skips on
// purpose, and GlProbe is not a GL test (it needs no context).
#include <gtest/gtest.h>

TEST(Probe, Passes) { SUCCEED(); }
TEST(Probe, Skips) { GTEST_SKIP() << "skipped on purpose"; }
TEST(Probe, Fails) { FAIL() << "failed on purpose"; }
TEST(GlProbe, Skips) { GTEST_SKIP() << "a GL test skipped on purpose"; }
