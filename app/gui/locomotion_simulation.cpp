// The workbench's locomotion run on the physics library: the same drive and settings as
// `gaittrust locomote` with its defaults (physics::gait_drive, timing_drive, gait_defaults).
#include "gui/locomotion_simulation.hpp"

#include <chrono>
#include <gaittrust/error.hpp>
#include <gaittrust/physics/body_points.hpp>
#include <gaittrust/physics/gait_drive.hpp>
#include <gaittrust/physics/locomotion.hpp>

namespace gaittrust::gui {

namespace {

// What the view and the readout take of a finished run.
void take_run(const physics::LocomotionRun& run, const RobotChain& chain, LocomotionResult& out) {
  const physics::LocomotionMetrics& m = run.metrics;
  out.distance_m_per_cycle = m.distance_m_per_cycle;
  out.speed_m_s = m.speed_m_s;
  out.direction_deg = m.direction_deg;
  out.heading_change_deg_per_cycle = m.heading_change_deg_per_cycle;
  out.slip = m.slip;
  out.cost_of_transport = m.cost_of_transport;
  out.amplitude_ratio = m.amplitude_ratio;
  out.joint_tracking_rms_rad = m.joint_tracking_rms_rad;
  out.warnings = run.warnings;
  out.time_s = run.time_s;
  out.phase = run.phase;
  double z_up = 0.0;
  std::size_t first = run.time_s.size() - 1, last = first;
  for (std::size_t i = 0; i < run.time_s.size(); ++i) {
    out.poses.push_back(physics::simulated_pose(chain, run, i));
    out.path.push_back(run.chassis[i].translation());
    if (run.time_s[i] >= m.window_begin_s - 1e-9) {
      first = std::min(first, i);
      z_up += run.chassis[i].linear()(2, 2);
    }
  }
  Eigen::Vector3d travel = run.chassis[last].translation() - run.chassis[first].translation();
  travel.z() = 0.0;
  out.travel = travel.norm() > 0.0 ? Eigen::Vector3d(travel.normalized()) : travel;
  out.chassis_z_up = z_up < 0.0 ? -1.0 : 1.0;
}

}  // namespace

bool locomotion_physics_built() {
  return true;
}

LocomotionResult simulate_locomotion(const LocomotionRequest& request,
                                     const std::atomic<bool>& cancel) {
  const auto start = std::chrono::steady_clock::now();
  LocomotionResult out;
  out.id = request.id;
  out.gait = request.gait;
  out.timed = request.timing != nullptr;
  const Gait& gait = request.gait;
  try {
    const RobotChain chain = request.robot ? *request.robot : builtin_chain(gait.robot);
    if (!request.timing && gait.temporal_freq_rad_s == 0.0) {
      throw InputError("locomotion", "temporal_freq_rad_s", "a gait that moves (omega != 0)");
    }
    const physics::GaitDrive drive = request.timing
                                         ? physics::timing_drive(gait, request.timing, "timing")
                                         : physics::gait_drive(gait, gait.temporal_freq_rad_s);
    physics::LocomotionSettings settings = physics::gait_defaults(chain, &gait);
    settings.duration_s = request.cycles * drive.cycle_s;
    const physics::LocomotionRun run = physics::run_locomotion(
        chain, drive.joints, settings, gait.robot.camera_mount.rotation(), &cancel);
    take_run(run, chain, out);
  } catch (const physics::LocomotionCancelled&) {
    out.cancelled = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.compute_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gaittrust::gui
