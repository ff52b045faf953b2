#pragma once
// The deviation curve of recorded motion (conventions.md 15): from a sensor's trajectory (poses
// world_from_sensor, e.g. motion capture or an IMU-fused pose) and the robot's phase log, the
// angle between a sensor axis and a reference direction, and the sensor's angular speed, folded by
// phase into S bins over all recorded cycles. For any cyclic robot: nothing here knows the gait.
#include <Eigen/Core>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust {

inline constexpr int kDefaultRecordedBins = 100;

struct RecordedCurveOptions {
  Eigen::Vector3d sensor_axis = Eigen::Vector3d::UnitZ();  // unit, in the sensor frame
  // Unit, in the world frame; none: the direction of travel over the surrounding cycle.
  std::optional<Eigen::Vector3d> reference_axis;
  // With reference_axis: that axis in these poses' frame at the sample's time (e.g. a robot's
  // chassis, interpolated in time), and the sensor's rotation measured relative to them, so the
  // curve is the model's in form (not owned; null: a world axis).
  const Trajectory* reference_frames = nullptr;
  int bins = kDefaultRecordedBins;  // kMinSamples .. kMaxSamples
};

// Bin i is phase i / S. `cycles` counts the recorded cycles that reach its phase (0: an empty
// bin, its numbers are not defined); the deviation is the mean over those cycles, with the least
// and the largest. The angular speed (deg/s) is over the step from phase i / S to (i + 1) / S, at
// the recording's average phase rate; `speed_cycles` counts the cycles that hold the whole step.
struct RecordedBin {
  int cycles = 0;
  double deviation_deg = 0.0, deviation_min_deg = 0.0, deviation_max_deg = 0.0;
  int speed_cycles = 0;
  double angular_speed_deg_s = 0.0;
};

struct RecordedCurve {
  double cycles_per_s = 0.0;  // the recording's average phase rate, > 0
  double cycles = 0.0;        // phase progress over the poses used
  long long poses_used = 0;   // poses inside the phase log's span
  std::vector<RecordedBin> bins;

  double phase(int i) const { return static_cast<double>(i) / static_cast<double>(bins.size()); }
  // Whether every bin holds a deviation and a speed.
  bool complete() const;
  // As a model curve (the angular speed per cycle at cycles_per_s); requires complete().
  DeviationCurve as_curve() const;
};

// Throws InputError naming `source` (the trajectory's file) when fewer than two poses lie in the
// phase log's span, when the phase turns back during the recording, when the sensor did not move
// over a cycle with the travel reference, or when the poses span no whole step of a bin; naming
// `reference_source` when the reference frames hold fewer than two poses. Samples outside the
// reference frames' time span are left out.
RecordedCurve compute_recorded_curve(const Trajectory& sensor, const PhaseLog& log,
                                     const RecordedCurveOptions& options, const std::string& source,
                                     const std::string& reference_source = "");

}  // namespace gaittrust
