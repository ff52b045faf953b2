#include <cmath>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/physics/locomotion_files.hpp>
#include <gaittrust/text/number_format.hpp>
#include <nlohmann/json.hpp>

namespace gaittrust::physics {

namespace {

// JSON has no infinity: a limit that is none, or a cost with no distance, is null.
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

std::string tum(const std::vector<double>& time_s, const std::vector<Eigen::Isometry3d>& poses) {
  Trajectory trajectory;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    trajectory.poses.push_back(stamped_pose(time_s[i], poses[i]));
  }
  return io::format_tum(trajectory);
}

std::string joint_csv(const LocomotionRun& run, const RobotChain& chain,
                      const std::vector<double>& angles) {
  std::string out = "time_s";
  for (const ChainJoint& j : chain.joints) {
    out += ',';
    out += j.name;
  }
  out += "\n";
  const std::size_t n = static_cast<std::size_t>(run.joints);
  for (std::size_t i = 0; i < run.time_s.size(); ++i) {
    out += io::format_number(run.time_s[i]);
    for (std::size_t j = 0; j < n; ++j) {
      out += ',';
      out += io::format_number(angles[i * n + j]);
    }
    out += "\n";
  }
  return out;
}

std::string phase_csv(const LocomotionRun& run) {
  std::string out = "timestamp_s,phase\n";
  for (std::size_t i = 0; i < run.time_s.size(); ++i) {
    const double phase = run.phase[i];
    out += io::format_number(run.time_s[i]);
    out += ',';
    out += io::format_number(phase < 1.0 ? phase : 0.0);
    out += '\n';
  }
  return out;
}

nlohmann::json settings_json(const LocomotionSettings& s) {
  nlohmann::json j = {{"dt_s", s.dt_s},
                      {"ground", ground_text(s.ground)},
                      {"friction", s.friction},
                      {"friction_ratio", s.friction_ratio},
                      {"servo_kp_nm_rad", s.servo_kp_nm_rad},
                      {"servo_kd_nm_s_rad", s.servo_kd_nm_s_rad},
                      {"max_joint_speed_rad_s", finite_or_null(s.max_joint_speed_rad_s)},
                      {"max_joint_torque_nm", finite_or_null(s.max_joint_torque_nm)},
                      {"servo_delay_s", s.servo_delay_s},
                      {"servo_time_constant_s", s.servo_time_constant_s},
                      {"module_radius_m", s.module_radius_m},
                      {"module_mass_kg", s.module_mass_kg},
                      {"inertia", s.inertia == InertiaSource::urdf ? "urdf" : "geometry"},
                      {"seed", s.seed}};
  // A model per joint (servo fit --per-joint): each joint's delay, lag and speed limit.
  for (std::size_t k = 0; k < s.joint_servo_delay_s.size(); ++k) {
    j["joint_servos"].push_back({{"delay_s", s.joint_servo_delay_s[k]},
                                 {"time_constant_s", s.joint_servo_time_constant_s[k]},
                                 {"max_speed_rad_s", finite_or_null(s.joint_max_speed_rad_s[k])}});
  }
  return j;
}

}  // namespace

std::string locomotion_report_json(const LocomotionRun& run, const LocomotionSettings& settings,
                                   const RunDescription& d) {
  const LocomotionMetrics& m = run.metrics;
  nlohmann::json joints = nlohmann::json::array();
  for (const JointTracking& j : m.joints) {
    joints.push_back(
        {{"rms_rad", j.rms_rad}, {"max_rad", j.max_rad}, {"amplitude_ratio", j.amplitude_ratio}});
  }
  nlohmann::json report = {
      {"format", "gaittrust.locomotion/1"},
      {"mujoco_version", mujoco_version()},
      {"robot", d.robot},
      {"gait", d.gait},
      {"drive", d.drive},
      {"joints", run.joints},
      {"cycles_per_s", d.cycles_per_s},
      {"duration_s", d.duration_s},
      {"settings", settings_json(settings)},
      {"window",
       {{"begin_s", m.window_begin_s}, {"end_s", m.window_end_s}, {"cycles", m.window_cycles}}},
      {"distance_m_per_cycle", m.distance_m_per_cycle},
      {"speed_m_s", m.speed_m_s},
      {"direction_deg", m.direction_deg},
      {"heading_change_deg_per_cycle", m.heading_change_deg_per_cycle},
      {"slip", m.slip},
      {"joint_tracking_rms_rad", m.joint_tracking_rms_rad},
      {"amplitude_ratio", m.amplitude_ratio},
      {"joint_tracking", joints},
      {"peak_joint_speed_rad_s", m.peak_joint_speed_rad_s},
      {"commanded_peak_joint_speed_rad_s", m.commanded_peak_joint_speed_rad_s},
      {"max_joint_speed_rad_s", finite_or_null(settings.max_joint_speed_rad_s)},
      {"saturation_share", m.saturation_share},
      {"speed_limited_share", m.speed_limited_share},
      {"torque_limited_share", m.torque_limited_share},
      {"mechanical_work_j", m.mechanical_work_j},
      {"total_mass_kg", m.total_mass_kg},
      {"cost_of_transport", finite_or_null(m.cost_of_transport)},
      {"realtime_factor", run.realtime_factor()},
      {"warnings", run.warnings}};
  return report.dump(2) + "\n";
}

std::map<std::string, std::string> locomotion_files(const LocomotionRun& run,
                                                    const RobotChain& chain,
                                                    const LocomotionSettings& settings,
                                                    const RunDescription& description) {
  return {{"chassis.tum", tum(run.time_s, run.chassis)},
          {"head.tum", tum(run.time_s, run.camera)},
          {"joints.csv", joint_csv(run, chain, run.measured_rad)},
          {"commands.csv", joint_csv(run, chain, run.commanded_rad)},
          {"phase.csv", phase_csv(run)},
          {"report.json", locomotion_report_json(run, settings, description)}};
}

}  // namespace gaittrust::physics
