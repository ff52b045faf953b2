// The parameter registry: every key reads and writes its own field, its ranges agree with each
// other and with validate(), and lookups of unknown keys fail.
#include <gtest/gtest.h>

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/timing/timing_settings.hpp>
#include <gaittrust/trust/trust.hpp>
#include <limits>
#include <set>

using namespace gaittrust;

namespace {

std::vector<const ParameterDef*> all_parameters() {
  std::vector<const ParameterDef*> all;
  for (const auto* table : {&gait_parameters(), &rule_parameters()}) {
    for (const auto& d : *table) {
      all.push_back(&d);
    }
  }
  return all;
}

// A value inside the slider range that differs from `now` and suits the parameter's type.
double another_value(const ParameterDef& d, double now) {
  double v = d.slider_min + 0.37 * (d.slider_max - d.slider_min);
  if (d.is_integer) {
    v = std::round(v);
  }
  if (v == now) {
    v = d.is_integer ? v + 1 : v + 0.01 * (d.slider_max - d.slider_min);
  }
  return v;
}

TrustRule rule_of_kind(TrustRuleKind kind) {
  TrustRule r;
  r.kind = kind;
  r.threshold_deg = 15.0;
  r.window = 0.01;
  r.full_deg = 10.0;
  r.zero_deg = 20.0;
  return r;
}

}  // namespace

TEST(ParameterRegistry, KeysAreUniqueAndFoundByName) {
  std::set<std::string_view> keys;
  for (const ParameterDef* d : all_parameters()) {
    EXPECT_TRUE(keys.insert(d->key).second) << d->key;
    EXPECT_EQ(find_parameter(d->key), d) << d->key;
    EXPECT_FALSE(d->label.empty()) << d->key;
    EXPECT_FALSE(d->description.empty()) << d->key;
    const bool rule = d->owner == ParameterOwner::rule;
    EXPECT_EQ(rule, d->key.rfind("rule.", 0) == 0) << d->key;
    EXPECT_EQ(rule, d->rule_get != nullptr && d->rule_set != nullptr) << d->key;
    EXPECT_EQ(!rule, d->gait_get != nullptr && d->gait_set != nullptr) << d->key;
  }
  EXPECT_GE(gait_parameters().size(), 16u);
  EXPECT_EQ(rule_parameters().size(), 7u);
}

TEST(ParameterRegistry, UnknownKeysAreNull) {
  EXPECT_EQ(find_parameter("no.such.key"), nullptr);
  EXPECT_EQ(find_parameter(""), nullptr);
  EXPECT_EQ(find_parameter("amplitude_rad"), nullptr);  // a tail alone is no key
  EXPECT_EQ(find_parameter("rule"), nullptr);
  EXPECT_THROW(gait_parameter("rule.threshold_deg", "test"), InputError);  // not a gait key
  try {
    gait_parameter("nosuch.key", "--vary");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "key nosuch.key");
    EXPECT_NE(e.expected().find(gait_parameters().front().key), std::string::npos);
  }
}

TEST(ParameterRegistry, EveryGaitKeyRoundTripsOnEveryPreset) {
  for (const Gait& preset : presets()) {
    for (const ParameterDef& d : gait_parameters()) {
      Gait g = preset;
      const double v = another_value(d, d.get(g));
      d.set(g, v);
      EXPECT_NEAR(d.get(g), v, 1e-12 * std::max(1.0, std::fabs(v))) << preset.name << " " << d.key;
      EXPECT_FALSE(g == preset) << d.key << " changed nothing";
      // The field and nothing else: setting it back restores the preset exactly, except for a
      // second unit of one field (cycles of radians), which comes back to rounding.
      d.set(g, d.get(preset));
      if (d.same_field_as.empty()) {
        EXPECT_TRUE(g == preset) << preset.name << " " << d.key;
      } else {
        const ParameterDef* base = find_parameter(d.same_field_as);
        ASSERT_NE(base, nullptr) << d.same_field_as;
        EXPECT_NEAR(base->get(g), base->get(preset), 1e-15) << d.key;
      }
    }
  }
}

