#pragma once
// The one table of the numeric gait and trust-rule parameters, in the style of MuJoCo's mjuiDef
// tables: key path, accessor, unit, integer or not, the range validation accepts, a slider range
// for the workbench and a one-line description. The sweep's --vary keys, the workbench's --set
// and sliders, gait validation and the rule codec all read it, so a key is spelled only here.
// The table is declared here, below the rooms whose types it reads and writes: each room fills in
// its own rows (trust/rule_parameters.cpp, timing/timing_parameters.cpp), so a ParameterDef names
// TrustRule and TimingSettings only by declaration.
#include <gaittrust/model/gait.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust {

struct TrustRule;       // trust/trust.hpp
enum class TrustRuleKind;
struct TimingSettings;  // timing/timing_settings.hpp

enum class ParameterOwner { gait, rule, timing };

struct ParameterDef {
  std::string_view key;          // key path: "lateral.amplitude_rad", "rule.threshold_deg"
  std::string_view label;        // short GUI label: "amplitude (rad)"
  std::string_view unit;         // "rad", "m", "deg", "rad/s", "deg/s"; "" for counts and phase
  std::string_view description;  // one line, for tooltips and help
  bool is_integer = false;
  // What validation accepts: [valid_min, valid_max], or (valid_min, valid_max] when exclusive.
  double valid_min = 0.0;
  double valid_max = 0.0;
  bool valid_min_exclusive = false;
  // The workbench slider's span (inside the valid range) and its printf display format.
  double slider_min = 0.0;
  double slider_max = 0.0;
  std::string_view slider_format = "%.4f";
  ParameterOwner owner = ParameterOwner::gait;
  // Rule parameters that belong to one rule kind only (the others apply to every kind).
  std::optional<TrustRuleKind> rule_kind;
  // A negative value set stands for "none" (rule.max_speed_deg_s): get gives -1 then. The valid
  // range is that of a value that is there.
  bool negative_means_none = false;
  // Another unit of the field of that key (dorsal.spatial_freq_cycles of ..._rad): not stored.
  std::string_view same_field_as;

  // Gait parameters read and write a Gait, rule parameters a TrustRule, timing parameters the
  // timing designer's TimingSettings; the other pairs are null.
  double (*gait_get)(const Gait&) = nullptr;
  void (*gait_set)(Gait&, double) = nullptr;
  double (*rule_get)(const TrustRule&) = nullptr;
  void (*rule_set)(TrustRule&, double) = nullptr;
  double (*timing_get)(const TimingSettings&) = nullptr;
  void (*timing_set)(TimingSettings&, double) = nullptr;

  double get(const Gait& gait) const { return gait_get(gait); }
  void set(Gait& gait, double value) const { gait_set(gait, value); }
  double get(const TrustRule& rule) const { return rule_get(rule); }
  void set(TrustRule& rule, double value) const { rule_set(rule, value); }
  double get(const TimingSettings& t) const { return timing_get(t); }
  void set(TimingSettings& t, double value) const { timing_set(t, value); }

  // "lateral" and "amplitude_rad" of "lateral.amplitude_rad"; "" and the key when top-level.
  std::string_view group() const;
  std::string_view field() const;
  bool in_valid_range(double value) const;
  // "expected an integer in 2..256", "expected a number in [-1000, 1000] rad", ...
  std::string expected() const;
};

// In gait-file order: robot, lateral, dorsal, timing.
const std::vector<ParameterDef>& gait_parameters();
// rule.kind (0 threshold, 1 window, 2 smooth), the kinds' values, max speed, samples.
const std::vector<ParameterDef>& rule_parameters();
// The timing designer's settings (the workbench's Gait timing panel): timing.mode (0 dwell,
// 1 designed), the dwell factor, the limit (timing.limit 0 blur px, 1 deg/s, and both values), the
// camera, the rate (timing.rate 0 base, 1 average, and both values).
const std::vector<ParameterDef>& timing_parameters();
// Any of the three tables; null for an unknown key.
const ParameterDef* find_parameter(std::string_view key);
// The gait parameter of `key`; else throws InputError(source, "key KEY", ...) listing the keys.
const ParameterDef& gait_parameter(std::string_view key, const std::string& source);
// A table's keys, comma-separated, for help texts and messages.
std::string parameter_key_list(const std::vector<ParameterDef>& table);

// Throws InputError(source, "key KEY", ...) unless `value` is finite and, for an integer
// parameter, a whole number that fits (no fraction, no wrap).
void check_parameter_type(const ParameterDef& def, double value, const std::string& source);
// The type check, then the valid range (a negative "none" passes where negative_means_none).
void check_parameter_value(const ParameterDef& def, double value, const std::string& source);

// "threshold", "window", "smooth" (the names files and messages use; trust/rule_parameters.cpp).
std::string_view rule_kind_name(TrustRuleKind kind);
std::optional<TrustRuleKind> rule_kind_from_name(std::string_view name);

}  // namespace gaittrust
