#pragma once
// One exception type for every failure the user can act on. Each carries the
// exit code the gooch command returns for it (see ExitCode and README.md).

#include <stdexcept>
#include <string>

namespace gooch {

// Exit codes of the gooch command. 0-4 are the worst case status of a suite
// run (pass and skip < warn and flaky < fail < missing reference < error); 5
// and above say why a command could not run at all. Documented in `gooch
// --help` and README.md.
enum class ExitCode : int {
  ok = 0,                 // every case passed or was skipped as its suite asks (or the command succeeded)
  warn = 1,               // worst case status: warn, or flaky (failed, then passed on a retry)
  fail = 2,               // worst case status: fail
  missing_reference = 3,  // worst case status: a reference image is missing
  case_error = 4,         // worst case status: a case could not be rendered or compared
  usage = 5,              // bad command line: unknown subcommand, option or value
  input = 6,              // an input file (suite, mesh, image) is unreadable or invalid
  output = 7,             // an output file or directory cannot be written
  no_context = 8,         // no GL context could be created on the chosen backend/device
  unsupported = 9,        // the request exceeds what GL or memory allows (samples, size)
  internal = 10,          // a bug in gooch: please report it
};

const char* exit_code_name(ExitCode code);

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

}  // namespace gooch
