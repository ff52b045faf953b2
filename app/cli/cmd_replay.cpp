// `replay --trajectory F (--phase-log F | --gait F --t0 S) --trust F [--stamps F]
//  [--groundtruth F] [--filtered-out F] [--report F] [--weighting W] [--no-optimize]
//  [--optimized-out F]`: gates a TUM trajectory or a g2o graph by the trust table, optimises both
// sides of a graph, and reports what it did (counts before and after, ATE and RPE of both).
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/g2o_line_numbers.hpp>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/io/replay_report.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <iostream>
#include <memory>
#include <tuple>

#include "cli/bag_options.hpp"
#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

struct ReplayOptions {
  GaitArgument gait;
  std::string trajectory, phase_log, trust, stamps, groundtruth, filtered_out, report;
  std::string weighting = "drop+scale", optimized_out;
  bool no_optimize = false, clip_information = false;
  double t0 = 0.0;
  BagOptions bag;
  CLI::Option *trajectory_option = nullptr, *phase_log_option = nullptr;
  CLI::Option *t0_option = nullptr, *weighting_option = nullptr;
  CLI::Option *optimized_out_option = nullptr, *clip_option = nullptr;
};

void add_replay_options(CLI::App* cmd, ReplayOptions& o) {
  o.trajectory_option =
      cmd->add_option("--trajectory", o.trajectory, "TUM trajectory or g2o pose graph");
  add_bag_options(cmd, o.bag, true, false);
  o.phase_log_option = cmd->add_option("--phase-log", o.phase_log, "Phase log: timestamp_s,phase");
  add_gait_argument(cmd, o.gait, "Gait file: phase(t) = frac((t - t0) omega / 2 pi)",
                    RobotOptions::phase_only);
  o.t0_option =
      cmd->add_option("--t0", o.t0, "Time of phase 0, with --gait or --preset (required)");
  o.phase_log_option->excludes(o.gait.file_option)->excludes(o.gait.preset_option);
  cmd->add_option("--trust", o.trust, "Trust table (JSON, CSV or YAML)")->required();
  cmd->add_option("--stamps", o.stamps,
                  "Graph vertex times: 'id timestamp_s' rows or a TUM file (default: the id)");
  cmd->add_option("--groundtruth", o.groundtruth, "Ground truth for ATE and RPE of both");
  cmd->add_option("--filtered-out", o.filtered_out,
                  "Write the filtered trajectory (TUM) or graph (g2o)");
  cmd->add_option("--report", o.report, "Write the JSON report here (default: standard output)");
  o.weighting_option = cmd->add_option(
      "--weighting", o.weighting,
      "g2o only: drop (drop G = 0 and bridge), scale (keep all, information times G), "
      "drop+scale (default)");
  cmd->add_flag("--no-optimize", o.no_optimize,
                "g2o only: gate without optimising (the report as before optimisation existed)");
  o.optimized_out_option = cmd->add_option("--optimized-out", o.optimized_out,
                                           "g2o only: write the optimised gated graph (g2o)");
  o.optimized_out_option->excludes("--no-optimize");
  o.clip_option = cmd->add_flag("--clip-information", o.clip_information,
                                "g2o only: set negative eigenvalues of indefinite information "
                                "blocks to zero (says how many on stderr)");
}

// One input and one phase source, and the weighting named.
TrustWeighting checked_replay_choices(const ReplayOptions& o) {
  const auto w = trust_weighting_of(o.weighting);
  if (!w) {
    throw InputError("--weighting", "",
                     "expected drop, scale or drop+scale, got '" + o.weighting + "'");
  }
  if (!o.trajectory_option->count() == !o.bag.given()) {
    throw InputError("replay", "", "expected --trajectory F or --bag F --pose-topic T");
  }
  const bool phase_topic = !o.bag.phase_topic.empty();
  const bool gait = o.gait.given();
  if (int(o.phase_log_option->count() > 0) + int(gait) + int(phase_topic) != 1) {
    throw InputError("replay", "",
                     "expected one of --phase-log F, --gait F --t0 S, --preset NAME --t0 S or "
                     "--phase-topic T");
  }
  // A silent t0 = 0 gives a run on Unix time (or any clock not started at the gait's phase 0)
  // meaningless phases: the time of phase 0 is always said.
  if (gait != (o.t0_option->count() > 0)) {
    throw InputError("--t0", "",
                     gait ? "expected --t0 S with --gait or --preset: the time of phase 0 on the "
                            "trajectory's clock (--t0 0 when the run starts at phase 0)"
                          : "expected --gait F or --preset NAME with --t0");
  }
  if (o.t0_option->count()) {
    check_number_option("--t0", o.t0, -kMaxAbsReplayT0_s, kMaxAbsReplayT0_s);
  }
  return *w;
}

// Which outputs go to files (the others, "-", to standard output).
struct ReplayOutputs {
  bool filtered_to_file = false, report_to_file = false, optimized_to_file = false;
};

// Every output is checked before any input is read, and all are written together at the end: a
// bad output path or a failed write leaves every output as it was.
ReplayOutputs checked_replay_outputs(const ReplayOptions& o) {
  ReplayOutputs to;
  to.filtered_to_file = !o.filtered_out.empty() && o.filtered_out != "-";
  to.report_to_file = !o.report.empty() && o.report != "-";
  to.optimized_to_file = !o.optimized_out.empty() && o.optimized_out != "-";
  io::check_output_paths({{"--filtered-out", o.filtered_out},
                          {"--report", o.report},
                          {"--optimized-out", o.optimized_out}});
  if (o.filtered_out == "-" && o.optimized_out == "-") {
    throw InputError("--optimized-out", "",
                     "expected a file when --filtered-out goes to standard output");
  }
  return to;
}

