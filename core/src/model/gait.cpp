#include <Eigen/Geometry>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <string>

namespace gaittrust {

double wrap_phase(double phase) {
  double f = phase - std::floor(phase);
  if (f >= 1.0) {
    f = 0.0;  // -1e-17 - floor(-1e-17) rounds to 1
  }
  return f;
}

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

void validate(const Gait& gait, const std::string& source) {
  // The ranges are the parameter registry's, checked in gait-file order; a second unit of one
  // field (cycles of radians) is checked under the field's own key.
  for (const ParameterDef& p : gait_parameters()) {
    if (!p.same_field_as.empty()) {
      continue;
    }
    const double v = p.get(gait);
    if (!p.in_valid_range(v)) {
      throw InputError(source, "key " + std::string(p.key),
                       p.expected() + ", got " + io::format_number(v));
    }
  }
}

}  // namespace gaittrust
