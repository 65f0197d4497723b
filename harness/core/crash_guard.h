#pragma once
// What a crash inside a GL driver becomes: a fatal signal (SIGSEGV, SIGBUS,
// SIGILL, SIGFPE, SIGABRT) while a CrashScope is open prints
//   gooch: fatal: SIGSEGV (signal 11) in the GL driver while <what the scope says>
// and ends the process with the scope's exit code (8 while a context is made,
// 4 while a case renders) instead of a bare "Segmentation fault". Outside any
// scope the signal is what it always was (a crash of gooch itself). In a
// child of `--isolate` (harness/runner/isolated_run.h) the signal is raised
// again after the message, so that the supervisor sees it and carries on.
//
// Cost: installing the handler once, and a copy of a short string when a
// scope opens; nothing per GL call.

#include <string>

#include "harness/core/error.h"

namespace gooch::crash {

// Installs the handler (and an alternate signal stack, so a stack overflow
// is reported too). Idempotent.
void install_handler();

// After the message: exit with the scope's code (the default) or raise the
// signal again (children of a supervisor).
void reraise_after_message(bool reraise);

// The signal's name: "SIGSEGV".
const char* signal_name(int signal);

// Scopes nest; the innermost one says what the process is doing.
class Scope {
 public:
  Scope(const std::string& what, ExitCode code);
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  std::string previous_;
  int previous_code_;
  bool previous_active_;
};

// The environment that chooses a Mesa driver, for messages:
// "GALLIUM_DRIVER=zink, LP_NATIVE_VECTOR_WIDTH=128", or "" when none is set.
std::string driver_environment();

}  // namespace gooch::crash