ReplayInputs load_replay_command_inputs(const ReplayOptions& o) {
  ReplayPaths paths;
  paths.input = o.trajectory;
  paths.stamps = o.stamps;
  paths.phase_source = o.gait.given() ? ReplayPhaseSource::gait : ReplayPhaseSource::phase_log;
  if (o.bag.given()) {
    paths.input_trajectory = load_bag_trajectory(o.bag);
  }
  if (!o.bag.phase_topic.empty()) {
    paths.phase_log_values = load_bag_phase_log(o.bag);
  }
  paths.phase_log = o.phase_log;
  paths.gait = o.gait.file;  // a preset's rate is given to phase_at by the caller
  paths.t0_s = o.t0;
  paths.trust = o.trust;
  paths.groundtruth = o.groundtruth;
  OpenedReplay opened = open_replay(paths);
  if (opened.simulation) {
    throw InputError(paths.input, "",
                     "expected a trajectory or g2o graph file, got a simulation folder (the "
                     "workbench's replay panel opens one: gaittrust-gui --replay DIR)");
  }
  ReplayInputs in = std::move(opened.inputs);
  for (const auto& w : in.warnings) {
    std::cerr << "gaittrust: " << w << "\n";
  }
  const bool graph = in.source.graph.has_value();
  if (graph && o.stamps.empty()) {
    std::cerr << "gaittrust: warning: " << paths.input
              << ": a g2o graph without --stamps: each vertex id is taken as its time in seconds "
                 "(give --stamps F, 'id timestamp_s' rows or a TUM file)\n";
  }
  if (!graph && o.clip_option->count()) {
    throw InputError(
        "--clip-information", "",
        "expected a g2o graph with --clip-information, got the trajectory " + paths.input);
  }
  if (graph && o.clip_information) {
    clip_information_option(*in.source.graph, paths.input);
  }
  if (!graph && o.weighting_option->count()) {
    throw InputError("--weighting", "",
                     "expected a g2o graph with --weighting, got the trajectory " + paths.input);
  }
  if (!graph && o.optimized_out_option->count()) {
    throw InputError("--optimized-out", "",
                     "expected a g2o graph to optimise, got the trajectory " + paths.input);
  }
  return in;
}

// No file our own readers refuse: with nothing kept there is no trajectory or graph to write.
void check_something_kept(const ReplayOptions& o, const Replay& r, bool graph) {
  for (const auto& [name, path] :
       {std::pair<const char*, const std::string*>{"--filtered-out", &o.filtered_out},
        {"--optimized-out", &o.optimized_out}}) {
    if (!path->empty() && r.filtered.poses.poses.empty()) {
      const std::size_t n = r.unfiltered.poses.poses.size();
      throw InputError(name, "",
                       "expected at least one kept " + std::string(graph ? "vertex" : "pose") +
                           " to write, got none: all " + std::to_string(n) +
                           " were dropped (nothing written; without " + name +
                           " the report is written)");
    }
  }
}

void write_replay_outputs(const ReplayOptions& o, const ReplayOutputs& to, const Replay& r,
                          bool graph, bool with_groundtruth) {
  io::OutputBatch files;
  std::string to_stdout;
  auto route = [&](const std::string& path, bool to_file, std::string text) {
    if (to_file) {
      files.add(path, std::move(text));
    } else {
      to_stdout += text;
    }
  };
  if (!o.filtered_out.empty()) {
    route(o.filtered_out, to.filtered_to_file,
          graph ? io::format_g2o(r.filtered_graph) : io::format_tum(r.filtered.poses));
  }
  if (!o.optimized_out.empty()) {
    route(o.optimized_out, to.optimized_to_file, io::format_g2o(r.filtered_optimized->graph));
  }
  route(o.report, to.report_to_file, io::format_replay_report(r, with_groundtruth));
  files.commit();
  if (!to_stdout.empty()) {
    write_output("-", to_stdout);
  }
}

void run_replay_command(const ReplayOptions& o) {
  const TrustWeighting weighting = checked_replay_choices(o);
  const ReplayOutputs to = checked_replay_outputs(o);
  const ReplayInputs in = load_replay_command_inputs(o);
  const bool graph = in.source.graph.has_value();
  const std::optional<Trajectory>& gt = in.groundtruth;
  const Trajectory* gt_ptr = gt ? &*gt : nullptr;
  // The gait source's rate: the gait file's (read with the inputs), else the preset's.
  const double preset_rate_rad_s =
      o.gait.preset_option->count() ? o.gait.load().temporal_freq_rad_s : 0.0;
  Replay r = run_replay(in.source, in.phase_at(preset_rate_rad_s), *in.trust, gt_ptr, 0.02, nullptr,
                        weighting);
  check_something_kept(o, r, graph);
  if (graph && !o.no_optimize) {
    // Line numbers for errors in the file's own graph (the gated graph's edges are named).
    const io::G2oLineNumbers lines = io::g2o_line_numbers(io::read_text_file(o.trajectory));
    GraphOptimizerOptions options;
    options.source = o.trajectory;
    options.lines = &lines;
    optimize_replay(r, in.source, gt_ptr, options);
  }
  write_replay_outputs(o, to, r, graph, gt.has_value());
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto opt = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand("replay",
                                 "Gate a trajectory or g2o graph by a trust table; report counts "
                                 "and, with ground truth, ATE and RPE of both. A g2o graph is "
                                 "also optimised, unfiltered and gated (--no-optimize: not); a "
                                 "TUM trajectory is only gated (it has no graph to optimise)");
  add_replay_options(cmd, *opt);
  cmd->callback([opt] { run_replay_command(*opt); });
}

}  // namespace gaittrust::cli
