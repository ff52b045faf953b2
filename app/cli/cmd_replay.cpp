// `replay --trajectory F (--phase-log F | --gait F --t0 S) --trust F [--stamps F]
//  [--groundtruth F] [--filtered-out F] [--report F] [--weighting W] [--no-optimize]
//  [--optimized-out F]`: gates a TUM trajectory or a g2o graph by the trust table, optimises both
// sides of a graph, and reports what it did (counts before and after, ATE and RPE of both).
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/g2o_line_numbers.hpp>
#include <gaittrust/io/replay_report.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/replay.hpp>
#include <gaittrust/slam/replay_inputs.hpp>
#include <iostream>
#include <memory>
#include <tuple>

#include "cli/bag_options.hpp"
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
    std::string weighting = "drop+scale", optimized_out;
    bool no_optimize = false;
    double t0 = 0.0;
    BagOptions bag;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("replay",
                                 "Gate a trajectory or g2o graph by a trust table; report counts "
                                 "and, with ground truth, ATE and RPE of both. A g2o graph is "
                                 "also optimised, unfiltered and gated (--no-optimize: not); a "
                                 "TUM trajectory is only gated (it has no graph to optimise)");
  auto* traj = cmd->add_option("--trajectory", opt->trajectory, "TUM trajectory or g2o pose graph");
  add_bag_options(cmd, opt->bag, true, false);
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
  auto* weighting = cmd->add_option(
      "--weighting", opt->weighting,
      "g2o only: drop (drop G = 0 and bridge), scale (keep all, information times G), "
      "drop+scale (default)");
  cmd->add_flag("--no-optimize", opt->no_optimize,
                "g2o only: gate without optimising (the report as before optimisation existed)");
  auto* optimized_out = cmd->add_option("--optimized-out", opt->optimized_out,
                                        "g2o only: write the optimised gated graph (g2o)");
  optimized_out->excludes("--no-optimize");
  cmd->callback([opt, traj, log, gait, t0, weighting, optimized_out] {
    const auto w = trust_weighting_of(opt->weighting);
    if (!w) {
      throw InputError("--weighting", "",
                       "expected drop, scale or drop+scale, got '" + opt->weighting + "'");
    }
    if (!traj->count() == !opt->bag.given()) {
      throw InputError("replay", "", "expected --trajectory F or --bag F --pose-topic T");
    }
    const bool phase_topic = !opt->bag.phase_topic.empty();
    if (int(log->count() > 0) + int(gait->count() > 0) + int(phase_topic) != 1) {
      throw InputError("replay", "",
                       "expected one of --phase-log F, --gait F --t0 S or --phase-topic T");
    }
    if (t0->count()) {
      check_number_option("--t0", opt->t0, -kMaxAbsReplayT0_s, kMaxAbsReplayT0_s);
    }
    // Every output is checked before any input is read, and all are written together at the
    // end: a bad output path or a failed write leaves every output as it was.
    const bool filtered_to_file = !opt->filtered_out.empty() && opt->filtered_out != "-";
    const bool report_to_file = !opt->report.empty() && opt->report != "-";
    const bool optimized_to_file = !opt->optimized_out.empty() && opt->optimized_out != "-";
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
    if (optimized_to_file) {
      io::check_output_path(opt->optimized_out);
      for (const auto& [name, other, to_file] :
           {std::tuple<const char*, const std::string*, bool>{"--filtered-out", &opt->filtered_out,
                                                              filtered_to_file},
            {"--report", &opt->report, report_to_file}}) {
        if (to_file && same_file(opt->optimized_out, *other)) {
          throw InputError(
              "--optimized-out", "",
              std::string("expected a file other than ") + name + "'s, got " + opt->optimized_out);
        }
      }
    }
    if (opt->filtered_out == "-" && opt->optimized_out == "-") {
      throw InputError("--optimized-out", "",
                       "expected a file when --filtered-out goes to standard output");
    }
    ReplayPaths paths;
    paths.input = opt->trajectory;
    paths.stamps = opt->stamps;
    paths.phase_source = gait->count() ? ReplayPhaseSource::gait : ReplayPhaseSource::phase_log;
    if (opt->bag.given()) {
      paths.input_trajectory = load_bag_trajectory(opt->bag);
    }
    if (phase_topic) {
      paths.phase_log_values = load_bag_phase_log(opt->bag);
    }
    paths.phase_log = opt->phase_log;
    paths.gait = opt->gait;
    paths.t0_s = opt->t0;
    paths.trust = opt->trust;
    paths.groundtruth = opt->groundtruth;
    const ReplayInputs in = load_replay_inputs(paths);
    for (const auto& w : in.warnings) {
      std::cerr << "gaittrust: " << w << "\n";
    }
    const bool graph = in.source.graph.has_value();
    if (!graph && weighting->count()) {
      throw InputError("--weighting", "",
                       "expected a g2o graph with --weighting, got the trajectory " + paths.input);
    }
    if (!graph && optimized_out->count()) {
      throw InputError("--optimized-out", "",
                       "expected a g2o graph to optimise, got the trajectory " + paths.input);
    }
    const std::optional<Trajectory>& gt = in.groundtruth;
    const Trajectory* gt_ptr = gt ? &*gt : nullptr;
    // The gait source always has a gait file here (--t0 needs --gait), so its rate is used.
    Replay r = run_replay(in.source, in.phase_at(0.0), *in.trust, gt_ptr, 0.02, nullptr, *w);
    // No file our own readers refuse: with nothing kept there is no trajectory or graph to write.
    for (const auto& [name, path] :
         {std::pair<const char*, const std::string*>{"--filtered-out", &opt->filtered_out},
          {"--optimized-out", &opt->optimized_out}}) {
      if (!path->empty() && r.filtered.poses.poses.empty()) {
        const std::size_t n = r.unfiltered.poses.poses.size();
        throw InputError(name, "",
                         "expected at least one kept " + std::string(graph ? "vertex" : "pose") +
                             " to write, got none: all " + std::to_string(n) +
                             " were dropped (nothing written; without " + name +
                             " the report is written)");
      }
    }
    if (graph && !opt->no_optimize) {
      // Line numbers for errors in the file's own graph (the gated graph's edges are named).
      const io::G2oLineNumbers lines = io::g2o_line_numbers(io::read_text_file(paths.input));
      GraphOptimizerOptions o;
      o.source = paths.input;
      o.lines = &lines;
      optimize_replay(r, in.source, gt_ptr, o);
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
    if (!opt->optimized_out.empty()) {
      route(opt->optimized_out, optimized_to_file, io::format_g2o(r.filtered_optimized->graph));
    }
    route(opt->report, report_to_file, io::format_replay_report(r, gt.has_value()));
    files.commit();
    if (!to_stdout.empty()) {
      write_output("-", to_stdout);
    }
  });
}

}  // namespace gaittrust::cli
