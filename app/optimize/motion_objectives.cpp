#include "optimize/motion_objectives.hpp"

#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/physics/gait_drive.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <limits>
#include <numbers>

namespace gaittrust::optimize {

double MotionScore::value(Objective id) const {
  switch (id) {
    case Objective::speed:
      return distance_m_per_cycle;
    case Objective::cost_of_transport:
      return cost_of_transport;
    case Objective::trusted_frames_per_m:
      return trusted_frames_per_m;
    case Objective::joint_speed:
      return joint_speed_rad_s;
    case Objective::feasible_rate:
      return feasible_rate_cycles_per_s;
    default:
      break;  // a trust objective
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double commanded_peak_joint_speed_rad_s(const Gait& gait) {
  constexpr int kSteps = 4096;
  const auto n = static_cast<std::size_t>(gait.robot.joints);
  std::vector<double> a(n), b(n);
  gait.joint_angles_rad(0.0, a);
  double widest = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    gait.joint_angles_rad(static_cast<double>(i) / kSteps, b);
    for (std::size_t j = 0; j < n; ++j) {
      widest = std::max(widest, std::abs(b[j] - a[j]));
    }
    std::swap(a, b);
  }
  return widest * kSteps * std::abs(gait.cycles_per_s());
}

double feasible_rate_cycles_per_s(const Gait& gait, const DeviationCurve& curve,
                                  ServoLimits limits) {
  if (std::isinf(limits.max_joint_speed_rad_s)) {
    limits.max_joint_speed_rad_s = robot_joint_speed_limit_rad_s(curve);
  }
  if (std::isinf(limits.max_joint_speed_rad_s)) {
    throw InputError("--objectives", "feasible-rate",
                     "a joint speed limit: --max-joint-speed W, or a robot with one "
                     "(robot.max_joint_speed_rad_s, URDF velocity limits)");
  }
  return highest_servo_feasible_rate(gait, limits);
}

namespace {

bool wants(const std::vector<Objective>& wanted, Objective id) {
  return std::find(wanted.begin(), wanted.end(), id) != wanted.end();
}

// The trusted time per cycle, and with a blur limit the timing designed for it at the gait's own
// rate (none when nothing is trusted: the designer has nothing to slow).
void trusted_time(const Gait& gait, const MotionSpec& spec, const TrustEvaluator& trust,
                  MotionScore& m) {
  const double rate = std::abs(gait.cycles_per_s());
  m.cycle_s = 1.0 / rate;
  m.trusted_s_per_cycle = trust.table().trusted_fraction() * m.cycle_s;
  if (!spec.blur_limit_px || m.trusted_s_per_cycle == 0.0) {
    return;
  }
  const TimingDesigner designer(
      trust.curve(), trust.table(),
      blur_limit_deg_s(*spec.blur_limit_px, spec.camera.exposure_s, spec.camera.focal_px));
  auto table = std::make_shared<TimingTable>(designer.design(rate, gait.name, "head_camera"));
  validate(*table, "timing");
  m.trusted_s_per_cycle = designer.trusted_time_s(rate);
  m.cycle_s = table->cycle_time_s;
  m.timing = std::move(table);
}

}  // namespace

MotionScore score_motion(const Gait& gait, const MotionSpec& spec,
                         const std::shared_ptr<const RobotChain>& robot,
                         const TrustEvaluator& trust, const std::vector<Objective>& wanted) {
  MotionScore m;
  if (wants(wanted, Objective::joint_speed)) {
    m.joint_speed_rad_s = commanded_peak_joint_speed_rad_s(gait);
  }
  if (wants(wanted, Objective::feasible_rate)) {
    m.feasible_rate_cycles_per_s = feasible_rate_cycles_per_s(gait, trust.curve(), spec.servo);
  }
  if (!needs_physics(wanted)) {
    return m;
  }
  if (gait.temporal_freq_rad_s == 0.0) {
    throw InputError("optimize", "temporal_freq_rad_s", "a gait that moves (omega != 0)");
  }
  trusted_time(gait, spec, trust, m);
  const RobotChain chain = robot ? *robot : builtin_chain(gait.robot);
  physics::LocomotionSettings settings = physics::gait_defaults(chain, &gait);
  settings.seed = spec.seed;
  settings.duration_s = spec.physics_cycles * m.cycle_s;
  const physics::GaitDrive drive = m.timing ? physics::timing_drive(gait, m.timing, "timing")
                                            : physics::gait_drive(gait, gait.temporal_freq_rad_s);
  const physics::LocomotionRun run =
      physics::run_locomotion(chain, drive.joints, settings, gait.robot.camera_mount.rotation());
  m.distance_m_per_cycle = run.metrics.distance_m_per_cycle;
  m.cost_of_transport = run.metrics.cost_of_transport;
  m.warnings = run.warnings;
  m.trusted_frames_per_m = m.distance_m_per_cycle > 0.0
                               ? m.trusted_s_per_cycle * spec.fps / m.distance_m_per_cycle
                               : 0.0;
  return m;
}

bool needs_physics(const std::vector<Objective>& measured) {
  return std::any_of(measured.begin(), measured.end(),
                     [](Objective id) { return objective_def(id).needs_physics; });
}

void check_physics_available(const std::vector<Objective>& objectives,
                             const std::vector<Constraint>& constraints, bool has_physics) {
  if (has_physics) {
    return;
  }
  const std::string why =
      " needs the physics library (MuJoCo), and this build has none "
      "(GAITTRUST_BUILD_PHYSICS off or libmujoco-dev not found)";
  for (Objective id : objectives) {
    if (objective_def(id).needs_physics) {
      throw InputError("--objectives", "",
                       "expected objectives this build can measure: " +
                           std::string(objective_def(id).name) + why);
    }
  }
  for (const auto& c : constraints) {
    if (objective_def(c.objective).needs_physics) {
      throw InputError("--constraint", "",
                       "expected constraints this build can measure: " +
                           std::string(objective_def(c.objective).name) + why);
    }
  }
}

}  // namespace gaittrust::optimize
