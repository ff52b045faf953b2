#include "trust_document.hpp"

#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>

#include "text/json_reader.hpp"
#include "trust_rule_codec.hpp"

namespace gaittrust::io::detail {

using J = nlohmann::ordered_json;

J table_to_json(const TrustTable& t) {
  J doc;
  doc["format"] = kTrustFormat;
  doc["gait"] = t.gait;
  doc["sensor"] = t.sensor;
  doc["kind"] = t.kind == TrustKind::step ? "step" : "sampled";
  if (t.rule) {
    doc["rule"] = write_trust_rule(*t.rule);
  }
  if (t.kind == TrustKind::step) {
    doc["default"] = t.default_trust;
    J list = J::array();
    for (const auto& iv : t.intervals) {
      list.push_back(J{{"begin", iv.begin}, {"end", iv.end}, {"trust", iv.trust}});
    }
    doc["intervals"] = list;
  } else {
    doc["samples"] = t.samples;
  }
  insert_user_keys(doc, t.user_keys);
  return doc;
}

TrustTable table_from_json(const nlohmann::json& doc, const std::string& source) {
  ObjectReader root(doc, source, "");
  TrustTable t;
  const std::string format = root.string("format");
  if (format != kTrustFormat) {
    root.fail("format", "expected \"" + std::string(kTrustFormat) + "\", got \"" + format + "\"");
  }
  t.gait = root.string_or("gait", "");
  t.sensor = root.string_or("sensor", "head_camera");
  const std::string kind = root.string("kind");
  if (kind == "step") {
    t.kind = TrustKind::step;
  } else if (kind == "sampled") {
    t.kind = TrustKind::sampled;
  } else {
    root.fail("kind", "expected \"step\" or \"sampled\", got \"" + kind + "\"");
  }
  if (root.has("rule")) {
    ObjectReader rule = root.object("rule");
    t.rule = read_trust_rule(rule, nullptr);
  }
  if (t.kind == TrustKind::step) {
    t.default_trust = root.number_or("default", 0.0);
    const auto& list = root.get("intervals");
    if (!list.is_array()) {
      root.fail("intervals", "expected an array, got " + type_name(list));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      ObjectReader iv(list[i], source, "intervals[" + std::to_string(i) + "]");
      TrustInterval interval;
      interval.begin = iv.number("begin");
      interval.end = iv.number("end");
      interval.trust = iv.number_or("trust", 1.0);
      iv.finish(nullptr);
      t.intervals.push_back(interval);
    }
    if (root.has("samples")) {
      root.fail("samples", "expected no samples in a step table");
    }
  } else {
    const auto& list = root.get("samples");
    if (!list.is_array()) {
      root.fail("samples", "expected an array, got " + type_name(list));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_number()) {
        root.fail("samples[" + std::to_string(i) + "]",
                  "expected a number, got " + type_name(list[i]));
      }
      t.samples.push_back(list[i].get<double>());
    }
    if (root.has("intervals")) {
      root.fail("intervals", "expected no intervals in a sampled table");
    }
    if (root.has("default")) {
      root.fail("default", "expected no default in a sampled table");
    }
  }
  root.finish(&t.user_keys);
  validate(t, source);
  return t;
}

}  // namespace gaittrust::io::detail
