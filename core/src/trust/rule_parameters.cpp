// The trust rule's rows of the parameter registry (model/parameter_registry.hpp) and the rule
// kinds' names.
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/trust/trust.hpp>
#include <optional>
#include <type_traits>

#include "model/parameter_rows.hpp"

namespace gaittrust {

namespace {

using detail::exclusive_min;
using detail::for_kind;
constexpr auto rule_def = &detail::make_def<TrustRule>;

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

}  // namespace

const std::vector<ParameterDef>& rule_parameters() {
  static const std::vector<ParameterDef> table = build_rule_parameters();
  return table;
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
