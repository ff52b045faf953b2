// The YAML trust tables: the document model as a YAML mapping that ROS 1's rosparam loads, and
// the same model reshaped into a ROS 2 parameter file (flat, homogeneous arrays, no lists of maps).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <gaittrust/error.hpp>
#include <gaittrust/io/number_format.hpp>
#include <limits>
#include <map>

#include "json_reader.hpp"
#include "nesting_limit.hpp"
#include "tokens.hpp"
#include "trust_document.hpp"

namespace gaittrust::io::detail {

using J = nlohmann::ordered_json;

namespace {

void emit_yaml(YAML::Emitter& out, const J& v) {
  if (v.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [k, x] : v.items()) {
      out << YAML::Key << k << YAML::Value;
      emit_yaml(out, x);
    }
    out << YAML::EndMap;
  } else if (v.is_array()) {
    const bool flat = std::all_of(v.begin(), v.end(), [](const J& x) { return x.is_primitive(); });
    out << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& x : v) {
      emit_yaml(out, x);
    }
    out << YAML::EndSeq;
  } else if (v.is_null()) {
    out << YAML::Null;
  } else if (v.is_boolean()) {
    out << v.get<bool>();
  } else if (v.is_number_integer()) {
    out << v.get<long long>();
  } else if (v.is_number()) {
    // With a decimal point: rosparam (YAML 1.1) reads "1" as an int, "1e-06" as a string.
    out << YAML::Value << format_real(v.get<double>());
  } else {
    out << YAML::DoubleQuoted << v.get<std::string>();
  }
}

// YAML scalars are untyped: plain ones that read as null, bool or number become those.
nlohmann::json yaml_to_json(const YAML::Node& node, const std::string& path,
                            std::map<std::string, int>& lines) {
  lines[path] = node.Mark().line + 1;
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return nullptr;
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (std::size_t i = 0; i < node.size(); ++i) {
        a.push_back(yaml_to_json(node[i], path + "[" + std::to_string(i) + "]", lines));
      }
      return a;
    }
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : node) {
        // Only plain scalar keys: "? [a, b]" (a complex key) or "? " (a null key) is not a name.
        if (!kv.first.IsScalar()) {
          throw InputError("", "line " + std::to_string(kv.first.Mark().line + 1),
                           "expected a plain key");
        }
        const std::string key = kv.first.Scalar();
        if (!valid_utf8(key)) {
          throw InputError("", "line " + std::to_string(kv.first.Mark().line + 1),
                           "expected UTF-8 text");
        }
        const std::string sub = path.empty() ? key : path + "." + key;
        if (o.contains(key)) {
          throw InputError("", "line " + std::to_string(kv.first.Mark().line + 1) + ", key " + sub,
                           "expected each key once, got a duplicate");
        }
        o[key] = yaml_to_json(kv.second, sub, lines);
      }
      return o;
    }
    case YAML::NodeType::Scalar: {
      const std::string s = node.Scalar();
      if (!valid_utf8(s)) {
        throw InputError("", "line " + std::to_string(node.Mark().line + 1), "expected UTF-8 text");
      }
      if (node.Tag() == "!") {
        return s;  // quoted
      }
      if (s == "~" || s == "null" || s == "Null" || s == "NULL") {
        return nullptr;
      }
      if (s == "true" || s == "True") {
        return true;
      }
      if (s == "false" || s == "False") {
        return false;
      }
      if (s == ".nan" || s == ".NaN" || s == ".inf" || s == "-.inf" || s == ".Inf" ||
          s == "-.Inf") {
        return std::numeric_limits<double>::quiet_NaN();  // rejected as not finite
      }
      long long iv = 0;
      if (parse_integer(s, iv)) {
        return iv;
      }
      double dv = 0.0;
      if (parse_number(s, dv)) {
        return dv;
      }
      // Number syntax out of double's range ("1e999"): a number, rejected as not finite.
      if (s.find_first_of("0123456789") != std::string::npos &&
          s.find_first_not_of("0123456789+-.eE") == std::string::npos) {
        return std::numeric_limits<double>::infinity();
      }
      return s;
    }
    default:
      return nullptr;
  }
}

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

