#include "gui/joint_log_readout.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <gaittrust/io/joint_log_curve_csv.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/slam/joint_log_curve.hpp>
#include <numbers>

namespace gaittrust::gui {

JointLog command_log_of(const Gait& gait, const RobotChain& chain, const JointLog& log,
                        double t0_s) {
  JointLog cmd = log;
  cmd.source = "the gait " + gait.name + "'s command";
  std::vector<double> alpha(static_cast<std::size_t>(log.joints));
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double phase =
        wrap_phase(gait.temporal_freq_rad_s * (log.time_s[r] - t0_s) / (2.0 * std::numbers::pi));
    gait.joint_angles_rad(phase, alpha);
    for (int j = 0; j < log.joints; ++j) {
      const ChainJoint& joint = chain.joints[static_cast<std::size_t>(j)];
      cmd.angles_rad[r * static_cast<std::size_t>(log.joints) + static_cast<std::size_t>(j)] =
          joint.sign * alpha[static_cast<std::size_t>(j)] + joint.offset_rad;
    }
  }
  return cmd;
}

void compare_readout_with(JointLogReadout& out, const Gait& gait, const RobotChain& chain,
                          std::optional<double> command_t0_s) {
  out.command_timed = command_t0_s.has_value();
  out.ratio_min = out.ratio_max = out.lag_min_s = out.lag_max_s = 0.0;
  compare_with_command(
      out.fit, command_log_of(gait, chain, out.log, command_t0_s.value_or(out.fit.t0_s)), chain);
  bool first = true;
  for (const JointFit& j : out.fit.joints) {
    if (!j.amplitude_ratio || !j.lag_s) {
      continue;
    }
    out.ratio_min = first ? *j.amplitude_ratio : std::min(out.ratio_min, *j.amplitude_ratio);
    out.ratio_max = first ? *j.amplitude_ratio : std::max(out.ratio_max, *j.amplitude_ratio);
    out.lag_min_s = first ? *j.lag_s : std::min(out.lag_min_s, *j.lag_s);
    out.lag_max_s = first ? *j.lag_s : std::max(out.lag_max_s, *j.lag_s);
    first = false;
  }
}

JointLogReadout read_joint_log_readout(const std::string& path, const Gait& gait,
                                       const RobotChain& chain,
                                       std::optional<double> command_t0_s) {
  const auto start = std::chrono::steady_clock::now();
  JointLogReadout out;
  out.path = path;
  out.log = io::read_joint_log(path, {});
  const JointLog& log = out.log;
  JointLogCurveOptions co;
  co.gait = &gait;
  co.camera_mount = gait.robot.camera_mount;
  // Through the CLI's own CSV text, so the overlay is exactly the file `curve --joint-log` writes.
  out.curve = io::parse_curve_csv(
      io::format_joint_log_curve_csv(compute_joint_log_curve(log, chain, co)), path);
  GaitFitOptions fo;
  fo.like = &gait;
  out.fit = fit_gait(log, chain, fo);
  compare_readout_with(out, gait, chain, command_t0_s);
  out.compute_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gaittrust::gui
