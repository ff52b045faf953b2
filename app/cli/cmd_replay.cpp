// `replay --trajectory F (--phase-log F | --gait F --t0 S) --trust F [--groundtruth F]
//  [--filtered-out F] [--report F]`: drops the poses where G = 0 and reports what it did.
// Gating a g2o graph (bridged edges, eq. 3 scaling) is not built yet: such input is refused.
#include <gaittrust/error.hpp>
#include <gaittrust/gating.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

nlohmann::ordered_json ate_json(const AteResult& r) {
  return {{"pairs", r.pairs},       {"rmse_m", r.rmse_m}, {"mean_m", r.mean_m},
          {"median_m", r.median_m}, {"max_m", r.max_m},   {"scale", r.scale}};
}

nlohmann::ordered_json rpe_json(const RpeResult& r) {
  return {{"pairs", r.pairs},
          {"trans_rmse_m", r.trans_rmse_m},
          {"trans_mean_m", r.trans_mean_m},
          {"trans_max_m", r.trans_max_m},
          {"rot_rmse_deg", r.rot_rmse_deg}};
}

}  // namespace

void add_replay_command(CLI::App& app) {
  struct Options {
    std::string trajectory, phase_log, gait, trust, groundtruth, filtered_out, report;
    double t0 = 0.0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Gate a trajectory by a trust table; report counts and, with ground truth, ATE and RPE");
  cmd->add_option("--trajectory", opt->trajectory, "TUM trajectory (time-stamped poses)")
      ->required();
  auto* log = cmd->add_option("--phase-log", opt->phase_log, "Phase log: timestamp_s,phase");
  auto* gait =
      cmd->add_option("--gait", opt->gait, "Gait file: phase(t) = frac((t - t0) omega / 2 pi)");
  auto* t0 = cmd->add_option("--t0", opt->t0, "Time of phase 0, with --gait");
  log->excludes(gait);
  t0->needs(gait);
  cmd->add_option("--trust", opt->trust, "Trust table (JSON, CSV or YAML)")->required();
  cmd->add_option("--groundtruth", opt->groundtruth, "Ground truth for ATE and RPE of both");
  cmd->add_option("--filtered-out", opt->filtered_out, "Write the kept poses (TUM)");
  cmd->add_option("--report", opt->report, "Write the JSON report here (default: standard output)");
  cmd->callback([opt, log, gait] {
    if (!log->count() && !gait->count())
      throw InputError("replay", "", "expected --phase-log F or --gait F --t0 S");
    const std::string text = io::read_text_file(opt->trajectory);
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos &&
        (text.compare(first, 6, "VERTEX") == 0 || text.compare(first, 4, "EDGE") == 0)) {
      throw InputError(opt->trajectory, "",
                       "expected a TUM trajectory: gating g2o graphs is not built yet");
    }
    const Trajectory traj = io::parse_trajectory(text, opt->trajectory);
    if (!traj.stamped)
      throw InputError(opt->trajectory, "", "expected time stamps (TUM), got KITTI poses");
    const TrustTable trust = io::read_trust_file(opt->trust);
    std::function<std::optional<double>(double)> phase_at;
    PhaseLog phase_log;
    if (log->count()) {
      phase_log = read_phase_log(opt->phase_log);
      phase_at = [&phase_log](double t) { return phase_log.phase_at(t); };
    } else {
      phase_at = gait_phase_source(load_gait(opt->gait).temporal_freq_rad_s, opt->t0);
    }
    const GatedTrajectory gated = gate_trajectory(traj, phase_at, trust);
    nlohmann::ordered_json report;
    report["before"] = {{"vertices", traj.poses.size()},
                        {"edges", traj.poses.empty() ? 0 : traj.poses.size() - 1}};
    report["after"] = {{"vertices", gated.kept.poses.size()},
                       {"edges", gated.kept.poses.empty() ? 0 : gated.kept.poses.size() - 1}};
    report["dropped"] = gated.dropped;
    report["outside_phase_log"] = gated.outside_phase_log;
    if (!opt->groundtruth.empty()) {
      const auto [unused, gt] = load_trajectory_pair(opt->trajectory, opt->groundtruth);
      (void)unused;
      for (const auto& [name, t] : {std::pair<const char*, const Trajectory*>{"unfiltered", &traj},
                                    {"filtered", &gated.kept}}) {
        if (associate(*t, gt).size() >= 3) {
          report["ate"][name] = ate_json(absolute_trajectory_error(*t, gt, Alignment::se3));
          report["rpe"][name] = rpe_json(relative_pose_error(*t, gt, 1, Alignment::se3));
        } else {
          report["ate"][name] = nullptr;  // fewer than 3 associated poses: no alignment possible
          report["rpe"][name] = nullptr;
        }
      }
    }
    // Both outputs are built before either is written: a failure leaves no half result.
    const std::string filtered = io::format_tum(gated.kept);
    const std::string report_text = report.dump(2) + "\n";
    if (!opt->filtered_out.empty()) write_output(opt->filtered_out, filtered);
    write_output(opt->report, report_text);
  });
}

}  // namespace gaittrust::cli
