// `replay --trajectory F (--phase-log F | --gait F --t0 S) --trust F [--stamps F]
//  [--groundtruth F] [--filtered-out F] [--report F]`: gates a TUM trajectory or a g2o graph by
// the trust table and reports what it did (counts before and after, ATE and RPE of both).
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/gating.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/replay.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "cli/metrics_json.hpp"

namespace gaittrust::cli {

namespace {

nlohmann::ordered_json counts(const ReplaySide& s) {
  return {{"vertices", s.poses.poses.size()}, {"edges", s.edges.size()}};
}

}  // namespace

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
    const std::string text = io::read_text_file(opt->trajectory);
    ReplaySource src;
    if (io::looks_like_g2o(text)) {
      src.graph = io::parse_g2o(text, opt->trajectory);
      initial_guess_from_sequential_edges(*src.graph);
      src.stamps = load_vertex_stamps(opt->stamps, *src.graph);
    } else {
      if (!opt->stamps.empty()) {
        throw InputError("--stamps", "", "expected a g2o graph with --stamps, got a trajectory");
      }
      src.trajectory = io::parse_trajectory(text, opt->trajectory);
      for (const auto& w : src.trajectory->warnings) {
        std::cerr << "gaittrust: " << w << "\n";
      }
      if (!src.trajectory->stamped) {
        throw InputError(opt->trajectory, "", "expected time stamps (TUM), got KITTI poses");
      }
    }
    const TrustTable trust = io::read_trust_file(opt->trust);
    std::function<std::optional<double>(double)> phase_at;
    PhaseLog phase_log;
    if (log->count()) {
      phase_log = io::read_phase_log(opt->phase_log);
      phase_at = [&phase_log](double t) { return phase_log.phase_at(t); };
    } else {
      phase_at = gait_phase_source(load_gait(opt->gait).temporal_freq_rad_s, opt->t0);
    }
    std::optional<Trajectory> gt;
    if (!opt->groundtruth.empty()) {
      gt = io::read_trajectory_file(opt->groundtruth);
      if (!gt->stamped) {
        throw InputError(opt->groundtruth, "", "expected time stamps (TUM), got KITTI poses");
      }
    }
    const bool graph = src.graph.has_value();
    const Replay r = run_replay(src, phase_at, trust, gt ? &*gt : nullptr);

    nlohmann::ordered_json report;
    report["input"] = graph ? "g2o" : "tum";
    report["before"] = counts(r.unfiltered);
    report["after"] = counts(r.filtered);
    report["dropped"] = r.dropped;
    report["outside_phase_log"] = r.outside_phase_log;
    if (graph) {
      report["edges"] = {{"dropped", r.dropped_edges},
                         {"scaled", r.scaled_edges},
                         {"bridged", r.bridged_edges},
                         {"unbridged_gaps", r.unbridged_gaps}};
      report["fix_moved"] = r.fix_moved;
    }
    if (gt) {
      for (const auto& [name, side] :
           {std::pair<const char*, const ReplaySide*>{"unfiltered", &r.unfiltered},
            {"filtered", &r.filtered}}) {
        // Fewer than 3 associated poses: no alignment possible, null.
        report["ate"][name] = side->ate ? ate_json(side->ate->summary) : nullptr;
        report["rpe"][name] = side->rpe ? rpe_json(*side->rpe) : nullptr;
      }
    }
    // Both outputs are built before either is written: a failure leaves no half result.
    const std::string filtered =
        graph ? io::format_g2o(r.filtered_graph) : io::format_tum(r.filtered.poses);
    const std::string report_text = report.dump(2) + "\n";
    if (!opt->filtered_out.empty()) {
      write_output(opt->filtered_out, filtered);
    }
    write_output(opt->report, report_text);
  });
}

}  // namespace gaittrust::cli
