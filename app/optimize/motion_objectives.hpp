#pragma once
// The objectives of how a gait moves (docs/optimise.md): the fastest commanded joint speed (the
// gait's own timing, no physics) and, from one locomotion run on MuJoCo per gait (the physics
// library, run as `locomote` runs the gait file), distance per cycle, cost of transport and
// trusted frames per metre.
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "optimize/trust_objectives.hpp"

namespace gaittrust::optimize {

struct MotionSpec {
  double physics_cycles = 4.0;  // locomote's --cycles (and its default)
  double fps = kDefaultCameraFps;
  // Trusted frames on the timing designed for this blur (timing --blur-px B at the gait's own
  // rate), and the run along it; none: the gait's own uniform timing.
  std::optional<double> blur_limit_px;
  BlurCamera camera;
  unsigned seed = 0;  // locomote's --seed (the bumps'; the plane ignores it)
  // feasible-rate: timing's --max-joint-speed (infinity: the robot's limit, as timing takes it)
  // and --max-phase-accel.
  ServoLimits servo;
};

struct MotionScore {
  double distance_m_per_cycle = 0.0;
  double cost_of_transport = 0.0;     // infinity when the body did not move
  double trusted_frames_per_m = 0.0;  // 0 when the body did not move
  double joint_speed_rad_s = 0.0;
  double feasible_rate_cycles_per_s = 0.0;
  double trusted_s_per_cycle = 0.0;
  double cycle_s = 0.0;
  std::shared_ptr<const TimingTable> timing;  // the designed timing the run followed, or null
  std::vector<std::string> warnings;          // the run's (locomote prints them)
  double value(Objective id) const;
};

// The fastest commanded joint speed over a cycle at the gait's own rate (rad/s): the largest
// joint step over 4096 equal steps of phase, per step's time.
double commanded_peak_joint_speed_rad_s(const Gait& gait);

// feasible-rate: highest_servo_feasible_rate under `limits`, whose joint speed limit, when
// infinite, is the robot's (robot_joint_speed_limit_rad_s of `curve`, as timing's default).
// InputError when neither gives a joint speed limit (no limit, no highest rate).
double feasible_rate_cycles_per_s(const Gait& gait, const DeviationCurve& curve,
                                  ServoLimits limits);

// What the objectives in `wanted` need of `gait` on `robot` (null: the gait's built-in chain),
// after `trust` evaluated it (its curve has the angular speed when the spec has a blur limit).
// InputError from the run (unstable, or no physics in this build) passes up.
MotionScore score_motion(const Gait& gait, const MotionSpec& spec,
                         const std::shared_ptr<const RobotChain>& robot,
                         const TrustEvaluator& trust, const std::vector<Objective>& wanted);

// InputError naming the option of the first objective or constraint that needs physics when
// `has_physics` is false (physics::mujoco_version() is "none").
void check_physics_available(const std::vector<Objective>& objectives,
                             const std::vector<Constraint>& constraints, bool has_physics);
bool needs_physics(const std::vector<Objective>& measured);

}  // namespace gaittrust::optimize
