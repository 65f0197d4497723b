#pragma once
// Which GoogleTest suites are GL suites (the CTest `gl` entries run them with
// --gtest_filter=Gl*), and whether this run is CI's: GL-free, so the shared
// test main can apply the CI rule to every binary.

#include <cstdlib>
#include <string_view>

namespace gooch::testing {

// A suite named Gl*, or a parameterised one instantiated as Prefix/Gl*.
inline bool is_gl_suite(std::string_view suite) {
  return suite.starts_with("Gl") || suite.find("/Gl") != std::string_view::npos;
}

// CI is set to anything but "", "0" or "false".
inline bool running_in_ci() {
  const char* ci = std::getenv("CI");
  if (!ci) return false;
  const std::string_view v(ci);
  return !v.empty() && v != "0" && v != "false";
}

}  // namespace gooch::testing