TEST(ParameterRegistry, EveryRuleKeyRoundTrips) {
  for (const ParameterDef& d : rule_parameters()) {
    const TrustRule before = rule_of_kind(TrustRuleKind::smooth);
    TrustRule r = before;
    const double v = another_value(d, d.get(r));
    d.set(r, v);
    EXPECT_DOUBLE_EQ(d.get(r), v) << d.key;
    EXPECT_FALSE(r == before) << d.key;
    d.set(r, d.get(before));
    EXPECT_TRUE(r == before) << d.key;
  }
  const ParameterDef& speed = *find_parameter("rule.max_speed_deg_s");
  TrustRule r;
  speed.set(r, 300.0);
  EXPECT_EQ(r.max_speed_deg_s, 300.0);
  speed.set(r, -1.0);
  EXPECT_FALSE(r.max_speed_deg_s.has_value());
  EXPECT_EQ(speed.get(r), -1.0);
}

TEST(ParameterRegistry, SliderRangesLieInsideTheValidRanges) {
  for (const ParameterDef* d : all_parameters()) {
    EXPECT_LT(d->slider_min, d->slider_max) << d->key;
    EXPECT_LE(d->valid_min, d->valid_max) << d->key;
    EXPECT_TRUE(d->in_valid_range(d->slider_min)) << d->key;
    EXPECT_TRUE(d->in_valid_range(d->slider_max)) << d->key;
    EXPECT_FALSE(d->in_valid_range(std::nextafter(d->valid_max, 1e300))) << d->key;
    EXPECT_FALSE(d->in_valid_range(std::numeric_limits<double>::quiet_NaN())) << d->key;
    if (d->is_integer) {
      EXPECT_EQ(d->valid_min, std::round(d->valid_min)) << d->key;
      EXPECT_EQ(d->slider_min, std::round(d->slider_min)) << d->key;
      EXPECT_EQ(d->slider_max, std::round(d->slider_max)) << d->key;
    }
  }
}

TEST(ParameterRegistry, EveryPresetLiesInsideTheValidRanges) {
  for (const Gait& g : presets()) {
    for (const ParameterDef& d : gait_parameters()) {
      EXPECT_TRUE(d.in_valid_range(d.get(g))) << g.name << " " << d.key << " = " << d.get(g);
    }
  }
  for (auto kind : {TrustRuleKind::threshold, TrustRuleKind::window, TrustRuleKind::smooth}) {
    for (const ParameterDef& d : rule_parameters()) {
      TrustRule r = rule_of_kind(kind);
      r.max_speed_deg_s = 360.0;
      EXPECT_TRUE(d.in_valid_range(d.get(r))) << d.key;
    }
  }
}

// The registry's valid range is the one validate() applies: its ends pass, just past them fails
// and the error names the key.
TEST(ParameterRegistry, ValidRangesAreWhatValidationAccepts) {
  const Gait base = *find_preset(kDefaultPreset);
  for (const ParameterDef& d : gait_parameters()) {
    if (!d.same_field_as.empty()) {
      continue;  // the other unit's field is checked under its own key
    }
    for (double end : {d.valid_min, d.valid_max}) {
      const bool exclusive = end == d.valid_min && d.valid_min_exclusive;
      Gait g = base;
      d.set(g, end);
      if (exclusive) {
        EXPECT_THROW(validate(g, "t"), InputError) << d.key;
      } else {
        EXPECT_NO_THROW(validate(g, "t")) << d.key << " = " << end;
      }
      const double step = d.is_integer ? 1.0 : std::max(1e-9, std::fabs(end) * 1e-12);
      d.set(g, end == d.valid_min ? end - step : end + step);
      try {
        validate(g, "t");
        ADD_FAILURE() << d.key << " past " << end << " passed";
      } catch (const InputError& e) {
        EXPECT_EQ(e.where(), "key " + std::string(d.key));
      }
    }
  }
  for (const ParameterDef& d : rule_parameters()) {
    if (d.key == "rule.kind") {
      continue;  // an enum: only its names or 0..2 reach a TrustRule
    }
    const TrustRule base_rule = rule_of_kind(d.rule_kind.value_or(TrustRuleKind::threshold));
    TrustRule r = base_rule;
    d.set(r, d.valid_max);
    // full_deg at its maximum leaves no room above it for zero_deg: that pair is validate()'s.
    if (d.key != "rule.full_deg") {
      EXPECT_NO_THROW(validate(r, "t")) << d.key;
    }
    d.set(r, d.is_integer ? d.valid_max + 1 : std::nextafter(d.valid_max, 1e300));
    try {
      validate(r, "t");
      ADD_FAILURE() << d.key << " past its maximum passed";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "key " + std::string(d.key));
    }
  }
}

