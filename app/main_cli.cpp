// gaittrust: the command line (../shared/spec/cli.md). Exit 0 on success, 2 on bad usage or
// input (one line on stderr), 1 on an internal failure.
#include <cstdio>
#include <gaittrust/error.hpp>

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "gaittrust: %s (see gaittrust --help)\n", e.what());
    return 2;
  } catch (const gaittrust::InputError& e) {
    std::fprintf(stderr, "gaittrust: %s\n", e.what());
    return 2;
  } catch (const gaittrust::OutputError& e) {
    std::fprintf(stderr, "gaittrust: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gaittrust: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
