// gaittrust: the command line (../shared/spec/cli.md). Exit 0 on success, 2 on bad usage or
// input (one line on stderr), 1 on an internal failure.
#include "cli/common.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gaittrust: gait deviation curves and trust tables for snake-robot head cameras"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gaittrust 0.1.0");
  gaittrust::cli::add_presets_commands(app);
  gaittrust::cli::add_curve_command(app);
  gaittrust::cli::add_trust_command(app);
  gaittrust::cli::add_sweep_command(app);
  gaittrust::cli::add_summary_command(app);
  gaittrust::cli::add_render_command(app);
  gaittrust::cli::add_ate_command(app);
  gaittrust::cli::add_rpe_command(app);
  gaittrust::cli::add_graph_command(app);
  gaittrust::cli::add_replay_command(app);
  return gaittrust::cli::run_with_exit_codes(app, "gaittrust", [&] { app.parse(argc, argv); });
}
