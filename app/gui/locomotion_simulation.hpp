#pragma once
// The workbench's locomotion run (the Locomotion readout, "Play physics"): the gait on MuJoCo as
// `gaittrust locomote --gait G [--timing T] [--robot URDF]` runs it with its defaults (4 cycles,
// the gait's rate and robot keys), reduced to what the 3D view shows. The types name no physics
// header: the workbench links the physics library only when it is built (GAITTRUST_BUILD_PHYSICS,
// MuJoCo found); without it simulate_locomotion says "physics not built". No ImGui.
#include <Eigen/Core>
#include <atomic>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <memory>
#include <string>
#include <vector>

namespace gaittrust::gui {

struct LocomotionRequest {
  long long id = 0;  // the readout's count of requests (a newer one has a larger id)
  Gait gait;
  std::shared_ptr<const RobotChain> robot;    // null: the gait's built-in chain
  std::shared_ptr<const TimingTable> timing;  // null: the gait's own rate (else `--timing`)
  double cycles = 4.0;                        // `locomote --cycles`
};

struct LocomotionResult {
  long long id = 0;  // the request's
  Gait gait;
  bool timed = false;
  bool cancelled = false;  // stopped on its cancel flag: nothing below
  std::string error;       // an unstable run, or physics not built: no numbers
  std::vector<std::string> warnings;
  // report.json's numbers.
  double distance_m_per_cycle = 0.0, speed_m_s = 0.0, direction_deg = 0.0;
  double heading_change_deg_per_cycle = 0.0, slip = 0.0, cost_of_transport = 0.0;
  double amplitude_ratio = 0.0, joint_tracking_rms_rad = 0.0;
  double compute_ms = 0.0;
  // Play physics: the run's samples (100 a second), the simulated body at each (world frame),
  // the chassis' path, the travel's unit direction on the floor over the report's window, and
  // the sign of the chassis z's world z there (direction_deg is counter-clockwise about +z).
  std::vector<double> time_s, phase;  // phase: the drive's (the gait's own), per sample
  std::vector<GaitPose> poses;
  std::vector<Eigen::Vector3d> path;
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();
  double chassis_z_up = 1.0;
};

// Whether this build can simulate (false: GAITTRUST_BUILD_PHYSICS off or MuJoCo not found).
bool locomotion_physics_built();

// Runs the request (on the calling thread); `cancel` is read at every step, and once it is true
// the result comes back with cancelled set. Errors (InputError of an unstable run) are the
// result's error, never thrown.
LocomotionResult simulate_locomotion(const LocomotionRequest& request,
                                     const std::atomic<bool>& cancel);

}  // namespace gaittrust::gui
