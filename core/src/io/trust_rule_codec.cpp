#include "trust_rule_codec.hpp"

#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>

namespace gaittrust::io::detail {

namespace {

using J = nlohmann::ordered_json;

// rule.kind is the enum, written by name; every other rule parameter is a value.
bool is_kind(const ParameterDef& p) {
  return p.field() == "kind";
}

constexpr TrustRuleKind kKinds[] = {TrustRuleKind::threshold, TrustRuleKind::window,
                                    TrustRuleKind::smooth};

J value_json(const ParameterDef& p, const TrustRule& rule) {
  const double v = p.get(rule);
  if (p.negative_means_none && v < 0.0) {
    return J(nullptr);
  }
  if (p.is_integer) {
    return J(static_cast<long long>(v));
  }
  return J(v);
}

// One value, strictly: an integer is range-checked as a long long before it is narrowed, so
// 4294968296 is an error and not 1000; a "none" parameter takes null (and no negative number).
void read_value(ObjectReader& r, const ParameterDef& p, TrustRule& rule) {
  const std::string key(p.field());
  if (p.negative_means_none && r.get(key).is_null()) {
    p.set(rule, -1.0);
    return;
  }
  if (p.is_integer) {
    const long long n = r.integer(key);
    if (n < static_cast<long long>(p.valid_min) || n > static_cast<long long>(p.valid_max)) {
      r.fail(key, p.expected() + ", got " + std::to_string(n));
    }
    p.set(rule, static_cast<double>(n));
    return;
  }
  const double v = r.number(key);
  if (!p.in_valid_range(v)) {
    r.fail(key,
           p.expected() + (p.negative_means_none ? " or null" : "") + ", got " + format_number(v));
  }
  p.set(rule, v);
}

}  // namespace

const std::set<std::string>& trust_rule_keys() {
  static const std::set<std::string> keys = [] {
    std::set<std::string> k;
    for (const ParameterDef& p : rule_parameters()) {
      if (!is_kind(p)) {
        k.emplace(p.field());
      }
    }
    return k;
  }();
  return keys;
}

J write_trust_rule(const TrustRule& rule) {
  J r = J::object();
  for (const ParameterDef& p : rule_parameters()) {
    if (!is_kind(p) && (!p.rule_kind || *p.rule_kind == rule.kind)) {
      r[std::string(p.field())] = value_json(p, rule);
    }
  }
  return r;
}

TrustRule read_trust_rule(ObjectReader& r, std::map<std::string, std::string>* user_keys) {
  // The kind whose values are there; exactly one.
  int kinds_present = 0;
  TrustRule rule;
  for (TrustRuleKind kind : kKinds) {
    for (const ParameterDef& p : rule_parameters()) {
      if (p.rule_kind == kind && r.has(std::string(p.field()))) {
        rule.kind = kind;
        ++kinds_present;
        break;
      }
    }
  }
  if (kinds_present != 1) {
    r.fail("threshold_deg",
           "expected exactly one rule: threshold_deg, window, or full_deg with zero_deg");
  }
  for (const ParameterDef& p : rule_parameters()) {
    if (is_kind(p) || (p.rule_kind && *p.rule_kind != rule.kind)) {
      continue;
    }
    // A table may leave out the speed limit (none) and the samples (the default).
    if (!p.rule_kind && !r.has(std::string(p.field()))) {
      continue;
    }
    read_value(r, p, rule);
  }
  r.finish(user_keys);
  validate(rule, r.source());
  return rule;
}

J write_trust_rule_settings(const TrustRule& rule) {
  J r = J::object();
  for (const ParameterDef& p : rule_parameters()) {
    r[std::string(p.field())] = is_kind(p) ? J(rule_kind_name(rule.kind)) : value_json(p, rule);
  }
  return r;
}

TrustRule read_trust_rule_settings(ObjectReader& r, std::map<std::string, std::string>* user_keys) {
  TrustRule rule;
  for (const ParameterDef& p : rule_parameters()) {
    if (!is_kind(p)) {
      read_value(r, p, rule);
      continue;
    }
    const std::string key(p.field());
    const std::string name = r.string(key);
    const auto kind = rule_kind_from_name(name);
    if (!kind) {
      r.fail(key, "expected \"threshold\", \"window\" or \"smooth\", got \"" + name + "\"");
    }
    rule.kind = *kind;
  }
  r.finish(user_keys);
  validate(rule, r.source());
  return rule;
}

}  // namespace gaittrust::io::detail
