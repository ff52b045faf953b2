#include <cmath>
#include <gaittrust/physics/gait_drive.hpp>
#include <numbers>
#include <utility>

namespace gaittrust::physics {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

JointDrive gait_joint_drive(const Gait& gait, double omega_rad_s) {
  JointDrive d;
  d.command = [gait, omega_rad_s](double t, std::span<double> a) {
    gait.joint_angles_rad(omega_rad_s * t / kTwoPi, a);
  };
  d.cycles = [omega_rad_s](double t) { return std::abs(omega_rad_s) * t / kTwoPi; };
  return d;
}

JointDrive timing_joint_drive(const Gait& gait, std::shared_ptr<const TimingTable> table) {
  JointDrive d;
  d.command = [gait, table](double t, std::span<double> a) {
    gait.joint_angles_rad(table->phase_at(t), a);
  };
  d.cycles = [table](double t) { return std::floor(t / table->cycle_time_s) + table->phase_at(t); };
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

LocomotionSettings gait_locomotion_defaults(const Gait& gait, const RobotChain& chain,
                                            double duration_s, unsigned seed) {
  LocomotionSettings s;
  s.module_radius_m = gait.robot.module_radius_m;
  s.module_mass_kg = gait.robot.module_mass_kg;
  s.max_joint_speed_rad_s = default_max_joint_speed_rad_s(chain, gait.robot.max_joint_speed_rad_s);
  s.max_joint_torque_nm = default_max_joint_torque_nm(chain, gait.robot.max_joint_torque_nm);
  // The built-in chain has no inertials: its links are always solids of their capsules.
  s.inertia = chain.bodies.empty() ? InertiaSource::geometry : InertiaSource::urdf;
  s.vertical_joint = first_lateral_joint(gait);
  s.seed = seed;
  s.duration_s = duration_s;
  return s;
}

}  // namespace gaittrust::physics
