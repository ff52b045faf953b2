#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/physics/locomotion_settings.hpp>
#include <gaittrust/text/number_format.hpp>

namespace gaittrust::physics {

namespace {

double number_after(const std::string& text, std::size_t colon, const std::string& option) {
  const std::string value = text.substr(colon + 1);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (value.empty() || used != value.size() || !std::isfinite(v)) {
    throw InputError(option, "", "expected a number after ':', got '" + text + "'");
  }
  return v;
}

void check_range(const std::string& option, double v, double lo, double hi, bool open_lo) {
  if (!std::isfinite(v) || v > hi || v < lo || (open_lo && v == lo)) {
    throw InputError(option, "",
                     std::string("expected a number in ") + (open_lo ? "(" : "[") +
                         io::format_number(lo) + ", " + io::format_number(hi) + "], got " +
                         io::format_number(v));
  }
}

// A limit: infinity means none; else > 0 and at most hi.
void check_limit(const std::string& option, double v, double hi) {
  if (!(v == kNoLimit)) {
    check_range(option, v, 0.0, hi, true);
  }
}

}  // namespace

Ground parse_ground(const std::string& text, const std::string& option) {
  Ground g;
  if (text == "plane") {
    return g;
  }
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon != std::string::npos && kind == "slope") {
    g.kind = GroundKind::slope;
    g.slope_deg = number_after(text, colon, option);
    if (std::abs(g.slope_deg) >= 60.0) {
      throw InputError(option, "", "expected a slope in (-60, 60) deg, got '" + text + "'");
    }
    return g;
  }
  if (colon != std::string::npos && kind == "bumps") {
    g.kind = GroundKind::bumps;
    g.bump_height_m = number_after(text, colon, option);
    check_range(option, g.bump_height_m, 0.0, 0.05, true);
    return g;
  }
  throw InputError(option, "", "expected plane, slope:DEG or bumps:HEIGHT_M, got '" + text + "'");
}

std::string ground_text(const Ground& ground) {
  switch (ground.kind) {
    case GroundKind::slope:
      return "slope:" + io::format_number(ground.slope_deg);
    case GroundKind::bumps:
      return "bumps:" + io::format_number(ground.bump_height_m);
    case GroundKind::plane:
      break;
  }
  return "plane";
}

double default_max_joint_speed_rad_s(const RobotChain& chain, double gait_limit_rad_s) {
  const double v = chain.max_joint_speed_rad_s();
  if (std::isfinite(v)) {
    return v;
  }
  return gait_limit_rad_s > 0.0 ? gait_limit_rad_s : kDefaultMaxJointSpeedRadS;
}

double default_max_joint_torque_nm(const RobotChain& chain, double gait_limit_nm) {
  const double v = chain.max_joint_torque_nm();
  if (std::isfinite(v)) {
    return v;
  }
  return gait_limit_nm > 0.0 ? gait_limit_nm : kDefaultMaxJointTorqueNm;
}

void validate(const LocomotionSettings& s) {
  check_range("--module-radius-m", s.module_radius_m, 0.0, 0.5, true);
  check_range("--module-mass-kg", s.module_mass_kg, 0.0, 100.0, true);
  check_range("--friction", s.friction, 0.0, 10.0, true);
  check_range("--friction-ratio", s.friction_ratio, 0.01, 100.0, false);
  check_range("--servo-kp", s.servo_kp_nm_rad, 0.0, 1e6, true);
  check_range("--servo-kd", s.servo_kd_nm_s_rad, 0.0, 1e4, false);
  check_limit("--max-joint-speed", s.max_joint_speed_rad_s, 1e4);
  check_limit("--max-joint-torque", s.max_joint_torque_nm, 1e6);
  check_range("--dt", s.dt_s, 1e-5, 0.05, false);
  check_range("--servo", s.servo_delay_s, 0.0, 10.0, false);
  check_range("--servo", s.servo_time_constant_s, 0.0, 100.0, false);
  if (s.joint_servo_time_constant_s.size() != s.joint_servo_delay_s.size() ||
      s.joint_max_speed_rad_s.size() != s.joint_servo_delay_s.size()) {
    throw InputError("--servo", "joints", "expected one delay, lag and limit per joint");
  }
  for (std::size_t j = 0; j < s.joint_servo_delay_s.size(); ++j) {
    check_range("--servo", s.joint_servo_delay_s[j], 0.0, 10.0, false);
    check_range("--servo", s.joint_servo_time_constant_s[j], 0.0, 100.0, false);
    check_limit("--servo", s.joint_max_speed_rad_s[j], 1e4);
  }
  // At most 10^7 steps: about 3 minutes of one core for a 16-module snake.
  check_range("--duration", s.duration_s, 0.0, std::min(3600.0, 1e7 * s.dt_s), true);
}

}  // namespace gaittrust::physics
