// `gait fit --joint-log LOG [--robot URDF] [--like G] [--against CMD_LOG] [--out FIT.gait.json]
// [--report R.json]`: the gait equation fitted to what the robot did (conventions.md 20), and
// against its command log, each joint's amplitude ratio and lag.
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/gait_fit_report.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/slam/gait_fit.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

#include "cli/common.hpp"
#include "cli/joint_log_arguments.hpp"

namespace gaittrust::cli {

namespace {

struct FitOptions {
  JointLogArguments log;
  GaitArgument like;  // --like F and the robot options
  std::string phase_log, against, out, report;
};

// A gait's URDF path (relative to `from_dir`) made relative to the folder of `out`.
std::string rebased_urdf(const std::string& urdf, const std::filesystem::path& from_dir,
                         const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path target = fs::absolute(from_dir / urdf).lexically_normal();
  const fs::path out_dir = fs::absolute(out).parent_path();
  return target.lexically_relative(out_dir).string();
}

void check_outputs(const FitOptions& o) {
  for (const auto& [option, path] :
       {std::pair<const char*, const std::string*>{"--out", &o.out}, {"--report", &o.report}}) {
    if (*path == "-") {
      throw InputError(option, "", "expected a file (the table goes to standard output)");
    }
  }
  check_outputs_are_not_inputs(
      {{"--out", o.out}, {"--report", o.report}},
      {&o.log.joint_log, &o.against, &o.phase_log, &o.like.file, &o.like.robot_source.urdf});
}

std::string cell(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return io::format_number(std::round(v * scale) / scale);
}

// One line per joint: what the robot did (its sinusoid) next to what it was told (the command's,
// with --against; else the fitted gait equation's amplitude at that joint).
std::string fit_table(const GaitFit& fit, bool against) {
  std::string t = against ? "joint\tk\tcommanded_rad\tmeasured_rad\tamplitude_ratio\tlag_s\t"
                            "offset_rad\tresidual_rad\n"
                          : "joint\tk\tgait_amplitude_rad\tmeasured_rad\tphase_rad\toffset_rad\t"
                            "residual_rad\n";
  for (const JointFit& j : fit.joints) {
    t += std::to_string(j.index) + "\t" + std::to_string(j.temporal_multiplier) + "\t";
    if (against) {
      t += cell(j.commanded_amplitude_rad.value_or(0.0), 4) + "\t" + cell(j.amplitude_rad, 4) +
           "\t" + (j.amplitude_ratio ? cell(*j.amplitude_ratio, 3) : std::string("-")) + "\t" +
           (j.lag_s ? cell(*j.lag_s, 4) : std::string("-")) + "\t";
    } else {
      const Wave& w =
          fit.gait.wave_of_joint(j.index) == WaveKind::lateral ? fit.gait.lateral : fit.gait.dorsal;
      t += cell(std::fabs(w.amplitude_rad + w.amplitude_slope_rad * (j.index / 2)), 4) + "\t" +
           cell(j.amplitude_rad, 4) + "\t" + cell(j.phase_rad, 4) + "\t";
    }
    t += cell(j.offset_rad, 4) + "\t" + cell(j.residual_rad, 4) + "\n";
  }
  return t;
}

void run_gait_fit(const FitOptions& o) {
  require_option("--joint-log", o.log.joint_log);
  const io::JointLogColumns columns = o.log.columns();
  GaitFitOptions fo;
  fo.period_s = parse_period(o.log.period);
  check_outputs(o);
  const JointLog log = io::read_joint_log(o.log.joint_log, columns);
  std::optional<Gait> like;
  if (!o.like.file.empty()) {
    like = load_gait(o.like.file);
    fo.like = &*like;
  }
  const RobotChain chain =
      joint_log_robot(o.like, like ? &*like : nullptr, log.joints, o.log.joint_log);
  std::optional<PhaseLog> phase_log;
  if (!o.phase_log.empty()) {
    if (o.log.period != "auto") {
      throw InputError("--period", "", "expected --period or --phase-log, not both");
    }
    phase_log = io::read_phase_log(o.phase_log);
    fo.phase_log = &*phase_log;
  }
  GaitFit fit = fit_gait(log, chain, fo);
  if (!o.against.empty()) {
    compare_with_command(fit, io::read_joint_log(o.against, columns), chain);
  }
  Gait& g = fit.gait;
  g.name = like ? like->name + "-fit" : "fit";
  g.description = "Fitted by gait fit to " + o.log.joint_log + ", phase 0 at log time " +
                  io::format_number(fit.t0_s) + " s";
  io::OutputBatch outputs;
  if (!o.out.empty()) {
    if (like && !like->robot.source.empty()) {
      g.robot.source.urdf = rebased_urdf(like->robot.source.urdf,
                                         std::filesystem::path(o.like.file).parent_path(), o.out);
    } else if (!o.like.robot_source.empty()) {
      g.robot.source = o.like.robot_source;
      g.robot.source.urdf = rebased_urdf(o.like.robot_source.urdf, ".", o.out);
    }
    outputs.add(o.out, io::format_gait(g));
  }
  if (!o.report.empty()) {
    outputs.add(o.report, io::format_gait_fit_report(fit, o.log.joint_log, o.against));
  }
  outputs.commit();
  write_output("-", fit_table(fit, !o.against.empty()));
  std::cerr << "gait fit: " << o.log.joint_log << ", steady window "
            << cell(fit.window_begin_s - log.time_s.front(), 3) << " s to "
            << cell(fit.window_end_s - log.time_s.front(), 3) << " s after its first row, period "
            << cell(2.0 * std::numbers::pi / g.temporal_freq_rad_s, 5) << " s, multipliers "
            << g.lateral.temporal_multiplier << " (lateral) and " << g.dorsal.temporal_multiplier
            << " (dorsal), rms residual " << cell(fit.residual_rad, 5) << " rad (start values "
            << cell(fit.start_residual_rad, 5) << "), phase 0 at log time "
            << io::format_number(fit.t0_s) << "\n";
}

}  // namespace

void add_gait_command(CLI::App& app) {
  auto* gait = app.add_subcommand("gait", "Gaits from what robots did: fit");
  gait->require_subcommand(1);
  auto o = std::make_shared<FitOptions>();
  auto* fit = gait->add_subcommand(
      "fit", "The gait equation fitted to a joint log's steady window (Ceres least squares)");
  std::vector<CLI::Option*> log_options;
  add_joint_log_arguments(fit, o->log, "The joint log CSV the robot recorded (required)",
                          log_options);
  fit->add_option("--phase-log", o->phase_log,
                  "The robot's own phase log (timestamp_s,phase): the window's period");
  o->like.file_option = fit->add_option(
      "--like", o->like.file,
      "A gait file: start values, temporal multipliers, robot and robot keys of the fitted gait");
  add_robot_options(fit, o->like);
  fit->add_option("--against", o->against,
                  "The command log of the same run: each joint's amplitude ratio and lag");
  fit->add_option("--out", o->out, "Write the fitted gait file");
  fit->add_option("--report", o->report, "Write the fit report (JSON)");
  fit->callback([o] { run_gait_fit(*o); });
}

}  // namespace gaittrust::cli
