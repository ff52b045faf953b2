#pragma once
// How the registry's rows are made, for the three files that hold them (model/parameter_registry.cpp
// the gait's, trust/rule_parameters.cpp the rule's, timing/timing_parameters.cpp the timing
// designer's): each room fills the rows of its own type and needs no other room's header.
#include <gaittrust/model/parameter_registry.hpp>
#include <string_view>
#include <type_traits>

namespace gaittrust::detail {

// One row; T (Gait, TrustRule or TimingSettings) says which pair of accessors it fills.
template <class T>
inline ParameterDef make_def(std::string_view key, std::string_view label, std::string_view unit,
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

inline ParameterDef cycles_def(ParameterDef d, std::string_view same_as) {
  d.same_field_as = same_as;
  return d;
}

inline ParameterDef exclusive_min(ParameterDef d) {
  d.valid_min_exclusive = true;
  return d;
}

inline ParameterDef for_kind(ParameterDef d, TrustRuleKind kind) {
  d.rule_kind = kind;
  return d;
}

}  // namespace gaittrust::detail
