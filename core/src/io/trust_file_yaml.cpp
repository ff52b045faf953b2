// The YAML trust table: the document model as a YAML mapping.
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
    out << YAML::Value << format_number(v.get<double>());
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

}  // namespace

std::string format_trust_yaml(const TrustTable& t) {
  YAML::Emitter out;
  emit_yaml(out, table_to_json(t));
  return std::string(out.c_str()) + "\n";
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
  std::map<std::string, int> lines;
  nlohmann::json doc;
  try {
    doc = yaml_to_json(node, "", lines);
  } catch (const InputError& e) {
    throw e.with_source(source);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "expected valid YAML (" + e.msg + ")");
  }
  try {
    return table_from_json(doc, source);
  } catch (const InputError& e) {
    std::string where = e.where();
    if (where.rfind("key ", 0) == 0) {
      // The deepest recorded key path that the message names gives the line.
      std::string path = where.substr(4);
      while (!path.empty() && !lines.count(path)) {
        const auto cut = path.find_last_of(".[");
        path = cut == std::string::npos ? "" : path.substr(0, cut);
      }
      where = "line " + std::to_string(lines.count(path) ? lines[path] : 1) + ", " + where;
    }
    throw InputError(source, where, e.expected());
  }
}

}  // namespace gaittrust::io::detail
