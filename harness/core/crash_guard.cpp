#include "harness/core/crash_guard.h"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <vector>

namespace gooch::crash {

namespace {

// Read by the handler: plain storage, no allocation there.
char g_what[2048];
volatile sig_atomic_t g_active = 0;
volatile sig_atomic_t g_code = int(ExitCode::case_error);
volatile sig_atomic_t g_reraise = 0;

constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT};

void write_all(const char* s) {
  std::size_t n = std::strlen(s);
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= std::size_t(w);
  }
}

void on_fatal_signal(int sig) {
  if (g_active) {
    char number[16];
    int v = sig, i = 0;
    char digits[16];
    do {
      digits[i++] = char('0' + v % 10);
      v /= 10;
    } while (v > 0 && i < 15);
    int j = 0;
    while (i > 0) number[j++] = digits[--i];
    number[j] = '\0';
    write_all("gooch: fatal: ");
    write_all(signal_name(sig));
    write_all(" (signal ");
    write_all(number);
    write_all(") in the GL driver while ");
    write_all(g_what);
    write_all("\n");
    if (!g_reraise) ::_exit(int(g_code));
  }
  // SA_RESETHAND restored the default action: raise it again, as if no
  // handler had been there.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGILL: return "SIGILL";
    case SIGFPE: return "SIGFPE";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    default: return "a fatal signal";
  }
}

void install_handler() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  // A stack of its own: a driver that overflows the stack still gets its message.
  static std::vector<char> stack(std::size_t(SIGSTKSZ) < 65536 ? 65536 : std::size_t(SIGSTKSZ));
  stack_t ss{};
  ss.ss_sp = stack.data();
  ss.ss_size = stack.size();
  sigaltstack(&ss, nullptr);
  struct sigaction sa{};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_ONSTACK | SA_RESETHAND | SA_NODEFER;
  for (int s : kSignals) sigaction(s, &sa, nullptr);
}

void reraise_after_message(bool reraise) { g_reraise = reraise ? 1 : 0; }

Scope::Scope(const std::string& what, ExitCode code)
    : previous_(g_what), previous_code_(int(g_code)), previous_active_(g_active != 0) {
  g_active = 0;  // never half-written while the handler might read it
  std::strncpy(g_what, what.c_str(), sizeof g_what - 1);
  g_what[sizeof g_what - 1] = '\0';
  g_code = int(code);
  g_active = 1;
}

Scope::~Scope() {
  g_active = 0;
  std::strncpy(g_what, previous_.c_str(), sizeof g_what - 1);
  g_what[sizeof g_what - 1] = '\0';
  g_code = previous_code_;
  g_active = previous_active_ ? 1 : 0;
}

std::string driver_environment() {
  std::string out;
  for (const char* name : {"GALLIUM_DRIVER", "MESA_LOADER_DRIVER_OVERRIDE", "LIBGL_ALWAYS_SOFTWARE",
                           "LP_NATIVE_VECTOR_WIDTH", "GALLIUM_OVERRIDE_CPU_CAPS", "EGL_PLATFORM"}) {
    if (const char* v = std::getenv(name)) out += (out.empty() ? "" : ", ") + std::string(name) + "=" + v;
  }
  return out;
}

}  // namespace gooch::crash
