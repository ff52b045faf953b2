// gaittrust-physics (run as `gaittrust locomote` and `gaittrust servo fit`): the commands that
// use the physics library (MuJoCo, docs/physics.md). A program of its own so that the other
// commands do not map libmujoco at start (issue 21; docs/architecture.md says why not a plug-in).
// Its name is the front's, so help, usage and errors read as `gaittrust locomote ...`.
#include "cli/common.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gaittrust: gait deviation curves and trust tables for snake-robot head cameras"};
  app.name("gaittrust");
  app.require_subcommand(1);
  gaittrust::cli::add_locomote_command(app);
  gaittrust::cli::add_servo_command(app);
  return gaittrust::cli::run_with_exit_codes(app, "gaittrust", [&] { app.parse(argc, argv); });
}