// ROS 2 parameters are scalars or homogeneous arrays: every "x-" user value travels as its JSON
// text, in any map.
void user_values_to_text(J& map) {
  for (auto& [key, v] : map.items()) {
    if (key.rfind("x-", 0) == 0) {
      v = v.dump();
    } else if (v.is_object()) {
      user_values_to_text(v);
    }
  }
}

void user_values_from_text(nlohmann::json& map, const std::string& path) {
  for (auto& [key, v] : map.items()) {
    const std::string sub = path.empty() ? key : path + "." + key;
    if (key.rfind("x-", 0) == 0) {
      if (!v.is_string()) {
        throw InputError("", "key " + sub, "expected the user value's JSON text as a string");
      }
      try {
        v = nlohmann::json::parse(v.get<std::string>());
      } catch (const nlohmann::json::exception&) {
        throw InputError("", "key " + sub, "expected the user value's JSON text");
      }
    } else if (v.is_object()) {
      user_values_from_text(v, sub);
    }
  }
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

// A ROS 2 parameter file: a one-key map (the node) whose value holds ros__parameters.
bool ros2_parameters(const YAML::Node& root, YAML::Node& parameters) {
  if (root.size() != 1 || !root.begin()->first.IsScalar()) {
    return false;
  }
  const YAML::Node node = root.begin()->second;
  if (!node.IsMap() || !node["ros__parameters"]) {
    return false;
  }
  parameters = node["ros__parameters"];
  return true;
}

std::string emitted(const J& doc) {
  YAML::Emitter out;
  emit_yaml(out, doc);
  return std::string(out.c_str()) + "\n";
}

}  // namespace

std::string format_trust_yaml(const TrustTable& t) {
  return emitted(without_nulls(table_to_json(t)));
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
  J doc = J::object();
  doc[node_name]["ros__parameters"] = params;
  return emitted(doc);
}

TrustTable parse_trust_yaml(std::string_view text, const std::string& source) {
  // yaml-cpp builds and yaml_to_json walks the tree recursively: bounded first, as JSON is.
  check_yaml_nesting(text, source);
  YAML::Node node;
  try {
    node = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "expected valid YAML (" + e.msg + ")");
  }
  if (!node.IsMap()) {
    throw InputError(source, "line 1", "expected a YAML mapping of the trust table's keys");
  }
  YAML::Node parameters;
  const bool ros2 = ros2_parameters(node, parameters);
  std::map<std::string, int> lines;
  // "key a.b[2]" gains the line of the deepest key path of it that the document recorded.
  auto located = [&](const InputError& e) {
    std::string where = e.where();
    if (where.rfind("key ", 0) == 0) {
      std::string path = where.substr(4);
      while (!path.empty() && !lines.count(path)) {
        const auto cut = path.find_last_of(".[");
        path = cut == std::string::npos ? "" : path.substr(0, cut);
      }
      where = "line " + std::to_string(lines.count(path) ? lines[path] : 1) + ", " + where;
    }
    return InputError(source, where, e.expected());
  };
  nlohmann::json doc;
  try {
    doc = yaml_to_json(ros2 ? parameters : node, "", lines);
    if (ros2) {
      if (!doc.is_object()) {
        throw InputError("", "line " + std::to_string(parameters.Mark().line + 1),
                         "expected ros__parameters to be a map of the trust table's keys");
      }
      user_values_from_text(doc, "");
      if (doc.contains("intervals")) {
        doc["intervals"] = intervals_from_columns(doc["intervals"]);
      }
    }
  } catch (const InputError& e) {
    throw located(e);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "expected valid YAML (" + e.msg + ")");
  }
  try {
    return table_from_json(doc, source);
  } catch (const InputError& e) {
    throw located(e);
  }
}

}  // namespace gaittrust::io::detail
