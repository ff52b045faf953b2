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
// OpenCV), `gaittrust locomote` and `gaittrust servo` gaittrust-physics (it loads MuJoCo): the
// other commands should not pay for them at start. The program gets the arguments from `first`.
[[noreturn]] void exec_sibling(const char* name, int first, int argc, char** argv) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string program =
      ((ec ? std::filesystem::path(argv[0]) : self).parent_path() / name).string();
  std::vector<char*> args{const_cast<char*>(program.c_str())};
  for (int i = first; i < argc; ++i) {
    args.push_back(argv[i]);
  }
  args.push_back(nullptr);
  ::execv(program.c_str(), args.data());
  std::fprintf(stderr, "gaittrust: %s needs %s, installed beside gaittrust: cannot run %s: %s\n",
               argv[1], name, program.c_str(), std::strerror(errno));
  std::exit(1);
}

// A usage error like CLI11's own (exit 2, "see --help").
struct UnknownSubcommand : CLI::ParseError {
  explicit UnknownSubcommand(const std::string& message)
      : CLI::ParseError("UnknownSubcommand", message, CLI::ExitCodes::ExtrasError) {}
};

// CLI11 reports a word that names no subcommand as "A subcommand is required". Walks the
// subcommand words instead and names the first unknown one with the real ones (the levels that
// have subcommands take only flags, so every word not starting with '-' is a subcommand's name).
void check_subcommand_names(const CLI::App& app, int argc, char** argv) {
  const CLI::App* level = &app;
  for (int i = 1; i < argc && !level->get_subcommands({}).empty(); ++i) {
    const std::string word = argv[i];
    if (word == "--") {
      return;
    }
    if (word.empty() || word[0] == '-') {
      continue;
    }
    const auto match =
        level->get_subcommands([&word](const CLI::App* sub) { return sub->check_name(word); });
    if (!match.empty()) {
      level = match.front();
      // `ate` and `rpe` take options with values and, optionally, evo's forms as subcommands:
      // their words are not all subcommand names, so CLI11 judges them.
      if (level->get_require_subcommand_min() == 0) {
        return;
      }
      continue;
    }
    std::string names;
    for (const CLI::App* sub : level->get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    throw UnknownSubcommand("unknown subcommand '" + word + "', expected one of: " + names);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "simulate") == 0) {
    exec_sibling("gaittrust-simulate", 2, argc, argv);
  }
  if (argc > 1 && (std::strcmp(argv[1], "locomote") == 0 || std::strcmp(argv[1], "servo") == 0)) {
    exec_sibling("gaittrust-physics", 1, argc, argv);
  }
  if (argc > 1 && std::strcmp(argv[1], "optimize") == 0) {
    exec_sibling("gaittrust-optimize", 1, argc, argv);
  }
  CLI::App app{"gaittrust: gait deviation curves and trust tables for snake-robot head cameras"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("gaittrust ") + gaittrust::kVersion);
  gaittrust::cli::add_presets_commands(app);
  gaittrust::cli::add_curve_command(app);
  gaittrust::cli::add_trust_command(app);
  gaittrust::cli::add_timing_command(app);
  gaittrust::cli::add_sweep_command(app);
  gaittrust::cli::add_summary_command(app);
  gaittrust::cli::add_render_command(app);
  gaittrust::cli::add_plot_command(app);
  gaittrust::cli::add_ate_command(app);
  gaittrust::cli::add_rpe_command(app);
  gaittrust::cli::add_ape_command(app);
  gaittrust::cli::add_graph_command(app);
  gaittrust::cli::add_replay_command(app);
  gaittrust::cli::add_robot_command(app);
  gaittrust::cli::add_gait_command(app);
  // Listed for --help; the commands themselves are gaittrust-physics and gaittrust-simulate
  // (exec_sibling above).
  app.add_subcommand("locomote",
                     "The gait on MuJoCo physics: chassis, camera, joints and a report "
                     "(docs/physics.md)");
  app.add_subcommand("servo", "Servo models from a robot's logs");
  app.add_subcommand(
      "optimize",
      "The Pareto front of trust and physics objectives over ranges of gait keys (NSGA-II)");
  app.add_subcommand("simulate",
                     "Simulated Kinect experiment: render, odometry, maps, report (--help for "
                     "its options)");
  return gaittrust::cli::run_with_exit_codes(app, "gaittrust", [&] {
    check_subcommand_names(app, argc, argv);
    app.parse(argc, argv);
  });
}
