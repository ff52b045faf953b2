// `replay --trajectory F (--phase-log F | --gait F --t0 S) --trust F [--stamps F]
//  [--groundtruth F] [--filtered-out F] [--report F]`: gates a TUM trajectory or a g2o graph by
// the trust table and reports what it did (counts before and after, ATE and RPE of both).
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/replay_report.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/slam/replay_inputs.hpp>
#include <iostream>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

// Two names for one file (a link, "./f" and "f"): the batch would write it twice, one output lost.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec_a, ec_b;
  const auto pa = std::filesystem::weakly_canonical(a, ec_a);
  const auto pb = std::filesystem::weakly_canonical(b, ec_b);
  return !ec_a && !ec_b && pa == pb;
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
  cmd->callback([opt, log, gait, t0] {
    if (!log->count() && !gait->count()) {
      throw InputError("replay", "", "expected --phase-log F or --gait F --t0 S");
    }
    if (t0->count()) {
      check_number_option("--t0", opt->t0, -kMaxAbsReplayT0_s, kMaxAbsReplayT0_s);
    }
    // Every output is checked before any input is read, and all are written together at the
    // end: a bad output path or a failed write leaves every output as it was.
    const bool filtered_to_file = !opt->filtered_out.empty() && opt->filtered_out != "-";
    const bool report_to_file = !opt->report.empty() && opt->report != "-";
    if (filtered_to_file) {
      io::check_output_path(opt->filtered_out);
    }
    if (report_to_file) {
      io::check_output_path(opt->report);
      if (filtered_to_file && same_file(opt->filtered_out, opt->report)) {
        throw InputError("--report", "",
                         "expected a file other than --filtered-out's, got " + opt->report);
      }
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
    // No file our own readers refuse: with nothing kept there is no trajectory or graph to write.
    if (!opt->filtered_out.empty() && r.filtered.poses.poses.empty()) {
      const std::size_t n = r.unfiltered.poses.poses.size();
      throw InputError("--filtered-out", "",
                       "expected at least one kept " + std::string(graph ? "vertex" : "pose") +
                           " to write, got none: all " + std::to_string(n) +
                           " were dropped (nothing written; without --filtered-out the report "
                           "is written)");
    }
    io::OutputBatch files;
    std::string to_stdout;
    auto route = [&](const std::string& path, bool to_file, std::string text) {
      if (to_file) {
        files.add(path, std::move(text));
      } else {
        to_stdout += text;
      }
    };
    if (!opt->filtered_out.empty()) {
      route(opt->filtered_out, filtered_to_file,
            graph ? io::format_g2o(r.filtered_graph) : io::format_tum(r.filtered.poses));
    }
    route(opt->report, report_to_file, io::format_replay_report(r, gt.has_value()));
    files.commit();
    if (!to_stdout.empty()) {
      write_output("-", to_stdout);
    }
  });
}

}  // namespace gaittrust::cli