TEST(ParameterRegistry, IntegerKeysRejectFractionsAndHugeValues) {
  for (const ParameterDef* d : all_parameters()) {
    if (!d->is_integer) {
      EXPECT_NO_THROW(check_parameter_type(*d, 0.5, "t")) << d->key;
      continue;
    }
    for (double bad : {2.5, 0.1, 4294968296.0, -4294967296.0}) {
      try {
        check_parameter_type(*d, bad, "--set");
        ADD_FAILURE() << d->key << " took " << bad;
      } catch (const InputError& e) {
        EXPECT_EQ(e.where(), "key " + std::string(d->key));
        EXPECT_EQ(e.source(), "--set");
      }
    }
    EXPECT_NO_THROW(check_parameter_type(*d, d->valid_max, "t")) << d->key;
  }
  for (const ParameterDef* d : all_parameters()) {
    EXPECT_THROW(check_parameter_type(*d, std::numeric_limits<double>::infinity(), "t"),
                 InputError);
    EXPECT_THROW(check_parameter_value(*d, d->valid_max * 2 + 1, "t"), InputError) << d->key;
  }
}

TEST(ParameterRegistry, RuleKindNames) {
  for (auto kind : {TrustRuleKind::threshold, TrustRuleKind::window, TrustRuleKind::smooth}) {
    EXPECT_EQ(rule_kind_from_name(rule_kind_name(kind)), kind);
  }
  EXPECT_EQ(rule_kind_from_name("Threshold"), std::nullopt);
  EXPECT_EQ(rule_kind_from_name("1"), std::nullopt);
  EXPECT_EQ(rule_kind_from_name(""), std::nullopt);
}

// The timing designer's settings: their own accessors, keys under "timing.", the defaults and the
// slider ends valid, just past the valid maximum rejected by validate() naming the key.
TEST(ParameterRegistry, EveryTimingKeyRoundTripsAndValidates) {
  const TimingSettings defaults;
  EXPECT_NO_THROW(validate(defaults, "t"));
  EXPECT_EQ(timing_parameters().size(), 11u);
  std::set<std::string_view> keys;
  for (const ParameterDef& d : timing_parameters()) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
    EXPECT_EQ(find_parameter(d.key), &d) << d.key;
    EXPECT_EQ(d.owner, ParameterOwner::timing) << d.key;
    EXPECT_EQ(d.key.rfind("timing.", 0), 0u) << d.key;
    EXPECT_TRUE(d.timing_get && d.timing_set && !d.gait_get && !d.rule_get) << d.key;
    EXPECT_TRUE(d.in_valid_range(d.get(defaults))) << d.key;
    EXPECT_TRUE(d.in_valid_range(d.slider_min) && d.in_valid_range(d.slider_max)) << d.key;
    TimingSettings t = defaults;
    const double v = d.is_integer ? 1.0 - d.get(t) : another_value(d, d.get(t));
    d.set(t, v);
    EXPECT_EQ(d.get(t), v) << d.key;
    EXPECT_FALSE(t == defaults) << d.key;
    d.set(t, d.get(defaults));
    EXPECT_TRUE(t == defaults) << d.key;
    d.set(t, d.is_integer ? d.valid_max + 1 : std::nextafter(d.valid_max, 1e300));
    try {
      validate(t, "t");
      ADD_FAILURE() << d.key << " past its maximum passed";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "key " + std::string(d.key));
    }
  }
  // The blur limit is the command line's conversion: V = B / (FX * E) in deg/s.
  TimingSettings b;
  b.blur_px = 2.0;
  EXPECT_EQ(b.limit_deg_s(), blur_limit_deg_s(2.0, kDefaultExposureS, kDefaultFocalPx));
  b.limit = TimingLimitKind::speed_deg_s;
  EXPECT_EQ(b.limit_deg_s(), b.max_speed_deg_s);
}
