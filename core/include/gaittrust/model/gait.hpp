#pragma once
// The gait model of the paper's eq. 1 with taper, temporal multipliers, robot geometry and camera
// mount, exactly as docs/conventions.md sections 1 and 2.
#include <Eigen/Core>
#include <gaittrust/model/robot_source.hpp>
#include <map>
#include <numbers>
#include <span>
#include <string>

namespace gaittrust {

enum class WaveKind { lateral, dorsal };

struct Wave {
  double offset_rad = 0.0;           // beta
  double amplitude_rad = 0.0;        // A at the wave's first joint (m = 0)
  double amplitude_slope_rad = 0.0;  // taper: A(m) = A + slope * m
  double spatial_freq_rad = 0.0;     // Omega, radians per module
  int temporal_multiplier = 1;       // k, a positive integer

  double spatial_freq_cycles() const { return spatial_freq_rad / (2.0 * std::numbers::pi); }
  bool operator==(const Wave&) const = default;
};

struct CameraMount {
  double pitch_deg = 0.0;  // M = Rot(z, yaw) * Rot(x, -pitch), in the head frame
  double yaw_deg = 0.0;
  Eigen::Matrix3d rotation() const;
  bool operator==(const CameraMount&) const = default;
};

struct Robot {
  int joints = 16;
  double module_length_m = 0.0639;
  WaveKind first_joint = WaveKind::lateral;  // which wave drives the even (x-axis) joints
  CameraMount camera_mount;
  // The built-in chain's physical module (robot urdf writes them; curves do not use them).
  double module_mass_kg = 0.15;
  double module_radius_m = 0.025;
  // Joint limits of the built-in chain; 0: none (URDF's own "none").
  double max_joint_speed_rad_s = 0.0;
  double max_joint_torque_nm = 0.0;
  RobotSource source;  // a URDF robot the gait names (robot.urdf); empty: this built-in chain
  bool operator==(const Robot&) const = default;
};

struct Gait {
  std::string name;
  std::string description;
  Robot robot;
  Wave lateral;
  Wave dorsal;
  double dorsal_phase_shift_rad = 0.0;                  // delta
  double temporal_freq_rad_s = 2.0 * std::numbers::pi;  // omega: one cycle per second
  // The user's own "x-..." keys, by key path ("x-note", "robot.x-serial"), as JSON text.
  std::map<std::string, std::string> user_keys;

  bool operator==(const Gait&) const = default;

  // Which wave drives joint j (0 = head joint), per robot.first_joint.
  WaveKind wave_of_joint(int j) const;
  // alpha_j at phase phi (radians).
  double joint_angle_rad(int j, double phase) const;
  // All N joint angles at phase phi; angles_rad.size() must equal robot.joints.
  void joint_angles_rad(double phase, std::span<double> angles_rad) const;
  // Cycles per second of the base temporal frequency.
  double cycles_per_s() const { return temporal_freq_rad_s / (2.0 * std::numbers::pi); }
};

// Checks every value's range (conventions.md, formats.md); throws InputError naming the key path.
// `source` names where the gait came from, for the message.
void validate(const Gait& gait, const std::string& source);

// Wrap any real phase into [0, 1).
double wrap_phase(double phase);

// Limits shared by the reader, the sweep and the GUI sliders.
inline constexpr int kMinJoints = 2;
inline constexpr int kMaxJoints = 256;
inline constexpr int kMaxTemporalMultiplier = 64;
inline constexpr double kMaxAbsAngleRad = 1000.0;  // offsets, amplitudes, frequencies, shift
inline constexpr double kMaxModuleLengthM = 100.0;
inline constexpr double kMaxModuleMassKg = 1000.0;
inline constexpr double kMaxJointTorqueNm = 1e6;
inline constexpr double kMaxAbsTemporalFreqRadS = 1e4;

}  // namespace gaittrust
