// YAML documents of our tables: emitted for ROS 1's rosparam, read from it or from a ROS 2
// parameter file (yaml_document.hpp).
#include "yaml_document.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <gaittrust/io/number_format.hpp>
#include <limits>

#include "json_reader.hpp"
#include "nesting_limit.hpp"
#include "tokens.hpp"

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

}  // namespace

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

std::string format_yaml_document(const J& doc) {
  YAML::Emitter out;
  emit_yaml(out, doc);
  return std::string(out.c_str()) + "\n";
}

J ros2_parameter_file(const std::string& node_name, J params) {
  J doc = J::object();
  doc[node_name]["ros__parameters"] = std::move(params);
  return doc;
}

InputError YamlDocument::located(const InputError& e) const {
  std::string where = e.where();
  if (where.rfind("key ", 0) == 0) {
    std::string path = where.substr(4);
    while (!path.empty() && !lines.count(path)) {
      const auto cut = path.find_last_of(".[");
      path = cut == std::string::npos ? "" : path.substr(0, cut);
    }
    const auto it = lines.find(path);
    where = "line " + std::to_string(it != lines.end() ? it->second : 1) + ", " + where;
  }
  return InputError(source, where, e.expected());
}

YamlDocument parse_yaml_document(std::string_view text, const std::string& source,
                                 const std::string& what) {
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
    throw InputError(source, "line 1", "expected a YAML mapping of " + what);
  }
  YamlDocument y;
  y.source = source;
  YAML::Node parameters;
  y.ros2 = ros2_parameters(node, parameters);
  try {
    y.doc = yaml_to_json(y.ros2 ? parameters : node, "", y.lines);
    if (y.ros2) {
      if (!y.doc.is_object()) {
        throw InputError("", "line " + std::to_string(parameters.Mark().line + 1),
                         "expected ros__parameters to be a map of " + what);
      }
      user_values_from_text(y.doc, "");
    }
  } catch (const InputError& e) {
    throw y.located(e);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "expected valid YAML (" + e.msg + ")");
  }
  return y;
}

}  // namespace gaittrust::io::detail
