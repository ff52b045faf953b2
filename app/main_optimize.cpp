// gaittrust-optimize (run as `gaittrust optimize`): the gait optimiser on pagmo2, a program of
// its own because pagmo links Boost, which the front must not map at start (issue 21's rule,
// tests/startup). Its name is the front's, so help, usage and errors read as `gaittrust optimize`.
#include "cli/common.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gaittrust: gait deviation curves and trust tables for snake-robot head cameras"};
  app.name("gaittrust");
  app.require_subcommand(1);
  gaittrust::cli::add_gait_optimize_command(app);
  return gaittrust::cli::run_with_exit_codes(app, "gaittrust", [&] { app.parse(argc, argv); });
}
