#pragma once
// What the robot did against what it was told (`gait fit`, conventions.md 20): the gait equation
// (conventions.md 2) fitted by least squares (Ceres) to a joint log's steady window, the joints'
// own sinusoids at the fitted frequencies, and, against a command log, each joint's amplitude
// ratio and lag.
#include <cstddef>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/slam/joint_log.hpp>
#include <gaittrust/slam/phase_log.hpp>
#include <optional>
#include <vector>

namespace gaittrust {

struct GaitFitOptions {
  // Start values and temporal multipliers (else detected), the branch of each wave's spatial
  // frequency, phase 0 near its phase 0, and the robot keys of the fitted gait.
  const Gait* like = nullptr;
  std::optional<double> period_s;       // none: estimated (curve --joint-log's --period auto)
  const PhaseLog* phase_log = nullptr;  // the window's period from the robot's own phase
};

// One joint over the window, in the gait's angle convention (alpha = (q - offset) / sign):
// alpha ~ offset_rad + amplitude_rad sin(k omega (t - t0_s) + phase_rad), by linear least squares
// at its wave's fitted frequency k omega.
struct JointFit {
  int index = 0;
  int temporal_multiplier = 1;
  double amplitude_rad = 0.0, offset_rad = 0.0, phase_rad = 0.0;
  double residual_rad = 0.0;  // rms of the log minus the fitted gait equation at this joint
  // Against a command log: the command's own sinusoid at the same frequency and t0_s,
  // amplitude_ratio = measured / commanded (none for a command that does not move), lag_s the
  // measured phase's delay behind the command's (wrapped to half a cycle of the joint's wave).
  std::optional<double> commanded_amplitude_rad, commanded_offset_rad, amplitude_ratio, lag_s;
};

struct GaitFit {
  Gait gait;  // the fitted gait; its phase 0 is at log time t0_s
  std::size_t first_row = 0, last_row = 0;
  double window_begin_s = 0.0, window_end_s = 0.0;  // the steady window, log time
  double t0_s = 0.0;                                // phase(t) = frac((t - t0_s) omega / 2 pi)
  double residual_rad = 0.0;                        // rms over the window's rows and joints
  double start_residual_rad = 0.0;                  // the same at the start values, before Ceres
  int iterations = 0;
  std::vector<JointFit> joints;
};

// InputError naming the log's file for what curve --joint-log refuses (too short, no period, a
// joint count that is not the chain's, joints that do not move).
GaitFit fit_gait(const JointLog& log, const RobotChain& chain, const GaitFitOptions& options);

// Fills the joints' command fields from `command` over the fit's window. InputError naming the
// command log when its joint count differs or it does not cover the window.
void compare_with_command(GaitFit& fit, const JointLog& command, const RobotChain& chain);

}  // namespace gaittrust
