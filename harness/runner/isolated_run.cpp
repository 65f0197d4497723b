#include "harness/runner/isolated_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <optional>
#include <set>

#include "harness/core/crash_guard.h"
#include "harness/core/error.h"
#include "harness/report/console.h"
#include "harness/report/json_results.h"

namespace gooch::runner {

namespace {

// A frame: one type character, the payload's length in decimal, '\n', the payload.
struct Frame {
  char type;
  std::string payload;
};

class FrameReader {
 public:
  explicit FrameReader(int fd) : fd_(fd) {}
  // The next frame, or nullopt at the end of the pipe (the child is gone).
  std::optional<Frame> next() {
    for (;;) {
      if (auto f = parse()) return f;
      char buf[65536];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return std::nullopt;
      buffer_.append(buf, std::size_t(n));
    }
  }

 private:
  std::optional<Frame> parse() {
    const std::size_t eol = buffer_.find('\n');
    if (eol == std::string::npos || eol < 2) return std::nullopt;
    const std::size_t length = std::stoul(buffer_.substr(1, eol - 1));
    if (buffer_.size() < eol + 1 + length) return std::nullopt;
    Frame f{buffer_[0], buffer_.substr(eol + 1, length)};
    buffer_.erase(0, eol + 1 + length);
    return f;
  }
  int fd_;
  std::string buffer_;
};

std::string one_case_json(const report::CaseResult& c) {
  report::RunResults r;
  r.cases.push_back(c);
  return report::results_to_json(r);
}

}  // namespace

void ChildChannel::send(char type, const std::string& payload) {
  std::string frame = std::string(1, type) + std::to_string(payload.size()) + "\n" + payload;
  const char* p = frame.data();
  std::size_t left = frame.size();
  while (left > 0) {
    const ssize_t w = ::write(fd_, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;  // the parent is gone: nothing to tell
    p += w;
    left -= std::size_t(w);
  }
}

void ChildChannel::context_made(const std::string& suite, const std::string& renderer) {
  send('C', suite + "\n" + renderer);
}
void ChildChannel::case_started(const std::string& name) { send('S', name); }
void ChildChannel::case_finished(const report::CaseResult& result) { send('R', one_case_json(result)); }
void ChildChannel::run_finished(const report::RunResults& run) { send('E', report::results_to_json(run)); }

IsolatedOutcome run_isolated(const std::vector<std::string>& cases, const ChildRun& child, std::FILE* console) {
  IsolatedOutcome out;
  report::ConsoleProgress progress(console, int(cases.size()));
  std::map<std::string, report::CaseResult> results;
  std::optional<report::RunResults> run;
  std::string suite, renderer;
  std::vector<std::string> remaining = cases;
  while (!remaining.empty()) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(ExitCode::internal, std::string("pipe: ") + std::strerror(errno));
    std::fflush(stdout);
    std::fflush(stderr);
    if (console) std::fflush(console);
    const pid_t pid = ::fork();
    if (pid < 0) throw Error(ExitCode::internal, std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(fds[0]);
      crash::reraise_after_message(true);  // the parent reads the signal
      ChildChannel channel(fds[1]);
      const int code = child(remaining, channel);
      std::fflush(stdout);
      std::fflush(stderr);
      ::_exit(code);
    }
    ++out.children;
    ::close(fds[1]);
    FrameReader reader(fds[0]);
    std::string in_flight;
    std::size_t finished_here = 0;
    while (auto f = reader.next()) {
      switch (f->type) {
        case 'C': {
          const std::size_t nl = f->payload.find('\n');
          suite = f->payload.substr(0, nl);
          renderer = nl == std::string::npos ? "" : f->payload.substr(nl + 1);
          break;
        }
        case 'S':
          in_flight = f->payload;
          if (!results.count(in_flight)) progress.start(suite + "/" + in_flight);
          break;
        case 'R': {
          report::RunResults one = report::results_from_json(f->payload, "the isolated run's pipe");
          for (report::CaseResult& c : one.cases) {
            if (!results.count(c.name)) {
              progress.finish(c);
              ++finished_here;
            }
            if (c.name == in_flight) in_flight.clear();
            results[c.name] = std::move(c);
          }
          break;
        }
        case 'E': {
          report::RunResults whole = report::results_from_json(f->payload, "the isolated run's pipe");
          for (report::CaseResult& c : whole.cases) {
            // A result changed after it was sent (check --retries): shown again.
            const auto it = results.find(c.name);
            if (it != results.end() && it->second.status != c.status) progress.finish(c);
            results[c.name] = c;
          }
          in_flight.clear();
          whole.cases.clear();
          if (!run) run = std::move(whole);
          break;
        }
        default: break;
      }
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) {
      if (WEXITSTATUS(status) >= int(ExitCode::usage)) {
        out.child_exit = WEXITSTATUS(status);
        return out;
      }
    } else if (WIFSIGNALED(status)) {
      const int sig = WTERMSIG(status);
      const std::string what = std::string(crash::signal_name(sig)) + " (signal " + std::to_string(sig) + ")";
      if (renderer.empty()) {
        const std::string env = crash::driver_environment();
        throw Error(ExitCode::no_context, "the GL driver crashed with " + what + " while creating a context" +
                                              (env.empty() ? "" : " (" + env + ")") +
                                              "; no case was rendered");
      }
      if (!in_flight.empty()) {
        report::CaseResult crashed = results.count(in_flight) ? results[in_flight] : report::CaseResult{};
        crashed.suite = suite;
        crashed.name = in_flight;
        crashed.status = Status::error;
        crashed.message = "the renderer crashed with " + what + " while this case ran (" + renderer +
                          "); the cases after it ran in a new process";
        progress.finish(crashed);
        results[in_flight] = crashed;
        ++finished_here;
      }
      if (finished_here == 0) {
        // No progress: say so for every case left rather than start again.
        for (const std::string& name : remaining) {
          if (results.count(name)) continue;
          report::CaseResult c;
          c.suite = suite;
          c.name = name;
          c.status = Status::error;
          c.message = "not run: the renderer crashed with " + what + " before this case (" + renderer + ")";
          progress.finish(c);
          results[name] = c;
        }
      }
    }
    std::vector<std::string> left;
    for (const std::string& name : remaining) {
      if (!results.count(name)) left.push_back(name);
    }
    if (left.size() == remaining.size() && WIFEXITED(status)) break;  // a child that ran nothing: do not loop
    remaining = std::move(left);
  }
  out.results = run ? std::move(*run) : report::RunResults{};
  if (!run) {
    out.results.suite = suite;
    out.results.renderer = renderer;
  }
  for (const std::string& name : cases) {
    if (const auto it = results.find(name); it != results.end()) out.results.cases.push_back(it->second);
  }
  return out;
}

}  // namespace gooch::runner
