// `replay --trajectory F (--phase-log F | --gait F --t0 S) --trust F [--stamps F]
//  [--groundtruth F] [--filtered-out F] [--report F]`: gates a TUM trajectory or a g2o graph by
// the trust table and reports what it did (counts before and after, ATE and RPE of both).
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/replay_report.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/slam/replay_inputs.hpp>
#include <iostream>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_replay_command(CLI::App& app) {
  struct Options {
    std::string trajectory, phase_log, gait, trust, stamps, groundtruth, filtered_out, report;
    double t0 = 0.0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("replay",
                                 "Gate a trajectory or g2o graph by a trust table; report counts "
                                 "and, with ground truth, ATE and RPE of both");
  cmd->add_option("--trajectory", opt->trajectory, "TUM trajectory or g2o pose graph")->required();
  auto* log = cmd->add_option("--phase-log", opt->phase_log, "Phase log: timestamp_s,phase");
  auto* gait =
      cmd->add_option("--gait", opt->gait, "Gait file: phase(t) = frac((t - t0) omega / 2 pi)");
  auto* t0 = cmd->add_option("--t0", opt->t0, "Time of phase 0, with --gait");
  log->excludes(gait);
  t0->needs(gait);
  cmd->add_option("--trust", opt->trust, "Trust table (JSON, CSV or YAML)")->required();
  cmd->add_option("--stamps", opt->stamps,
                  "Graph vertex times: 'id timestamp_s' rows or a TUM file (default: the id)");
  cmd->add_option("--groundtruth", opt->groundtruth, "Ground truth for ATE and RPE of both");
  cmd->add_option("--filtered-out", opt->filtered_out,
                  "Write the filtered trajectory (TUM) or graph (g2o)");
  cmd->add_option("--report", opt->report, "Write the JSON report here (default: standard output)");
  cmd->callback([opt, log, gait] {
    if (!log->count() && !gait->count()) {
      throw InputError("replay", "", "expected --phase-log F or --gait F --t0 S");
    }
    ReplayPaths paths;
    paths.input = opt->trajectory;
    paths.stamps = opt->stamps;
    paths.phase_source = log->count() ? ReplayPhaseSource::phase_log : ReplayPhaseSource::gait;
    paths.phase_log = opt->phase_log;
    paths.gait = opt->gait;
    paths.t0_s = opt->t0;
    paths.trust = opt->trust;
    paths.groundtruth = opt->groundtruth;
    const ReplayInputs in = load_replay_inputs(paths);
    for (const auto& w : in.warnings) {
      std::cerr << "gaittrust: " << w << "\n";
    }
    const std::optional<Trajectory>& gt = in.groundtruth;
    // The gait source always has a gait file here (--t0 needs --gait), so its rate is used.
    const Replay r = run_replay(in.source, in.phase_at(0.0), *in.trust, gt ? &*gt : nullptr);
    const bool graph = r.graph_input;
    // Both outputs are built before either is written: a failure leaves no half result.
    const std::string filtered =
        graph ? io::format_g2o(r.filtered_graph) : io::format_tum(r.filtered.poses);
    const std::string report_text = io::format_replay_report(r, gt.has_value());
    if (!opt->filtered_out.empty()) {
      write_output(opt->filtered_out, filtered);
    }
    write_output(opt->report, report_text);
  });
}

}  // namespace gaittrust::cli
