// `ape tum|kitti|euroc REF EST [-a] [-s] ...`: evo_ape's forms (cli/evo_forms.cpp).
#include "cli/common.hpp"
#include "cli/evo_forms.hpp"

namespace gaittrust::cli {

void add_ape_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "ape", "Absolute pose error in evo's forms: ape tum|kitti|euroc REF EST [-a] [-s] ...");
  cmd->require_subcommand(1);
  add_evo_forms(*cmd, EvoMetric::ape);
}

}  // namespace gaittrust::cli
