#pragma once
// Runs the gooch binary (GOOCH_BINARY, defined by the test target) through
// the shell and collects its exit code, stdout and stderr: the tests that
// check the command end to end (exit codes, messages, what it wrote).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gooch::testing {

struct CommandResult {
  int code = -1;  // the exit status; -1 when the process did not exit normally
  std::string out, err;
};

// `args` go to the shell as written (quote what needs it).
inline CommandResult run_gooch(const std::string& args) {
  namespace fs = std::filesystem;
  static int calls = 0;
  const fs::path dir = fs::temp_directory_path();
  const std::string tag = std::to_string(getpid()) + "-" + std::to_string(++calls);
  const std::string out = (dir / ("gooch-run-out-" + tag)).string();
  const std::string err = (dir / ("gooch-run-err-" + tag)).string();
  const std::string cmd = std::string(GOOCH_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  const auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  CommandResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  fs::remove(out);
  fs::remove(err);
  return r;
}

}  // namespace gooch::testing
