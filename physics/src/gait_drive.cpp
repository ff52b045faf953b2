#include <cmath>
#include <gaittrust/physics/gait_drive.hpp>
#include <numbers>
#include <utility>

namespace gaittrust::physics {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

GaitDrive gait_drive(const Gait& gait, double omega_rad_s) {
  GaitDrive d;
  d.cycle_s = kTwoPi / std::abs(omega_rad_s);
  d.name = "gait";
  d.joints.command = [gait, omega_rad_s](double t, std::span<double> a) {
    gait.joint_angles_rad(omega_rad_s * t / kTwoPi, a);
  };
  d.joints.cycles = [omega_rad_s](double t) { return std::abs(omega_rad_s) * t / kTwoPi; };
  d.phase = [omega_rad_s](double t) { return wrap_phase(omega_rad_s * t / kTwoPi); };
  d.joints.phase = d.phase;
  return d;
}

GaitDrive timing_drive(const Gait& gait, std::shared_ptr<const TimingTable> table,
                       std::string name) {
  GaitDrive d;
  d.cycle_s = table->cycle_time_s;
  d.name = std::move(name);
  d.joints.command = [gait, table](double t, std::span<double> a) {
    gait.joint_angles_rad(table->phase_at(t), a);
  };
  d.joints.cycles = [table](double t) {
    return std::floor(t / table->cycle_time_s) + table->phase_at(t);
  };
  d.phase = [table](double t) { return table->phase_at(t); };
  d.joints.phase = d.phase;
  return d;
}

int first_lateral_joint(const Gait& gait) {
  for (int j = 0; j < gait.robot.joints; ++j) {
    if (gait.wave_of_joint(j) == WaveKind::lateral) {
      return j;
    }
  }
  return 0;
}

LocomotionSettings gait_defaults(const RobotChain& chain, const Gait* gait) {
  LocomotionSettings s;
  if (gait) {
    s.module_radius_m = gait->robot.module_radius_m;
    s.module_mass_kg = gait->robot.module_mass_kg;
    s.vertical_joint = first_lateral_joint(*gait);
  }
  s.max_joint_speed_rad_s =
      default_max_joint_speed_rad_s(chain, gait ? gait->robot.max_joint_speed_rad_s : 0.0);
  s.max_joint_torque_nm =
      default_max_joint_torque_nm(chain, gait ? gait->robot.max_joint_torque_nm : 0.0);
  // The built-in chain has no inertials: its links are always solids of their capsules.
  s.inertia = chain.bodies.empty() ? InertiaSource::geometry : InertiaSource::urdf;
  return s;
}

}  // namespace gaittrust::physics
