#pragma once
// What the robot did (conventions.md "Joint logs"): the head deviation and angular speed of every
// row of a joint log on the robot's chain, the steady window (the log without the ramps from the
// home pose into the gait and back), the period and phase, and the curve folded by phase over the
// window's cycles in the recorded-curve form (slam/recorded_curve.hpp), so trust and timing take
// it as they take a recording's.
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/slam/joint_log.hpp>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/slam/recorded_curve.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust {

struct JointLogCurveOptions {
  std::optional<double> period_s;       // none: estimated from all joints together (--period auto)
  const PhaseLog* phase_log = nullptr;  // the robot's own phase (--phase-log); overrides the period
  const Gait* gait = nullptr;  // phase 0 aligned to this gait's (least squares over the window)
  CameraMount camera_mount;    // on top of the chain's camera
  int bins = kDefaultRecordedBins;
};

// One row of the log: its time as in the log, its phase in [0, 1), the deviation and the angular
// speed (central difference over the neighbouring rows; one-sided at the ends).
struct JointLogSeriesRow {
  double time_s = 0.0, phase = 0.0, deviation_deg = 0.0, angular_speed_deg_s = 0.0;
};

struct JointLogCurve {
  std::size_t first_row = 0, last_row = 0;  // the steady window, inclusive
  double window_begin_s = 0.0, window_end_s = 0.0;
  double period_s = 0.0;  // average over the window
  double t0_s = 0.0;      // a time of phase 0: phase(t) = frac((t - t0_s) / period_s)
  bool period_estimated = false;
  std::vector<JointLogSeriesRow> series;  // one per log row
  RecordedCurve curve;                    // the window folded into bins
};

// The period of the rows [first, last] from all joints together: the lag of the highest peak of
// the joints' summed autocorrelation (resampled to the median time step; the smallest lag among
// peaks within 10 % of the highest, so a gait of 2:1 waves is not taken at twice its period),
// refined by a parabola. None when no peak exists (a log that does not repeat).
std::optional<double> estimate_joint_log_period_s(const JointLog& log, std::size_t first,
                                                  std::size_t last);

// InputError naming the log's file when its joint count is not the chain's, when no period is
// found, when the steady window holds fewer than 2 cycles, or when the phase log does not cover
// the window.
JointLogCurve compute_joint_log_curve(const JointLog& log, const RobotChain& chain,
                                      const JointLogCurveOptions& options);

}  // namespace gaittrust
