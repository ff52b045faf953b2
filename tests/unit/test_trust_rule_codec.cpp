// The one TrustRule codec (core/src/io/trust_rule_codec.hpp): both forms round-trip every rule
// kind, and bad values fail with an InputError that names the key.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <string>

#include "io/trust_rule_codec.hpp"
#include "text/json_reader.hpp"

using namespace gaittrust;
namespace codec = gaittrust::io::detail;

namespace {

TrustRule rule_of(TrustRuleKind kind, std::optional<double> max_speed, int samples) {
  TrustRule r;
  r.kind = kind;
  r.threshold_deg = 14.36;
  r.window = 0.02;
  r.full_deg = 10.0;
  r.zero_deg = 22.5;
  r.max_speed_deg_s = max_speed;
  r.samples = samples;
  return r;
}

// The rule a table keeps: only the kind's own values, the others as a default TrustRule has them.
TrustRule table_part(const TrustRule& r) {
  TrustRule t;
  t.kind = r.kind;
  t.max_speed_deg_s = r.max_speed_deg_s;
  t.samples = r.samples;
  t.threshold_deg = r.kind == TrustRuleKind::threshold ? r.threshold_deg : 0.0;
  t.window = r.kind == TrustRuleKind::window ? r.window : 0.0;
  t.full_deg = r.kind == TrustRuleKind::smooth ? r.full_deg : 0.0;
  t.zero_deg = r.kind == TrustRuleKind::smooth ? r.zero_deg : 0.0;
  return t;
}

TrustRule read_table_rule(const std::string& text) {
  const nlohmann::json doc = codec::parse_json(text, "t.json");
  codec::ObjectReader r(doc, "t.json", "rule");
  return codec::read_trust_rule(r, nullptr);
}

TrustRule read_settings(const std::string& text) {
  const nlohmann::json doc = codec::parse_json(text, "s.json");
  codec::ObjectReader r(doc, "s.json", "rule");
  return codec::read_trust_rule_settings(r, nullptr);
}

std::string settings_with(const std::string& key, const std::string& value_json) {
  nlohmann::json doc = nlohmann::json::parse(
      codec::write_trust_rule_settings(rule_of(TrustRuleKind::window, 300.0, 1000)).dump());
  doc[key] = nlohmann::json::parse(value_json);
  return doc.dump();
}

void expect_error(const std::string& text, bool settings, const std::string& where,
                  const std::string& says) {
  try {
    settings ? read_settings(text) : read_table_rule(text);
    ADD_FAILURE() << "accepted " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), where) << text << ": " << e.what();
    EXPECT_NE(e.expected().find(says), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(TrustRuleCodec, BothFormsRoundTripEveryKind) {
  for (auto kind : {TrustRuleKind::threshold, TrustRuleKind::window, TrustRuleKind::smooth}) {
    for (std::optional<double> speed : {std::optional<double>(), std::optional<double>(250.5)}) {
      const TrustRule rule = rule_of(kind, speed, 777);
      const auto settings = codec::write_trust_rule_settings(rule);
      EXPECT_EQ(settings["kind"], std::string(rule_kind_name(kind)));
      EXPECT_EQ(read_settings(settings.dump()), rule) << settings.dump();
      const auto table = codec::write_trust_rule(rule);
      EXPECT_FALSE(table.contains("kind")) << table.dump();
      EXPECT_EQ(read_table_rule(table.dump()), table_part(rule)) << table.dump();
    }
  }
}

TEST(TrustRuleCodec, TableFormIsTheTrustFilesRule) {
  EXPECT_EQ(codec::write_trust_rule(rule_of(TrustRuleKind::smooth, std::nullopt, 1000)).dump(),
            R"({"full_deg":10.0,"zero_deg":22.5,"max_speed_deg_s":null,"samples":1000})");
  EXPECT_EQ(codec::write_trust_rule_settings(rule_of(TrustRuleKind::threshold, 360.0, 1000)).dump(),
            R"({"kind":"threshold","threshold_deg":14.36,"window":0.02,"full_deg":10.0,)"
            R"("zero_deg":22.5,"max_speed_deg_s":360.0,"samples":1000})");
  // Left out: no speed limit and the default samples.
  const TrustRule r = read_table_rule(R"({"window": 0.05})");
  EXPECT_EQ(r.kind, TrustRuleKind::window);
  EXPECT_FALSE(r.max_speed_deg_s);
  EXPECT_EQ(r.samples, kDefaultSamples);
}

TEST(TrustRuleCodec, StrictErrorsNameTheKey) {
  expect_error(settings_with("kind", R"("windowed")"), true, "key rule.kind", "\"smooth\"");
  expect_error(settings_with("kind", "1"), true, "key rule.kind", "a string");
  expect_error(settings_with("samples", "4294968296"), true, "key rule.samples",
               "4294968296");  // would wrap to 1000 in an int
  expect_error(settings_with("samples", "2"), true, "key rule.samples", "3..1000000");
  expect_error(settings_with("samples", "12.5"), true, "key rule.samples", "integer");
  expect_error(settings_with("window", "0"), true, "key rule.window", "(0, 1]");
  expect_error(settings_with("threshold_deg", "181"), true, "key rule.threshold_deg", "180");
  expect_error(settings_with("zero_deg", "\"20\""), true, "key rule.zero_deg", "a number");
  expect_error(settings_with("max_speed_deg_s", "-3"), true, "key rule.max_speed_deg_s", "null");
  expect_error(settings_with("wobble", "1"), true, "key rule.wobble", "unknown");
  EXPECT_NO_THROW(read_settings(settings_with("x-note", R"("kept")")));
  {
    nlohmann::json doc = nlohmann::json::parse(settings_with("kind", R"("window")"));
    doc.erase("full_deg");
    expect_error(doc.dump(), true, "key rule.full_deg", "missing");
  }
  expect_error(R"({"threshold_deg": 10, "window": 0.1})", false, "key rule.threshold_deg",
               "exactly one rule");
  expect_error(R"({"samples": 1000})", false, "key rule.threshold_deg", "exactly one rule");
  expect_error(R"({"full_deg": 10})", false, "key rule.zero_deg", "missing");
  expect_error(R"({"full_deg": 30, "zero_deg": 20})", false, "key rule.zero_deg", "full_deg");
  expect_error(R"({"threshold_deg": 10, "samples": 4294968296})", false, "key rule.samples",
               "3..1000000");
  expect_error(R"({"threshold_deg": 10, "kind": "threshold"})", false, "key rule.kind", "unknown");
  expect_error(R"({"threshold_deg": -1})", false, "key rule.threshold_deg", "[0, 180]");
}

// The trust file reads its rule through the codec: a wrapped count in a file is an error too.
TEST(TrustRuleCodec, TrustFilesUseIt) {
  const std::string text =
      R"({"format": "gaittrust.trust/1", "kind": "step", "rule": {"threshold_deg": 10,)"
      R"( "samples": 4294968296}, "default": 0, "intervals": []})";
  try {
    io::parse_trust(text, "bad.trust.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "key rule.samples");
  }
  // Not finite (YAML can say so; JSON cannot).
  const std::string yaml =
      "format: gaittrust.trust/1\nkind: step\nrule:\n  threshold_deg: .nan\ndefault: 0\n"
      "intervals: []\n";
  try {
    io::parse_trust(yaml, "bad.trust.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.where().find("key rule.threshold_deg"), std::string::npos) << e.what();
  }
}
