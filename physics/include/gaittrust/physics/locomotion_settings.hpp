#pragma once
// The physical model's parameters (docs/physics.md): body, floor, servos, time step. Plain values:
// the command line fills them, the body model and the simulation read them.
#include <gaittrust/model/robot_chain.hpp>
#include <limits>
#include <string>
#include <vector>

namespace gaittrust::physics {

enum class GroundKind { plane, slope, bumps };

struct Ground {
  GroundKind kind = GroundKind::plane;
  double slope_deg = 0.0;      // slope: the floor rises along world +x by this angle
  double bump_height_m = 0.0;  // bumps: half-buried spheres this high, scattered by the seed
};

// "plane", "slope:DEG" (|DEG| < 60) or "bumps:HEIGHT_M" (0 < H <= 0.2); InputError naming
// `option` otherwise.
Ground parse_ground(const std::string& text, const std::string& option);
std::string ground_text(const Ground& ground);

// Where the masses and inertias come from: the URDF's <inertial> elements or the collision shapes
// with the module mass (the built-in chain has only the latter).
enum class InertiaSource { urdf, geometry };

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

struct LocomotionSettings {
  double module_radius_m = 0.025;  // capsule radius of every module
  double module_mass_kg = 0.15;    // mass of every module
  InertiaSource inertia = InertiaSource::geometry;
  double friction = 0.5;        // Coulomb coefficient along a module (and every way when isotropic)
  double friction_ratio = 1.0;  // lateral / along the module (>1: slides forward more easily)
  Ground ground;
  double servo_kp_nm_rad = 20.0;            // position gain
  double servo_kd_nm_s_rad = 0.2;           // damping (the joint's, integrated implicitly)
  double max_joint_speed_rad_s = kNoLimit;  // the setpoint's rate limit
  // A servo model (servo_model.hpp, `--servo`): the setpoint follows the command this late and
  // with this first-order lag (0: at once).
  double servo_delay_s = 0.0;
  double servo_time_constant_s = 0.0;
  // A model per joint (`servo fit --per-joint`): empty, or one value per joint each, in place of
  // the three above for that joint.
  std::vector<double> joint_servo_delay_s, joint_servo_time_constant_s, joint_max_speed_rad_s;
  double max_joint_torque_nm = kNoLimit;  // the actuator's force range
  double dt_s = 0.002;
  unsigned seed = 0;
  double duration_s = 5.0;
  double sample_period_s = 0.01;  // the outputs' rows (100 Hz)
  // The joint whose axis starts vertical (the first lateral one), so lateral waves bend in the
  // floor's plane.
  int vertical_joint = 0;
};

// The stated defaults of the built-in chain, replaced by the robot's own limits when it has them.
inline constexpr double kDefaultMaxJointTorqueNm = 5.0;
inline constexpr double kDefaultMaxJointSpeedRadS = 10.0;
// The speed and torque limits for `chain`: its URDF limits where finite, else the gait's
// `robot.max_joint_speed_rad_s` / `robot.max_joint_torque_nm` when > 0 (`gait_limit`; 0: the gait
// states none), else the defaults.
double default_max_joint_speed_rad_s(const RobotChain& chain, double gait_limit_rad_s = 0.0);
double default_max_joint_torque_nm(const RobotChain& chain, double gait_limit_nm = 0.0);

// InputError naming the option of the first value out of its range (docs/physics.md).
void validate(const LocomotionSettings& settings);

}  // namespace gaittrust::physics
