#pragma once
// The paper's pseudo motion model: the virtual chassis moves through the world at a constant
// speed along its own x axis (forward, slithering) or y axis (sideways, sidewinding), its axes
// fixed to the world's (chassis x = world +x, y = +y, z = +z). The camera pose in the world is
// T_world_chassis(t) * T_chassis_camera(phase(t)), the second from the gait's kinematics and
// camera mount (GaitPose::chassis_from_camera), with phase(t) from the gait's temporal frequency;
// an optional dwell factor slows the phase inside the trusted regions (gait timing).
// Camera frame: the optical frame of TUM and OpenCV: z the optical axis, x right, y down (the
// head's camera frame, whose y is up, turned half a turn about z).
#include <Eigen/Geometry>
#include <gaittrust/gait.hpp>
#include <gaittrust/timing.hpp>
#include <gaittrust/trust.hpp>
#include <optional>
#include <vector>

namespace gaittrust {

enum class MotionDirection { forward, sideways };

class MotionModel {
 public:
  // The chassis origin rides at a constant height: the lowest module centre over the whole cycle
  // is `clearance_m` above the floor z = 0 (a module's radius, for a snake lying on the floor), so
  // no module and no camera ever goes below it. dwell: with a table and a factor > 1, the phase
  // advances `factor` times slower where G > 0.
  MotionModel(Gait gait, MotionDirection direction, double speed_m_s, double clearance_m,
              std::optional<TrustTable> dwell_table = std::nullopt, double dwell_factor = 1.0);
  double chassis_height_m() const { return height_m_; }

  const Gait& gait() const { return gait_; }
  // Gait phase in [0, 1) at time t >= 0 (phase 0 at t = 0).
  double phase_at(double t_s) const;
  Eigen::Isometry3d world_from_chassis(double t_s) const;
  Eigen::Isometry3d world_from_camera(double t_s) const;

 private:
  Gait gait_;
  MotionDirection direction_;
  double speed_m_s_, height_m_;
  double nominal_cycle_s_ = 1.0;
  std::optional<DwellWarp> dwell_;  // with a dwell: the time warp of timing.hpp
};

}  // namespace gaittrust
