#pragma once
// A joint log opened in the workbench (File > Open joint log..., or dropped): the measured curve
// `curve --joint-log --gait G` computes on the current robot, drawn over the model curve with its
// band, and the gait fit of the log (`gait fit --like G`) with each joint's amplitude ratio and
// lag against the current gait's command (the gait equation sampled at the log's times, phase 0
// at the log time the gait's own fit put it, else at the fit's t0_s), as `gait fit --against`
// reports them. No ImGui.
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/slam/gait_fit.hpp>
#include <gaittrust/slam/joint_log.hpp>
#include <optional>
#include <string>

namespace gaittrust::gui {

struct JointLogReadout {
  std::string path;
  JointLog log;
  io::CurveCsv curve;  // the measured curve, as `curve --joint-log --gait G` writes it
  GaitFit fit;         // its joints compared with the gait's command
  double compute_ms = 0.0;
  // The range of the joints' amplitude ratio and lag (joints whose command moves).
  double ratio_min = 0.0, ratio_max = 0.0, lag_min_s = 0.0, lag_max_s = 0.0;
  bool command_timed = false;  // compared with a command of known time (else lags are relative)
};

// What `gait` commands at the rows' times of `log` (phase 0 at t0_s), in the joints' convention
// (q = sign alpha + offset): the command log `gait fit --against` compares with.
JointLog command_log_of(const Gait& gait, const RobotChain& chain, const JointLog& log,
                        double t0_s);

// The joints' amplitude ratio and lag against `gait`'s command (and their ranges) again: the
// fit stays, the command is the new gait's (after an edit or "Use fitted gait").
// command_t0_s: the log time of the gait's phase 0 when it is known (a gait fitted to the command
// log of the same run); else the fit's t0_s, so a delay common to all joints does not show.
void compare_readout_with(JointLogReadout& readout, const Gait& gait, const RobotChain& chain,
                          std::optional<double> command_t0_s);

// Reads and analyses the joint log at `path` (a CSV, columns found as `curve --joint-log` finds
// them by default). InputError naming the file (and line, or the joint counts) when it does not
// read or does not fit the gait and chain.
JointLogReadout read_joint_log_readout(const std::string& path, const Gait& gait,
                                       const RobotChain& chain, std::optional<double> command_t0_s);

}  // namespace gaittrust::gui
