#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <numbers>
#include <type_traits>

namespace gaittrust {

namespace {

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

template <auto Member>
double rule_field(const TrustRule& r) {
  return static_cast<double>(r.*Member);
}
template <auto Member>
void set_rule_field(TrustRule& r, double v) {
  using T = std::remove_reference_t<decltype(r.*Member)>;
  r.*Member = static_cast<T>(v);
}
double rule_kind(const TrustRule& r) {
  return static_cast<double>(static_cast<int>(r.kind));
}
void set_rule_kind(TrustRule& r, double v) {
  r.kind = static_cast<TrustRuleKind>(static_cast<int>(v));
}
double rule_max_speed(const TrustRule& r) {
  return r.max_speed_deg_s.value_or(-1.0);
}
void set_rule_max_speed(TrustRule& r, double v) {
  r.max_speed_deg_s = v < 0.0 ? std::nullopt : std::optional<double>(v);
}

template <auto Member>
double timing_field(const TimingSettings& t) {
  return static_cast<double>(t.*Member);
}
template <auto Member>
void set_timing_field(TimingSettings& t, double v) {
  using T = std::remove_reference_t<decltype(t.*Member)>;
  if constexpr (std::is_enum_v<T>) {
    t.*Member = static_cast<T>(static_cast<int>(v));
  } else {
    t.*Member = static_cast<T>(v);
  }
}

// One row; T (Gait, TrustRule or TimingSettings) says which pair of accessors it fills.
template <class T>
ParameterDef make_def(std::string_view key, std::string_view label, std::string_view unit,
                      std::string_view description, bool integer, double valid_min,
                      double valid_max, double slider_min, double slider_max,
                      std::string_view format, double (*get)(const T&), void (*set)(T&, double)) {
  ParameterDef d;
  d.key = key;
  d.label = label;
  d.unit = unit;
  d.description = description;
  d.is_integer = integer;
  d.valid_min = valid_min;
  d.valid_max = valid_max;
  d.slider_min = slider_min;
  d.slider_max = slider_max;
  d.slider_format = format;
  if constexpr (std::is_same_v<T, Gait>) {
    d.owner = ParameterOwner::gait;
    d.gait_get = get;
    d.gait_set = set;
  } else if constexpr (std::is_same_v<T, TrustRule>) {
    d.owner = ParameterOwner::rule;
    d.rule_get = get;
    d.rule_set = set;
  } else {
    d.owner = ParameterOwner::timing;
    d.timing_get = get;
    d.timing_set = set;
  }
  return d;
}
constexpr auto gait_def = &make_def<Gait>;
constexpr auto rule_def = &make_def<TrustRule>;
constexpr auto timing_def = &make_def<TimingSettings>;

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

ParameterDef cycles_def(ParameterDef d, std::string_view same_as) {
  d.same_field_as = same_as;
  return d;
}

ParameterDef exclusive_min(ParameterDef d) {
  d.valid_min_exclusive = true;
  return d;
}

ParameterDef for_kind(ParameterDef d, TrustRuleKind kind) {
  d.rule_kind = kind;
  return d;
}

std::vector<ParameterDef> build_gait_parameters() {
  return {
      gait_def("robot.joints", "joints", "", "Number of joints N (modules N + 1)", true, kMinJoints,
               kMaxJoints, kMinJoints, 64, "%.0f", nested_field<&Gait::robot, &Robot::joints>,
               set_nested_field<&Gait::robot, &Robot::joints>),
      exclusive_min(gait_def("robot.module_length_m", "module length (m)", "m",
                             "Length of one module, joint to joint", false, 0.0, kMaxModuleLengthM,
                             0.01, 0.5, "%.4f", nested_field<&Gait::robot, &Robot::module_length_m>,
                             set_nested_field<&Gait::robot, &Robot::module_length_m>)),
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

std::vector<ParameterDef> build_rule_parameters() {
  ParameterDef max_speed =
      rule_def("rule.max_speed_deg_s", "max speed (deg/s)", "deg/s",
               "Untrusted where the deviation changes faster (negative: no limit)", false, 0.0, 1e9,
               0.0, 2000.0, "%.0f", rule_max_speed, set_rule_max_speed);
  max_speed.negative_means_none = true;
  return {
      rule_def("rule.kind", "rule", "", "Rule kind: 0 threshold, 1 window, 2 smooth", true, 0, 2, 0,
               2, "%.0f", rule_kind, set_rule_kind),
      for_kind(rule_def("rule.threshold_deg", "threshold (deg)", "deg",
                        "Threshold rule: trusted where the deviation is at most this", false, 0.0,
                        180.0, 0.0, 180.0, "%.2f", rule_field<&TrustRule::threshold_deg>,
                        set_rule_field<&TrustRule::threshold_deg>),
               TrustRuleKind::threshold),
      for_kind(exclusive_min(
                   rule_def("rule.window", "window (phase)", "",
                            "Window rule: trusted phase width around each deviation minimum", false,
                            0.0, 1.0, 0.001, 0.25, "%.4f", rule_field<&TrustRule::window>,
                            set_rule_field<&TrustRule::window>)),
               TrustRuleKind::window),
      for_kind(rule_def("rule.full_deg", "G = 1 below (deg)", "deg",
                        "Smooth rule: full trust at or below this deviation", false, 0.0, 180.0,
                        0.0, 180.0, "%.2f", rule_field<&TrustRule::full_deg>,
                        set_rule_field<&TrustRule::full_deg>),
               TrustRuleKind::smooth),
      // Above full_deg as well when the rule is smooth: validate(TrustRule) checks that pair.
      for_kind(rule_def("rule.zero_deg", "G = 0 above (deg)", "deg",
                        "Smooth rule: no trust at or above this deviation", false, 0.0, 180.0, 0.0,
                        180.0, "%.2f", rule_field<&TrustRule::zero_deg>,
                        set_rule_field<&TrustRule::zero_deg>),
               TrustRuleKind::smooth),
      max_speed,
      rule_def("rule.samples", "samples", "", "Samples per gait cycle of the deviation curve", true,
               kMinSamples, kMaxSamples, 100, 10000, "%.0f", rule_field<&TrustRule::samples>,
               set_rule_field<&TrustRule::samples>),
  };
}

// The ranges `gaittrust timing` accepts (every value > 0), bounded so a slider or a typed value
// cannot make the designer's arithmetic overflow.
std::vector<ParameterDef> build_timing_parameters() {
  using S = TimingSettings;
  return {
      timing_def("timing.mode", "timing", "", "Timing: 0 constant dwell factor, 1 designed warp",
                 true, 0, 1, 0, 1, "%.0f", timing_field<&S::mode>, set_timing_field<&S::mode>),
      timing_def("timing.dwell_factor", "dwell factor", "",
                 "Dwell timing: the phase advances this many times slower where trusted", false,
                 1.0, 1000.0, 1.0, 10.0, "%.2fx", timing_field<&S::dwell_factor>,
                 set_timing_field<&S::dwell_factor>),
      exclusive_min(timing_def("timing.camera_rate_hz", "camera rate (fps)", "Hz",
                               "Camera frame rate: trusted frames per cycle", false, 0.0, 1e4, 1.0,
                               120.0, "%.0f", timing_field<&S::camera_rate_hz>,
                               set_timing_field<&S::camera_rate_hz>)),
      timing_def("timing.limit", "limit", "",
                 "Designed timing: the limit as 0 a blur in px, 1 a head speed in deg/s", true, 0,
                 1, 0, 1, "%.0f", timing_field<&S::limit>, set_timing_field<&S::limit>),
      exclusive_min(timing_def("timing.blur_px", "blur limit (px)", "px",
                               "Designed timing: at most this blur where trusted, B / (FX * E)",
                               false, 0.0, 1e4, 0.1, 20.0, "%.2f", timing_field<&S::blur_px>,
                               set_timing_field<&S::blur_px>)),
      exclusive_min(timing_def("timing.max_speed_deg_s", "speed limit (deg/s)", "deg/s",
                               "Designed timing: the head turns at most this fast where trusted",
                               false, 0.0, 1e7, 1.0, 2000.0, "%.1f",
                               timing_field<&S::max_speed_deg_s>,
                               set_timing_field<&S::max_speed_deg_s>)),
      exclusive_min(timing_def("timing.exposure_s", "exposure (s)", "s",
                               "Camera exposure time E (the simulated Kinect: 1/60 s)", false, 0.0,
                               10.0, 0.001, 0.05, "%.4f", timing_field<&S::exposure_s>,
                               set_timing_field<&S::exposure_s>)),
      exclusive_min(timing_def("timing.focal_px", "focal length (px)", "px",
                               "Camera focal length FX (the simulated Kinect: 609 px)", false, 0.0,
                               1e5, 100.0, 2000.0, "%.0f", timing_field<&S::focal_px>,
                               set_timing_field<&S::focal_px>)),
      timing_def("timing.rate", "rate", "",
                 "Rate: 0 the base rate outside the slowed phases, 1 the average over a cycle",
                 true, 0, 1, 0, 1, "%.0f", timing_field<&S::rate>, set_timing_field<&S::rate>),
      exclusive_min(timing_def("timing.cycles_per_s", "base rate (cycles/s)", "cycles/s",
                               "Phase rate outside the slowed phases", false, 0.0, 1e3, 0.05, 5.0,
                               "%.3f", timing_field<&S::cycles_per_s>,
                               set_timing_field<&S::cycles_per_s>)),
      exclusive_min(timing_def("timing.average_cycles_per_s", "average rate (cycles/s)", "cycles/s",
                               "Average rate: one warped cycle lasts 1/A s", false, 0.0, 1e3, 0.05,
                               5.0, "%.3f", timing_field<&S::average_cycles_per_s>,
                               set_timing_field<&S::average_cycles_per_s>)),
  };
}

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
    text += " " + std::string(unit);
  }
  return text;
}

const std::vector<ParameterDef>& gait_parameters() {
  static const std::vector<ParameterDef> table = build_gait_parameters();
  return table;
}

const std::vector<ParameterDef>& rule_parameters() {
  static const std::vector<ParameterDef> table = build_rule_parameters();
  return table;
}

const std::vector<ParameterDef>& timing_parameters() {
  static const std::vector<ParameterDef> table = build_timing_parameters();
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

std::string_view rule_kind_name(TrustRuleKind kind) {
  switch (kind) {
    case TrustRuleKind::threshold:
      return "threshold";
    case TrustRuleKind::window:
      return "window";
    case TrustRuleKind::smooth:
      return "smooth";
  }
  return "threshold";
}

std::optional<TrustRuleKind> rule_kind_from_name(std::string_view name) {
  for (auto kind : {TrustRuleKind::threshold, TrustRuleKind::window, TrustRuleKind::smooth}) {
    if (rule_kind_name(kind) == name) {
      return kind;
    }
  }
  return std::nullopt;
}

}  // namespace gaittrust
