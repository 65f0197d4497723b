// Values out of their documented ranges, end to end: every file of
// corpus/suite_values/ is a suite that must be refused when it is read, with
// the exit code and the message (file:line:column, key, range) its header
// states, before anything renders or any output folder exists.
//
// A corpus file starts with comment lines (testing::corpus_expectation):
//   # expect-exit: 6
//   # expect-message: name.toml:7:39: case 'c': lighting: kd: each element must be in [0, 1], got 1.5
// (several expect-message lines may be given; each must appear in stderr).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/reliability/gooch_process.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

TEST(HostileValues, EveryCorpusSuiteIsRefusedWhenReadWithItsPositionAndRange) {
  const std::vector<fs::path> files = testing::corpus_files("suite_values");
  ASSERT_GE(files.size(), 10u);
  const fs::path scratch = fs::temp_directory_path() / ("gooch-hostile-values-" + std::to_string(getpid()));
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const testing::CorpusExpectation want = testing::corpus_expectation(file);
    ASSERT_NE(want.exit_code, -1) << "no '# expect-exit:' line";
    ASSERT_FALSE(want.messages.empty()) << "no '# expect-message:' line";
    for (const char* command : {"check", "render", "truth"}) {
      const fs::path out = scratch / command;
      const testing::GoochRun r = testing::run_gooch({command, file.string(), "--out", out.string()});
      EXPECT_EQ(r.code, want.exit_code) << command << ": " << r.err;
      for (const std::string& m : want.messages) {
        EXPECT_NE(r.err.find(m), std::string::npos) << command << " should say\n  " << m << "\nbut said\n  " << r.err;
      }
      // Refused before rendering: nothing was written, not even the folder.
      EXPECT_FALSE(fs::exists(out)) << command << " created " << out;
      EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
    }
  }
  fs::remove_all(scratch);
}

// corpus/command_lines.txt: values every subcommand's numeric options must
// refuse with exit 5, naming the option and what it expects, before running
// (nothing is written to {out}).
TEST(HostileValues, CommandLineValuesAreRefusedNamingTheOption) {
  std::ifstream in(fs::path(GOOCH_SOURCE_DIR) / "tests" / "reliability" / "corpus" / "command_lines.txt");
  ASSERT_TRUE(in);
  const fs::path out = fs::temp_directory_path() / ("gooch-hostile-cli-" + std::to_string(getpid()));
  const std::string suite = (fs::path(GOOCH_SOURCE_DIR) / "references" / "paper").string();
  const auto trim = [](std::string t) {
    t.erase(0, t.find_first_not_of(' '));
    t.erase(t.find_last_not_of(' ') + 1);
    return t;
  };
  int cases = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t a = line.find('|'), b = line.find('|', a + 1);
    ASSERT_NE(b, std::string::npos) << "malformed line: " << line;
    const int code = std::stoi(line.substr(0, a));
    // Arguments split at spaces; {suite} and {out} stand for paths.
    std::vector<std::string> args;
    std::istringstream words(trim(line.substr(a + 1, b - a - 1)));
    for (std::string w; words >> w;) {
      if (const std::size_t at = w.find("{suite}"); at != std::string::npos) w.replace(at, 7, suite);
      if (const std::size_t at = w.find("{out}"); at != std::string::npos) w.replace(at, 5, out.string());
      if (const std::size_t at = w.find("{corpus}"); at != std::string::npos) {
        w.replace(at, 8, (fs::path(GOOCH_SOURCE_DIR) / "tests" / "reliability" / "corpus").string());
      }
      args.push_back(w);
    }
    const std::string message = trim(line.substr(b + 1));
    SCOPED_TRACE(line.substr(a + 1, b - a - 1));
    const testing::GoochRun r = testing::run_gooch(args);
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "should say\n  " << message << "\nbut said\n  " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "wrote " << out;
    ++cases;
  }
  EXPECT_GE(cases, 20);
  fs::remove_all(out);
}

}  // namespace
}  // namespace gooch
