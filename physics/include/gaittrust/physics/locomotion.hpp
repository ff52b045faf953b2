#pragma once
// Locomotion on MuJoCo (docs/physics.md): the body model driven by joint commands, stepped, and
// what it did: the virtual chassis and the camera over time, measured and commanded joints, and
// the report's numbers. Without MuJoCo (GAITTRUST_BUILD_PHYSICS off or not found) run_locomotion
// throws InputError saying the build has no physics.
#include <Eigen/Geometry>
#include <atomic>
#include <exception>
#include <functional>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/physics/locomotion_settings.hpp>
#include <span>
#include <string>
#include <vector>

namespace gaittrust::physics {

// What drives the joints: the commanded angles at a time (the gait's convention; the chain's
// signs and offsets are applied in the simulation), the cycles of progress since t = 0
// (non-decreasing) and the gait phase the commands are at, in [0, 1) (runs backwards for a
// negative temporal frequency, conventions.md 2; empty: the fraction of the cycles).
struct JointDrive {
  std::function<void(double t_s, std::span<double> alpha_rad)> command;
  std::function<double(double t_s)> cycles;
  std::function<double(double t_s)> phase;
};

struct JointTracking {
  double rms_rad = 0.0;  // measured - commanded, over the window
  double max_rad = 0.0;
  double amplitude_ratio = 0.0;  // measured / commanded standard deviation
};

// The report's numbers (docs/physics.md "The report"), over the window: from the first time the
// drive has done one cycle (when the run is two cycles or longer) to the end.
struct LocomotionMetrics {
  double window_begin_s = 0.0, window_end_s = 0.0, window_cycles = 0.0;
  double distance_m_per_cycle = 0.0;
  double speed_m_s = 0.0;
  double direction_deg = 0.0;  // travel against the chassis long axis, counter-clockwise (+z)
  double heading_change_deg_per_cycle = 0.0;
  double slip = 0.0;
  double joint_tracking_rms_rad = 0.0;
  double amplitude_ratio = 0.0;
  std::vector<JointTracking> joints;
  double peak_joint_speed_rad_s = 0.0;            // measured
  double commanded_peak_joint_speed_rad_s = 0.0;  // the commands' own
  double speed_limited_share = 0.0, torque_limited_share = 0.0, saturation_share = 0.0;
  double mechanical_work_j = 0.0;
  double cost_of_transport = 0.0;  // infinity when the body did not move
  double total_mass_kg = 0.0;
};

struct LocomotionRun {
  int joints = 0;
  std::vector<double> time_s, cycles;               // per sample
  std::vector<double> phase;                        // per sample: the drive's phase, [0, 1)
  std::vector<Eigen::Isometry3d> chassis;           // world_from_chassis
  std::vector<Eigen::Isometry3d> camera;            // world_from_camera (optical frame)
  std::vector<Eigen::Isometry3d> head;              // world_from_frame_0 (the head body)
  std::vector<double> measured_rad, commanded_rad;  // samples x joints, gait convention
  LocomotionMetrics metrics;
  std::vector<std::string> warnings;
  double wall_s = 0.0;  // stepping only
  double realtime_factor() const;
};

// The MuJoCo version this build runs ("2.2.2"), or "none".
std::string mujoco_version();

// What run_locomotion throws when its cancel flag was set (the workbench's newer edit replaced
// the run): no result, nothing half written.
struct LocomotionCancelled : std::exception {
  const char* what() const noexcept override { return "locomotion run cancelled"; }
};

// `camera_mount` acts on the chain's camera as in the curve (conventions.md 18). InputError for an
// unstable run (NaN, runaway speeds, deep penetration), naming the time and the likely cause.
// `cancel`, when given, is read before the model is built and at every step: once true, the run
// stops with LocomotionCancelled (another thread sets it).
LocomotionRun run_locomotion(const RobotChain& chain, const JointDrive& drive,
                             const LocomotionSettings& settings,
                             const Eigen::Matrix3d& camera_mount = Eigen::Matrix3d::Identity(),
                             const std::atomic<bool>* cancel = nullptr);

}  // namespace gaittrust::physics
