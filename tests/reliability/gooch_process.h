#pragma once
// Runs the gooch command as a child process, the way a user or CI does, and
// captures its exit code, stdout and stderr; optionally in another working
// folder and under a file-size limit (RLIMIT_FSIZE, the fault a full disk
// causes, without a mount). Also: a folder's files, byte for byte, to show
// what a failed command left alone.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/sanitizer.h"
#include "tests/support/slurp.h"

namespace gooch::testing {

struct GoochRun {
  int code = -1;  // exit status; -1 when killed by a signal
  std::string out, err;
  long max_rss_kb = 0;  // the child's peak resident memory (getrusage's ru_maxrss)
};

struct GoochOptions {
  std::filesystem::path cwd;     // empty: the test's own
  long long max_file_bytes = 0;  // RLIMIT_FSIZE in the child; 0: none
  // A run that hangs is killed (SIGALRM) and shows as code -1, so that a
  // hang fails its test instead of stalling the whole test binary; longer in
  // the sanitizer build (tests/support/sanitizer.h).
  unsigned timeout_seconds = 120 * kTimeFactor;
  bool as_nobody = false;  // drop root first (uid/gid 65534): root reads every file
  std::vector<std::pair<std::string, std::string>> env;  // set in the child (e.g. GOOCH_NO_GL=1)
};

inline GoochRun run_gooch(const std::vector<std::string>& args, const GoochOptions& options = {}) {
  namespace fs = std::filesystem;
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() /
                        ("gooch-run-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const pid_t child = fork();
  if (child == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (o < 0 || e < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) _exit(126);
    if (!options.cwd.empty() && chdir(options.cwd.c_str()) != 0) _exit(126);
    for (const auto& [name, value] : options.env) {
      if (setenv(name.c_str(), value.c_str(), 1) != 0) _exit(126);
    }
    if (options.as_nobody && geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(126);
    if (options.max_file_bytes > 0) {
      rlimit limit{rlim_t(options.max_file_bytes), rlim_t(options.max_file_bytes)};
      if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(126);
    }
    std::vector<char*> argv;
    std::string binary = GOOCH_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    alarm(options.timeout_seconds);  // kept across execv
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  GoochRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err), usage.ru_maxrss};
  fs::remove(out);
  fs::remove(err);
  return r;
}

// What a corpus file (tests/reliability/corpus/*/) must give, from its
// leading comment lines:
//   # expect-exit: 6
//   # expect-message: suite.toml:7:39: case 'c': lighting: kd: ...
// (several expect-message lines may be given; each must appear in stderr).
struct CorpusExpectation {
  int exit_code = -1;
  std::vector<std::string> messages;
};

inline CorpusExpectation corpus_expectation(const std::filesystem::path& file) {
  CorpusExpectation e;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line) && line.rfind("#", 0) == 0;) {
    const auto value = [&](const std::string& key) -> std::string {
      return line.rfind(key, 0) == 0 ? line.substr(key.size()) : std::string();
    };
    if (const std::string v = value("# expect-exit: "); !v.empty()) e.exit_code = std::stoi(v);
    if (const std::string v = value("# expect-message: "); !v.empty()) e.messages.push_back(v);
  }
  return e;
}

// The files of tests/reliability/corpus/<name>/, sorted.
inline std::vector<std::filesystem::path> corpus_files(const std::string& name) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(GOOCH_SOURCE_DIR) / "tests" /
                                                               "reliability" / "corpus" / name)) {
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Every regular file under `dir` (relative path -> bytes).
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).string()] = slurp(e.path());
  }
  return files;
}

// Names under `dir` that look like a temporary of the atomic writer.
inline std::vector<std::string> temporaries_in(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) found.push_back(e.path().string());
  }
  return found;
}

}  // namespace gooch::testing
