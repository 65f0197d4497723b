#pragma once
// A whole file's bytes as a string, for tests that compare what a command
// wrote (or left alone) byte for byte; empty when the file cannot be read.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gooch::testing {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gooch::testing
