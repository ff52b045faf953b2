// `ate --estimate F --groundtruth F [--align se3|sim3|none] [--max-dt S]`: JSON on stdout.
#include <gaittrust/io/metrics_json.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_ate_command(CLI::App& app) {
  struct Options {
    std::string estimate, groundtruth, align = "se3";
    double max_dt = 0.02;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("ate", "Absolute trajectory error after association and alignment (JSON)");
  cmd->add_option("--estimate", opt->estimate, "Estimated trajectory (TUM or KITTI)")->required();
  cmd->add_option("--groundtruth", opt->groundtruth, "Ground truth (TUM or KITTI)")->required();
  cmd->add_option("--align", opt->align, "se3 (default), sim3 or none");
  cmd->add_option("--max-dt", opt->max_dt, "Association window in seconds (default 0.02)");
  cmd->callback([opt] {
    const Alignment align = parse_alignment(opt->align);
    check_number_option("--max-dt", opt->max_dt, 1e-9, 1e6);
    const auto [est, gt] = load_trajectory_pair(opt->estimate, opt->groundtruth);
    check_enough_pairs(associate(est, gt, opt->max_dt).size(), align);
    const AteResult r = absolute_trajectory_error(est, gt, align, opt->max_dt);
    write_output("-", io::format_ate_json(r) + "\n");
  });
}

}  // namespace gaittrust::cli
