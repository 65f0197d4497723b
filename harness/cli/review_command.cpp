// gooch review RUN SUITE: the run's report served on 127.0.0.1, with
// Accept / Accept all shown / Undo (harness/review/review_server.h).
#include <memory>

#include "harness/accept/bless_from.h"
#include "harness/cli/commands.h"
#include "harness/review/review_server.h"
#include "harness/suite/suite_file.h"

namespace gooch::cli {

Run add_review_command(CLI::App& app) {
  struct Options {
    std::string run, suite;
    suite::LoadOptions load;
    review::ReviewOptions review;
  };
  auto o = std::make_shared<Options>();
  app.add_option("run", o->run, "a check's --out folder, or its results.json (a CI artifact)")->required();
  app.add_option("suite", o->suite, "the suite its cases are accepted into (suite.toml, or its folder)")->required();
  app.add_option("--port", o->review.port, "port on 127.0.0.1 (0: any free one)")
      ->check(whole_number(0, 65535))
      ->capture_default_str();
  app.add_option("--exit-after-idle", o->review.exit_after_idle_s,
                 "stop after this many seconds without a request (0: only on Ctrl-C)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_read_outside_suite_option(app, o->load);
  return [o]() {
    const suite::Suite s = suite::load_suite(o->suite, o->load);
    const accept::RunManifest run = accept::read_run(o->run);
    return review::serve_review(s, run, o->review);
  };
}

}  // namespace gooch::cli
