#include <Eigen/Geometry>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/gait.hpp>
#include <string>

namespace gaittrust {

Eigen::Matrix3d CameraMount::rotation() const {
  const double deg = std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(yaw_deg * deg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-pitch_deg * deg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

WaveKind Gait::wave_of_joint(int j) const {
  const bool even = (j % 2) == 0;
  if (robot.first_joint == WaveKind::lateral) {
    return even ? WaveKind::lateral : WaveKind::dorsal;
  }
  return even ? WaveKind::dorsal : WaveKind::lateral;
}

double Gait::joint_angle_rad(int j, double phase) const {
  const WaveKind kind = wave_of_joint(j);
  const Wave& w = kind == WaveKind::lateral ? lateral : dorsal;
  const double shift = kind == WaveKind::dorsal ? dorsal_phase_shift_rad : 0.0;
  const int m = j / 2;  // the joint's index within its own wave
  const int n = j + 1;  // module number in eq. 1
  const double amplitude = w.amplitude_rad + w.amplitude_slope_rad * m;
  return w.offset_rad +
         amplitude * std::sin(w.spatial_freq_rad * n +
                              2.0 * std::numbers::pi * w.temporal_multiplier * phase + shift);
}

void Gait::joint_angles_rad(double phase, std::span<double> angles_rad) const {
  for (int j = 0; j < static_cast<int>(angles_rad.size()); ++j) {
    angles_rad[j] = joint_angle_rad(j, phase);
  }
}

namespace {

void check_finite_range(double value, double max_abs, const std::string& source,
                        const std::string& key) {
  if (!std::isfinite(value) || std::fabs(value) > max_abs) {
    throw InputError(source, "key " + key,
                     "expected a finite number with magnitude at most " +
                         std::to_string(static_cast<long long>(max_abs)));
  }
}

void validate_wave(const Wave& w, const std::string& source, const std::string& prefix) {
  check_finite_range(w.offset_rad, kMaxAbsAngleRad, source, prefix + ".offset_rad");
  check_finite_range(w.amplitude_rad, kMaxAbsAngleRad, source, prefix + ".amplitude_rad");
  check_finite_range(w.amplitude_slope_rad, kMaxAbsAngleRad, source,
                     prefix + ".amplitude_slope_rad");
  check_finite_range(w.spatial_freq_rad, kMaxAbsAngleRad, source, prefix + ".spatial_freq_rad");
  if (w.temporal_multiplier < 1 || w.temporal_multiplier > kMaxTemporalMultiplier) {
    throw InputError(source, "key " + prefix + ".temporal_multiplier",
                     "expected an integer in 1.." + std::to_string(kMaxTemporalMultiplier));
  }
}

}  // namespace

void validate(const Gait& gait, const std::string& source) {
  const Robot& r = gait.robot;
  if (r.joints < kMinJoints || r.joints > kMaxJoints) {
    throw InputError(source, "key robot.joints",
                     "expected an integer in " + std::to_string(kMinJoints) + ".." +
                         std::to_string(kMaxJoints) + ", got " + std::to_string(r.joints));
  }
  if (!std::isfinite(r.module_length_m) || r.module_length_m <= 0.0 ||
      r.module_length_m > kMaxModuleLengthM) {
    throw InputError(source, "key robot.module_length_m",
                     "expected a length in metres, greater than 0 and at most 100");
  }
  for (const auto& [value, key] : {std::pair{r.camera_mount.pitch_deg, "pitch_deg"},
                                   std::pair{r.camera_mount.yaw_deg, "yaw_deg"}}) {
    if (!std::isfinite(value) || std::fabs(value) > 180.0) {
      throw InputError(source, std::string("key robot.camera_mount.") + key,
                       "expected an angle in degrees in [-180, 180]");
    }
  }
  validate_wave(gait.lateral, source, "lateral");
  validate_wave(gait.dorsal, source, "dorsal");
  check_finite_range(gait.dorsal_phase_shift_rad, kMaxAbsAngleRad, source,
                     "dorsal_phase_shift_rad");
  check_finite_range(gait.temporal_freq_rad_s, kMaxAbsTemporalFreqRadS, source,
                     "temporal_freq_rad_s");
}

}  // namespace gaittrust
