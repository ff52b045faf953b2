// gaittrust: the command line (docs/cli.md). Exit 0 on success, 2 on bad usage or
// input (one line on stderr), 1 on an internal failure.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <gaittrust/version.hpp>
#include <string>
#include <vector>

#include "cli/common.hpp"

namespace {

// `gaittrust simulate ...` runs gaittrust-simulate from the same folder (it loads VTK and
// OpenCV, which the other commands should not pay for at start).
[[noreturn]] void exec_simulate(int argc, char** argv) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string program =
      ((ec ? std::filesystem::path(argv[0]) : self).parent_path() / "gaittrust-simulate").string();
  std::vector<char*> args{const_cast<char*>(program.c_str())};
  for (int i = 2; i < argc; ++i) {
    args.push_back(argv[i]);
  }
  args.push_back(nullptr);
  ::execv(program.c_str(), args.data());
  std::fprintf(stderr, "gaittrust: cannot run %s: %s\n", program.c_str(), std::strerror(errno));
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "simulate") == 0) {
    exec_simulate(argc, argv);
  }
  CLI::App app{"gaittrust: gait deviation curves and trust tables for snake-robot head cameras"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("gaittrust ") + gaittrust::kVersion);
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
  // Listed for --help; the command itself is gaittrust-simulate (exec_simulate above).
  app.add_subcommand("simulate",
                     "Simulated Kinect experiment: render, odometry, maps, report (--help for "
                     "its options)");
  return gaittrust::cli::run_with_exit_codes(app, "gaittrust", [&] { app.parse(argc, argv); });
}
