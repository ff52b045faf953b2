// `ate --estimate F --groundtruth F [--align se3|sim3|none] [--max-dt S]`: JSON on stdout; and
// evo's `ate tum|kitti|euroc REF EST [-a] [-s] ...` (as `ape`, cli/evo_forms.cpp).
#include <gaittrust/io/metrics_json.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <memory>

#include "cli/bag_options.hpp"
#include "cli/common.hpp"
#include "cli/evo_forms.hpp"

namespace gaittrust::cli {

void add_ate_command(CLI::App& app) {
  struct Options {
    std::string estimate, groundtruth, align = "se3";
    double max_dt = 0.02;
    BagOptions bag;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("ate", "Absolute trajectory error after association and alignment (JSON)");
  // Required unless one of evo's forms (a subcommand) is used: checked in the callback.
  cmd->add_option("--estimate", opt->estimate, "Estimated trajectory (TUM, KITTI or EuRoC)");
  cmd->add_option("--groundtruth", opt->groundtruth, "Ground truth (TUM, KITTI or EuRoC)");
  add_bag_options(cmd, opt->bag, false, true);
  cmd->add_option("--align", opt->align, "se3 (default), sim3 or none");
  cmd->add_option("--max-dt", opt->max_dt, "Association window in seconds (default 0.02)");
  add_evo_forms(*cmd, EvoMetric::ape);
  cmd->callback([opt, cmd] {
    if (!cmd->get_subcommands().empty()) {
      return;  // evo's form ran
    }
    require_estimate_and_groundtruth(opt->bag, opt->estimate, opt->groundtruth);
    const Alignment align = parse_alignment(opt->align);
    check_number_option("--max-dt", opt->max_dt, 1e-9, 1e6);
    const auto [est, gt] = load_estimate_and_groundtruth(opt->bag, opt->estimate, opt->groundtruth);
    check_enough_pairs(associate(est, gt, opt->max_dt).size(), align);
    const AteResult r = absolute_trajectory_error(est, gt, align, opt->max_dt);
    write_output("-", io::format_ate_json(r) + "\n");
  });
}

}  // namespace gaittrust::cli
