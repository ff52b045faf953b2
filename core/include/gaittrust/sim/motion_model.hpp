#pragma once
// The paper's pseudo motion model: the virtual chassis moves through the world along its own x
// axis (forward, slithering) or y axis (sideways, sidewinding), its axes fixed to the world's
// (chassis x = world +x, y = +y, z = +z). The camera pose in the world is
// T_world_chassis(t) * T_chassis_camera(phase(t)), the second from the gait's kinematics and
// camera mount (GaitPose::chassis_from_camera).
// Phase: from the gait's temporal frequency; an optional dwell factor slows it inside the trusted
// regions, or a timing table (gaittrust.timing/1) gives it, cycle after cycle.
// Advance: at a constant speed whatever the phase does (the paper's model), or a stride per cycle
// of phase progress (a real snake moves by its gait: slowing the phase slows the robot).
// Camera frame: the optical frame of TUM and OpenCV: z the optical axis, x right, y down (the
// head's camera frame, whose y is up, turned half a turn about z).
#include <Eigen/Geometry>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/timing/timing.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <optional>
#include <vector>

namespace gaittrust {

enum class MotionDirection { forward, sideways };

// constant: the chassis moves at speed_m_s whatever the phase does. stride: it moves stride_m
// per cycle of phase progress. physics: the camera's path is a physics run's (`simulate --motion
// physics`, docs/experiment.md), not this model's, which refuses it.
enum class MotionKind { constant, stride, physics };

// The presets run one cycle per second: a stride of 5 cm per cycle moves them at the constant
// model's default 5 cm/s at their own rate.
inline constexpr double kDefaultStride_m = 0.05;

struct MotionSettings {
  MotionDirection direction = MotionDirection::forward;
  MotionKind kind = MotionKind::constant;
  double speed_m_s = 0.05;             // constant motion
  double stride_m = kDefaultStride_m;  // stride motion: metres per cycle
  double clearance_m = 0.03;           // lowest module centre above the floor
  // The robot (a URDF's chain, conventions.md 18); null: the built-in chain. Its chassis points
  // stand for the module centres, its camera for the head's.
  std::shared_ptr<const RobotChain> robot;
  // With a table and a factor > 1, the phase advances `factor` times slower where G > 0.
  std::optional<TrustTable> dwell_table;
  double dwell_factor = 1.0;
  // The phase follows the table's knots in time, cycle after cycle, from phase 0 at t = 0; the
  // gait's temporal frequency is then not used. Not together with a dwell.
  std::optional<TimingTable> timing;
};

class MotionModel {
 public:
  // The chassis origin rides at a constant height: the lowest module centre over the whole cycle
  // is `clearance_m` above the floor z = 0 (a module's radius, for a snake lying on the floor), so
  // no module and no camera ever goes below it. Throws std::invalid_argument for a gait that
  // does not move (no timing table and omega = 0), a dwell together with a timing table, or
  // MotionKind::physics.
  MotionModel(Gait gait, const MotionSettings& settings);
  // Constant motion (the paper's model), as MotionSettings with kind constant.
  MotionModel(Gait gait, MotionDirection direction, double speed_m_s, double clearance_m,
              std::optional<TrustTable> dwell_table = std::nullopt, double dwell_factor = 1.0);
  double chassis_height_m() const { return height_m_; }

  const Gait& gait() const { return gait_; }
  // Gait phase in [0, 1) at time t >= 0 (phase 0 at t = 0).
  double phase_at(double t_s) const;
  // Cycles of phase progress from t = 0 to t (>= 0, continuous, increasing): the whole cycles
  // completed plus the phase reached in the current one, counted forward whatever the sign of the
  // gait's temporal frequency.
  double cycles_at(double t_s) const;
  Eigen::Isometry3d world_from_chassis(double t_s) const;
  Eigen::Isometry3d world_from_camera(double t_s) const;

 private:
  GaitPose pose_at(double phase) const;

  Gait gait_;
  MotionSettings settings_;
  double height_m_ = 0.0;
  double nominal_cycle_s_ = 1.0;
  std::optional<DwellWarp> dwell_;  // with a dwell: the time warp of timing.hpp
};

}  // namespace gaittrust
