#include "cli/locomotion_options.hpp"

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/physics/servo_model.hpp>
#include <memory>
#include <numbers>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// servo.json's model drives every joint; a model per joint (servo fit --per-joint) each its own.
void apply_servo_models(const physics::ServoModels& models, const std::string& file,
                        const RobotChain& chain, physics::LocomotionSettings& s) {
  s.servo_delay_s = models.all.delay_s;
  s.servo_time_constant_s = models.all.time_constant_s;
  s.max_joint_speed_rad_s = models.all.max_speed_rad_s;
  if (models.joints.empty()) {
    return;
  }
  if (models.joints.size() != static_cast<std::size_t>(chain.joint_count())) {
    throw InputError(file, "joints",
                     "expected one model per joint of the robot (" +
                         std::to_string(chain.joint_count()) + "), got " +
                         std::to_string(models.joints.size()));
  }
  for (const physics::ServoModel& m : models.joints) {
    s.joint_servo_delay_s.push_back(m.delay_s);
    s.joint_servo_time_constant_s.push_back(m.time_constant_s);
    s.joint_max_speed_rad_s.push_back(m.max_speed_rad_s);
  }
}

}  // namespace

bool PhysicsOptions::any_given() const {
  for (const CLI::Option* option : all) {
    if (option->count()) {
      return true;
    }
  }
  return false;
}

void add_physics_options(CLI::App* cmd, PhysicsOptions& o) {
  physics::LocomotionSettings& s = o.settings;
  const auto add = [&](CLI::Option* option) {
    o.all.push_back(option);
    return option;
  };
  add(cmd->add_option("--ground", o.ground, "plane (default), slope:DEG or bumps:HEIGHT_M"));
  add(cmd->add_option("--friction", s.friction, "Floor friction coefficient (default 0.5)"));
  add(cmd->add_option("--friction-ratio", s.friction_ratio,
                      "Lateral / forward friction of a link (default 1: isotropic)"));
  add(cmd->add_option("--servo-kp", s.servo_kp_nm_rad,
                      "Servo position gain, N m/rad (default 20)"));
  add(cmd->add_option("--servo-kd", s.servo_kd_nm_s_rad, "Servo damping, N m s/rad (default 0.2)"));
  o.max_speed_option = add(cmd->add_option("--max-joint-speed", o.max_speed,
                                           "Joint speed limit, rad/s (default: the URDF's, else "
                                           "the gait's robot.max_joint_speed_rad_s if > 0, else "
                                           "10)"));
  o.max_torque_option = add(cmd->add_option("--max-joint-torque", o.max_torque,
                                            "Joint torque limit, N m (default: the URDF's, else "
                                            "the gait's robot.max_joint_torque_nm if > 0, else "
                                            "5)"));
  o.servo_option = add(cmd->add_option("--servo", o.servo,
                                       "A servo model (servo fit's servo.json): delay, lag and "
                                       "speed limit of the setpoints"));
  o.servo_option->excludes(o.max_speed_option);
  o.radius_option = add(cmd->add_option("--module-radius-m", s.module_radius_m,
                                        "Radius of every link's capsule (default: the gait's "
                                        "robot.module_radius_m, else 0.025)"));
  o.mass_option = add(
      cmd->add_option("--module-mass-kg", s.module_mass_kg,
                      "Mass of every link (default: the gait's robot.module_mass_kg, else 0.15)"));
  add(cmd->add_option("--inertia", o.inertia,
                      "urdf (default: a URDF's inertials, an implausible one replaced by its "
                      "solid) or geometry (every link's from its collision shapes and mass)"));
  add(cmd->add_option("--dt", s.dt_s, "Time step, s (default 0.002)"));
}

void apply_physics_options(PhysicsOptions& o, const RobotChain& chain, const Gait* gait,
                           long long seed) {
  physics::LocomotionSettings& s = o.settings;
  const physics::LocomotionSettings defaults = physics::gait_defaults(chain, gait);
  if (!o.radius_option->count()) {
    s.module_radius_m = defaults.module_radius_m;
  }
  if (!o.mass_option->count()) {
    s.module_mass_kg = defaults.module_mass_kg;
  }
  s.vertical_joint = defaults.vertical_joint;
  s.max_joint_speed_rad_s =
      o.max_speed_option->count() ? o.max_speed : defaults.max_joint_speed_rad_s;
  s.max_joint_torque_nm =
      o.max_torque_option->count() ? o.max_torque : defaults.max_joint_torque_nm;
  if (o.servo_option->count()) {
    apply_servo_models(physics::read_servo_models(o.servo), o.servo, chain, s);
  }
  check_int_option("--seed", seed, 0, 4294967295LL);
  s.seed = static_cast<unsigned>(seed);
  s.ground = physics::parse_ground(o.ground, "--ground");
  if (o.inertia != "urdf" && o.inertia != "geometry") {
    throw InputError("--inertia", "", "expected urdf or geometry, got '" + o.inertia + "'");
  }
  s.inertia = o.inertia == "urdf" ? defaults.inertia : physics::InertiaSource::geometry;
}

physics::GaitDrive gait_drive_option(const Gait& gait, std::optional<double> cycles_per_s,
                                     const std::string& gait_source) {
  double omega = gait.temporal_freq_rad_s;
  if (cycles_per_s) {
    check_number_option("--cycles-per-s", *cycles_per_s, 1e-3, 20.0);
    omega = (omega < 0.0 ? -kTwoPi : kTwoPi) * *cycles_per_s;
  }
  if (omega == 0.0) {
    throw InputError(gait_source, "temporal_freq_rad_s",
                     "a gait that moves (omega != 0), or --cycles-per-s");
  }
  return physics::gait_drive(gait, omega);
}

physics::GaitDrive timing_drive_option(const Gait& gait, const std::string& timing_file) {
  return physics::timing_drive(
      gait, std::make_shared<const TimingTable>(io::read_timing_file(timing_file)),
      "timing " + timing_file);
}

}  // namespace gaittrust::cli
