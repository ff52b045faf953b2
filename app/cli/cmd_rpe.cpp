// `rpe --estimate F --groundtruth F [--delta K] [--align se3|sim3|none]`: JSON on stdout; and
// evo's `rpe tum|kitti|euroc REF EST [--delta N] [--delta_unit f|m] ...` (cli/evo_forms.cpp).
#include <gaittrust/error.hpp>
#include <gaittrust/io/metrics_json.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/slam/pair_count.hpp>
#include <memory>

#include "cli/bag_options.hpp"
#include "cli/common.hpp"
#include "cli/evo_forms.hpp"

namespace gaittrust::cli {

void add_rpe_command(CLI::App& app) {
  struct Options {
    std::string estimate, groundtruth, align = "se3";
    long long delta = 1;
    double max_dt = 0.02;
    BagOptions bag;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("rpe", "Relative pose error over associated pairs K apart (JSON)");
  // Required unless one of evo's forms (a subcommand) is used: checked in the callback.
  cmd->add_option("--estimate", opt->estimate, "Estimated trajectory (TUM, KITTI or EuRoC)");
  cmd->add_option("--groundtruth", opt->groundtruth, "Ground truth (TUM, KITTI or EuRoC)");
  add_bag_options(cmd, opt->bag, false, true);
  cmd->add_option("--delta", opt->delta, "Pairs K apart (default 1)");
  cmd->add_option("--align", opt->align, "se3 (default), sim3 or none");
  cmd->add_option("--max-dt", opt->max_dt, "Association window in seconds (default 0.02)");
  add_evo_forms(*cmd, EvoMetric::rpe);
  cmd->callback([opt, cmd] {
    if (!cmd->get_subcommands().empty()) {
      return;  // evo's form ran
    }
    require_estimate_and_groundtruth(opt->bag, opt->estimate, opt->groundtruth);
    const Alignment align = parse_alignment(opt->align);
    check_int_option("--delta", opt->delta, 1, 1000000);
    check_number_option("--max-dt", opt->max_dt, 1e-9, 1e6);
    const auto [est, gt] = load_estimate_and_groundtruth(opt->bag, opt->estimate, opt->groundtruth);
    const std::size_t pairs = associate(est, gt, opt->max_dt).size();
    check_enough_pairs(pairs, align);
    check_rpe_delta(pairs, opt->delta, "--delta");
    const RpeResult r =
        relative_pose_error(est, gt, static_cast<int>(opt->delta), align, opt->max_dt);
    write_output("-", io::format_rpe_json(r) + "\n");
  });
}

}  // namespace gaittrust::cli
