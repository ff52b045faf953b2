// The registry's own part: the gait rows, the lookups over all three tables and the checks. The
// rule rows are trust/rule_parameters.cpp's, the timing rows timing/timing_parameters.cpp's.
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <numbers>
#include <type_traits>

#include "model/parameter_rows.hpp"

namespace gaittrust {

namespace {

using detail::cycles_def;
using detail::exclusive_min;
constexpr auto gait_def = &detail::make_def<Gait>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Accessors as function templates over member pointers: each instantiation is a plain function,
// so the table holds function pointers and no captures.
template <auto Member>
double gait_field(const Gait& g) {
  return static_cast<double>(g.*Member);
}
template <auto Member>
void set_gait_field(Gait& g, double v) {
  using T = std::remove_reference_t<decltype(g.*Member)>;
  g.*Member = static_cast<T>(v);
}
template <auto Outer, auto Inner>
double nested_field(const Gait& g) {
  return static_cast<double>((g.*Outer).*Inner);
}
template <auto Outer, auto Inner>
void set_nested_field(Gait& g, double v) {
  using T = std::remove_reference_t<decltype((g.*Outer).*Inner)>;
  (g.*Outer).*Inner = static_cast<T>(v);
}
template <auto Wave>
double wave_cycles(const Gait& g) {
  return (g.*Wave).spatial_freq_cycles();
}
template <auto Wave>
void set_wave_cycles(Gait& g, double v) {
  (g.*Wave).spatial_freq_rad = kTwoPi * v;
}
double camera_pitch(const Gait& g) {
  return g.robot.camera_mount.pitch_deg;
}
void set_camera_pitch(Gait& g, double v) {
  g.robot.camera_mount.pitch_deg = v;
}
double camera_yaw(const Gait& g) {
  return g.robot.camera_mount.yaw_deg;
}
void set_camera_yaw(Gait& g, double v) {
  g.robot.camera_mount.yaw_deg = v;
}

constexpr double kA = kMaxAbsAngleRad;

// One wave's rows; NAME is the wave's key ("lateral"), W its member of Gait.
#define GT_WAVE_ROWS(NAME, W, TITLE)                                                               \
  gait_def(NAME ".offset_rad", "offset (rad)", "rad", TITLE " wave: offset beta of every joint",   \
           false, -kA, kA, -1.0, 1.0, "%.4f", nested_field<W, &Wave::offset_rad>,                  \
           set_nested_field<W, &Wave::offset_rad>),                                                \
      gait_def(NAME ".amplitude_rad", "amplitude (rad)", "rad",                                    \
               TITLE " wave: amplitude A at the wave's first joint", false, -kA, kA, 0.0, 1.6,     \
               "%.4f", nested_field<W, &Wave::amplitude_rad>,                                      \
               set_nested_field<W, &Wave::amplitude_rad>),                                         \
      gait_def(NAME ".amplitude_slope_rad", "slope (rad/joint)", "rad",                            \
               TITLE " wave: taper, amplitude change per joint of the wave", false, -kA, kA, -0.2, \
               0.2, "%.4f", nested_field<W, &Wave::amplitude_slope_rad>,                           \
               set_nested_field<W, &Wave::amplitude_slope_rad>),                                   \
      gait_def(NAME ".spatial_freq_rad", "spatial (rad/module)", "rad",                            \
               TITLE " wave: spatial frequency Omega, radians per module", false, -kA, kA, 0.0,    \
               std::numbers::pi, "%.5f", nested_field<W, &Wave::spatial_freq_rad>,                 \
               set_nested_field<W, &Wave::spatial_freq_rad>),                                      \
      cycles_def(                                                                                  \
          gait_def(NAME ".spatial_freq_cycles", "spatial (cycles/module)", "",                     \
                   TITLE " wave: spatial frequency in cycles per module", false, -kA / kTwoPi,     \
                   kA / kTwoPi, 0.0, 0.5, "%.5f", wave_cycles<W>, set_wave_cycles<W>),             \
          NAME ".spatial_freq_rad"),                                                               \
      gait_def(NAME ".temporal_multiplier", "temporal multiplier", "",                             \
               TITLE " wave: whole cycles per gait cycle (k)", true, 1, kMaxTemporalMultiplier, 1, \
               8, "%.0f", nested_field<W, &Wave::temporal_multiplier>,                             \
               set_nested_field<W, &Wave::temporal_multiplier>)

std::vector<ParameterDef> build_gait_parameters() {
  return {
      gait_def("robot.joints", "joints", "", "Number of joints N (modules N + 1)", true, kMinJoints,
               kMaxJoints, kMinJoints, 64, "%.0f", nested_field<&Gait::robot, &Robot::joints>,
               set_nested_field<&Gait::robot, &Robot::joints>),
      exclusive_min(gait_def("robot.module_length_m", "module length (m)", "m",
                             "Length of one module, joint to joint", false, 0.0, kMaxModuleLengthM,
                             0.01, 0.5, "%.4f", nested_field<&Gait::robot, &Robot::module_length_m>,
                             set_nested_field<&Gait::robot, &Robot::module_length_m>)),
      exclusive_min(gait_def("robot.module_mass_kg", "module mass (kg)", "kg",
                             "Mass of one module (robot urdf's inertias)", false, 0.0,
                             kMaxModuleMassKg, 0.01, 2.0, "%.3f",
                             nested_field<&Gait::robot, &Robot::module_mass_kg>,
                             set_nested_field<&Gait::robot, &Robot::module_mass_kg>)),
      exclusive_min(gait_def("robot.module_radius_m", "module radius (m)", "m",
                             "Radius of one module (robot urdf's collision cylinders)", false, 0.0,
                             kMaxModuleLengthM, 0.005, 0.1, "%.4f",
                             nested_field<&Gait::robot, &Robot::module_radius_m>,
                             set_nested_field<&Gait::robot, &Robot::module_radius_m>)),
      gait_def("robot.max_joint_speed_rad_s", "max joint speed (rad/s)", "rad/s",
               "Joint speed limit (robot urdf's <limit velocity>); 0: none", false, 0.0,
               kMaxAbsTemporalFreqRadS, 0.0, 20.0, "%.2f",
               nested_field<&Gait::robot, &Robot::max_joint_speed_rad_s>,
               set_nested_field<&Gait::robot, &Robot::max_joint_speed_rad_s>),
      gait_def("robot.max_joint_torque_nm", "max joint torque (N m)", "N m",
               "Joint torque limit (robot urdf's <limit effort>); 0: none", false, 0.0,
               kMaxJointTorqueNm, 0.0, 20.0, "%.2f",
               nested_field<&Gait::robot, &Robot::max_joint_torque_nm>,
               set_nested_field<&Gait::robot, &Robot::max_joint_torque_nm>),
      gait_def("robot.camera_mount.pitch_deg", "camera pitch (deg)", "deg",
               "Head camera pitch in the head frame: M = Rot(z, yaw) Rot(x, -pitch)", false, -180.0,
               180.0, -90.0, 90.0, "%.1f", camera_pitch, set_camera_pitch),
      gait_def("robot.camera_mount.yaw_deg", "camera yaw (deg)", "deg",
               "Head camera yaw in the head frame: M = Rot(z, yaw) Rot(x, -pitch)", false, -180.0,
               180.0, -90.0, 90.0, "%.1f", camera_yaw, set_camera_yaw),
      GT_WAVE_ROWS("lateral", &Gait::lateral, "Lateral"),
      GT_WAVE_ROWS("dorsal", &Gait::dorsal, "Dorsal"),
      gait_def("dorsal_phase_shift_rad", "phase shift (rad)", "rad",
               "Phase shift delta of the dorsal wave against the lateral one", false, -kA, kA,
               -std::numbers::pi, std::numbers::pi, "%.4f",
               gait_field<&Gait::dorsal_phase_shift_rad>,
               set_gait_field<&Gait::dorsal_phase_shift_rad>),
      gait_def("temporal_freq_rad_s", "temporal freq (rad/s)", "rad/s",
               "Base temporal frequency omega (2 pi: one gait cycle per second)", false,
               -kMaxAbsTemporalFreqRadS, kMaxAbsTemporalFreqRadS, 0.0, 20.0, "%.4f",
               gait_field<&Gait::temporal_freq_rad_s>, set_gait_field<&Gait::temporal_freq_rad_s>),
  };
}
#undef GT_WAVE_ROWS

std::string range_text(const ParameterDef& d) {
  if (d.is_integer) {
    return std::to_string(static_cast<long long>(d.valid_min)) + ".." +
           std::to_string(static_cast<long long>(d.valid_max));
  }
  return std::string(d.valid_min_exclusive ? "(" : "[") + io::format_number(d.valid_min) + ", " +
         io::format_number(d.valid_max) + "]";
}

}  // namespace

std::string_view ParameterDef::group() const {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view() : key.substr(0, dot);
}

std::string_view ParameterDef::field() const {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

bool ParameterDef::in_valid_range(double value) const {
  if (!std::isfinite(value)) {
    return false;
  }
  const bool above_min = valid_min_exclusive ? value > valid_min : value >= valid_min;
  return above_min && value <= valid_max;
}

std::string ParameterDef::expected() const {
  if (is_integer) {
    return "expected an integer in " + range_text(*this);
  }
  std::string text = "expected a number in " + range_text(*this);
  if (!unit.empty()) {
    text += ' ';  // appended, not " " + std::string: GCC 12 warns falsely (-Wrestrict) on that
    text += unit;
  }
  return text;
}

const std::vector<ParameterDef>& gait_parameters() {
  static const std::vector<ParameterDef> table = build_gait_parameters();
  return table;
}

const ParameterDef* find_parameter(std::string_view key) {
  for (const auto* table : {&gait_parameters(), &rule_parameters(), &timing_parameters()}) {
    for (const auto& d : *table) {
      if (d.key == key) {
        return &d;
      }
    }
  }
  return nullptr;
}

const ParameterDef& gait_parameter(std::string_view key, const std::string& source) {
  for (const auto& d : gait_parameters()) {
    if (d.key == key) {
      return d;
    }
  }
  throw InputError(source, "key " + std::string(key),
                   "expected a numeric gait key: one of " + parameter_key_list(gait_parameters()));
}

std::string parameter_key_list(const std::vector<ParameterDef>& table) {
  std::string all;
  for (const auto& d : table) {
    all += (all.empty() ? "" : ", ") + std::string(d.key);
  }
  return all;
}

void check_parameter_type(const ParameterDef& def, double value, const std::string& source) {
  const std::string where = "key " + std::string(def.key);
  if (!std::isfinite(value)) {
    throw InputError(source, where, "expected a finite number");
  }
  // An integer parameter takes whole numbers only, and only those an int holds: a larger value
  // would wrap when stored.
  if (def.is_integer && (value != std::round(value) || std::fabs(value) > 1e6)) {
    throw InputError(source, where, "expected an integer, got " + io::format_number(value));
  }
}

void check_parameter_value(const ParameterDef& def, double value, const std::string& source) {
  check_parameter_type(def, value, source);
  if (def.negative_means_none && value < 0.0) {
    return;  // none
  }
  if (!def.in_valid_range(value)) {
    throw InputError(source, "key " + std::string(def.key),
                     def.expected() + (def.negative_means_none ? ", or negative for none" : "") +
                         ", got " + io::format_number(value));
  }
}

}  // namespace gaittrust
