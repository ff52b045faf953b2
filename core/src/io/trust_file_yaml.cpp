// The YAML trust tables: the document model as a YAML mapping that ROS 1's rosparam loads, and
// the same model reshaped into a ROS 2 parameter file (flat, homogeneous arrays, no lists of maps).
#include <gaittrust/error.hpp>

#include "text/json_reader.hpp"
#include "text/yaml_document.hpp"
#include "trust_document.hpp"

namespace gaittrust::io::detail {

using J = nlohmann::ordered_json;

namespace {

// The model's only null is rule.max_speed_deg_s (no limit): left out, which reads back as none,
// because the parameter server cannot marshal None.
J without_nulls(J doc) {
  if (doc.contains("rule")) {
    J& rule = doc["rule"];
    for (auto it = rule.begin(); it != rule.end();) {
      it = it.value().is_null() ? rule.erase(it) : std::next(it);
    }
  }
  return doc;
}

// intervals: {count: N, begin: [...], end: [...], value: [...]} back to the model's list of
// {begin, end, trust}; the arrays are left out when N is 0 (ROS 2 cannot type an empty array).
nlohmann::json intervals_from_columns(const nlohmann::json& columns) {
  if (!columns.is_object()) {
    throw InputError("", "key intervals",
                     "expected a map of count, begin, end and value, got " + type_name(columns));
  }
  for (const auto& [key, v] : columns.items()) {
    if (key != "count" && key != "begin" && key != "end" && key != "value") {
      throw InputError("", "key intervals." + key, "expected count, begin, end or value");
    }
  }
  if (!columns.contains("count") || !columns["count"].is_number_integer() ||
      columns["count"].get<long long>() < 0) {
    throw InputError("", "key intervals.count",
                     "expected the number of intervals (an integer >= 0)");
  }
  const auto count = static_cast<std::size_t>(columns["count"].get<long long>());
  nlohmann::json list = nlohmann::json::array();
  auto column = [&](const char* name, bool required) -> const nlohmann::json* {
    if (!columns.contains(name)) {
      if (required && count > 0) {
        throw InputError("", std::string("key intervals.") + name,
                         "expected " + std::to_string(count) + " values (intervals.count)");
      }
      return nullptr;
    }
    const auto& a = columns[name];
    if (!a.is_array() || a.size() != count) {
      throw InputError("", std::string("key intervals.") + name,
                       "expected an array of " + std::to_string(count) +
                           " values (intervals.count), got " +
                           (a.is_array() ? std::to_string(a.size()) + " values" : type_name(a)));
    }
    return &a;
  };
  const auto* begin = column("begin", true);
  const auto* end = column("end", true);
  const auto* value = column("value", false);
  for (std::size_t i = 0; i < count; ++i) {
    nlohmann::json iv = {{"begin", (*begin)[i]}, {"end", (*end)[i]}};
    if (value) {
      iv["trust"] = (*value)[i];
    }
    list.push_back(iv);
  }
  return list;
}

}  // namespace

std::string format_trust_yaml(const TrustTable& t) {
  return format_yaml_document(without_nulls(table_to_json(t)));
}

std::string format_trust_ros2(const TrustTable& t, const std::string& node_name) {
  J params = without_nulls(table_to_json(t));
  user_values_to_text(params);
  if (t.kind == TrustKind::step) {
    J columns = J::object();
    columns["count"] = t.intervals.size();
    if (!t.intervals.empty()) {
      J begin = J::array(), end = J::array(), value = J::array();
      for (const auto& iv : t.intervals) {
        begin.push_back(iv.begin);
        end.push_back(iv.end);
        value.push_back(iv.trust);
      }
      columns["begin"] = begin;
      columns["end"] = end;
      columns["value"] = value;
    }
    params["intervals"] = columns;
  }
  return format_yaml_document(ros2_parameter_file(node_name, std::move(params)));
}

TrustTable parse_trust_yaml(std::string_view text, const std::string& source) {
  YamlDocument y = parse_yaml_document(text, source, "the trust table's keys");
  try {
    if (y.ros2 && y.doc.contains("intervals")) {
      y.doc["intervals"] = intervals_from_columns(y.doc["intervals"]);
    }
    return table_from_json(y.doc, source);
  } catch (const InputError& e) {
    throw y.located(e);
  }
}

}  // namespace gaittrust::io::detail
