// `ate --estimate F --groundtruth F [--align se3|sim3|none] [--max-dt S] [--common-with F]`: JSON
// on stdout; and
// evo's `ate tum|kitti|euroc REF EST [-a] [-s] ...` (as `ape`, cli/evo_forms.cpp).
#include <gaittrust/error.hpp>
#include <gaittrust/io/metrics_json.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <memory>

#include "cli/bag_options.hpp"
#include "cli/common.hpp"
#include "cli/evo_forms.hpp"

namespace gaittrust::cli {

namespace {

// --common-with: the estimate's poses whose stamps another run also has (the TUM rule within
// max_dt), so that two runs are measured on the frames both tracked.
Trajectory ate_poses_common_with(const Trajectory& estimate, const std::string& other_path,
                                 double max_dt_s) {
  const Trajectory other = io::read_trajectory_file(other_path);
  if (!estimate.stamped || !other.stamped) {
    throw InputError(other_path, "",
                     "expected time-stamped trajectories (TUM or EuRoC) for --common-with: a "
                     "KITTI file has no times to match frames by");
  }
  Trajectory common;
  for (const auto& [e, o] : associate(estimate, other, max_dt_s)) {
    common.poses.push_back(estimate.poses[e]);
  }
  return common;
}

}  // namespace

void add_ate_command(CLI::App& app) {
  struct Options {
    std::string estimate, groundtruth, align = "se3", common_with;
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
  cmd->add_option("--common-with", opt->common_with,
                  "Another run's trajectory: only the estimate's poses at its stamps count "
                  "(the frames both runs tracked)");
  add_evo_forms(*cmd, EvoMetric::ape);
  cmd->callback([opt, cmd] {
    if (!cmd->get_subcommands().empty()) {
      return;  // evo's form ran
    }
    require_estimate_and_groundtruth(opt->bag, opt->estimate, opt->groundtruth);
    const Alignment align = parse_alignment(opt->align);
    check_number_option("--max-dt", opt->max_dt, 1e-9, 1e6);
    auto [est, gt] = load_estimate_and_groundtruth(opt->bag, opt->estimate, opt->groundtruth);
    if (!opt->common_with.empty()) {
      est = ate_poses_common_with(est, opt->common_with, opt->max_dt);
    }
    check_enough_pairs(associate(est, gt, opt->max_dt).size(), align);
    const AteResult r = absolute_trajectory_error(est, gt, align, opt->max_dt);
    write_output("-", io::format_ate_json(r) + "\n");
  });
}

}  // namespace gaittrust::cli
