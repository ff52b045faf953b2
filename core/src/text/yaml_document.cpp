// YAML documents of our tables: emitted for ROS 1's rosparam, read from it or from a ROS 2
// parameter file (yaml_document.hpp).
#include "yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <gaittrust/text/number_format.hpp>
#include <limits>
#include <sstream>
#include <vector>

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
nlohmann::json scalar_to_json(const std::string& s, const std::string& tag, int line) {
  if (!valid_utf8(s)) {
    throw InputError("", "line " + std::to_string(line), "expected UTF-8 text");
  }
  if (tag == "!") {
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
  if (s == ".nan" || s == ".NaN" || s == ".inf" || s == "-.inf" || s == ".Inf" || s == "-.Inf") {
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

// Builds the JSON model from yaml-cpp's parser events, without a recursive walk and without
// yaml-cpp's node graph. An alias is a copy of its anchor's value: what aliases repeat is counted
// (kMaxYamlAliases, kMaxYamlAliasExpansion) before it is copied, so a few hundred bytes of
// anchors referencing anchors cannot grow into gigabytes, and a node that aliases itself (or an
// enclosing node) is an error rather than a cycle.
class JsonBuilder : public YAML::EventHandler {
 public:
  explicit JsonBuilder(std::map<std::string, int>& lines) : lines_(lines) {}

  nlohmann::json root;
  int documents = 0;
  int second_document_line = 0;

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) {
      second_document_line = mark.line + 1;
    }
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (expecting_key()) {
      bad_key(mark);
    }
    Frame f = child(mark, anchor);
    complete(std::move(f));
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const int line = mark.line + 1;
    if (expecting_key()) {
      bad_key(mark);
    }
    if (anchor >= anchors_.size() || !anchors_[anchor].complete) {
      throw InputError("", "line " + std::to_string(line),
                       "expected an alias to a node that ends before it (it contains the alias)");
    }
    const Anchor& a = anchors_[anchor];
    if (++aliases_ > kMaxYamlAliases) {
      throw InputError("", "line " + std::to_string(line),
                       "expected at most " + std::to_string(kMaxYamlAliases) + " aliases");
    }
    expanded_ += a.size;
    if (expanded_ > kMaxYamlAliasExpansion) {
      throw InputError("", "line " + std::to_string(line),
                       "expected aliases to repeat at most " +
                           std::to_string(kMaxYamlAliasExpansion) +
                           " nodes and bytes of text in all");
    }
    if (stack_.size() + a.height > kMaxNestingDepth) {
      throw InputError("", "line " + std::to_string(line),
                       "expected arrays and objects nested at most " +
                           std::to_string(kMaxNestingDepth) + " deep (with aliases expanded)");
    }
    Frame f = child(mark, 0);
    f.value = a.value;
    f.size = a.size;
    f.height = a.height;
    complete(std::move(f));
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    if (expecting_key()) {
      Frame& map = stack_.back();
      const int line = mark.line + 1;
      if (!valid_utf8(value)) {
        throw InputError("", "line " + std::to_string(line), "expected UTF-8 text");
      }
      const std::string sub = map.path.empty() ? value : map.path + "." + value;
      if (map.value.contains(value)) {
        throw InputError("", "line " + std::to_string(line) + ", key " + sub,
                         "expected each key once, got a duplicate");
      }
      if (anchor != YAML::NullAnchor) {
        throw InputError("", "line " + std::to_string(line), "expected a plain key");
      }
      map.key = value;
      map.has_key = true;
      map.size += value.size();
      return;
    }
    Frame f = child(mark, anchor);
    f.value = scalar_to_json(value, tag, mark.line + 1);
    f.size += value.size();
    complete(std::move(f));
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    if (expecting_key()) {
      bad_key(mark);
    }
    Frame f = child(mark, anchor);
    f.value = nlohmann::json::array();
    stack_.push_back(std::move(f));
  }
  void OnSequenceEnd() override { end_collection(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    if (expecting_key()) {
      bad_key(mark);
    }
    Frame f = child(mark, anchor);
    f.value = nlohmann::json::object();
    f.map = true;
    stack_.push_back(std::move(f));
  }
  void OnMapEnd() override { end_collection(); }

 private:
  struct Frame {
    nlohmann::json value;
    std::string path;
    YAML::anchor_t anchor = YAML::NullAnchor;
    std::size_t size = 1;    // nodes and bytes of text, aliases expanded
    std::size_t height = 0;  // collections nested in it, itself included
    bool map = false;
    bool has_key = false;
    std::string key;
  };
  struct Anchor {
    nlohmann::json value;
    std::size_t size = 0, height = 0;
    bool complete = false;
  };

  bool expecting_key() const {
    return !stack_.empty() && stack_.back().map && !stack_.back().has_key;
  }

  // Only plain scalar keys: "? [a, b]" (a complex key) or "? " (a null key) is not a name.
  [[noreturn]] static void bad_key(const YAML::Mark& mark) {
    throw InputError("", "line " + std::to_string(mark.line + 1), "expected a plain key");
  }

  // A new node at the current place: its key path, and its line recorded for messages.
  Frame child(const YAML::Mark& mark, YAML::anchor_t anchor) {
    Frame f;
    if (!stack_.empty()) {
      const Frame& parent = stack_.back();
      f.path = parent.map ? (parent.path.empty() ? parent.key : parent.path + "." + parent.key)
                          : parent.path + "[" + std::to_string(parent.value.size()) + "]";
    }
    lines_[f.path] = mark.line + 1;
    f.anchor = anchor;
    if (anchor != YAML::NullAnchor) {
      if (anchors_.size() <= anchor) {
        anchors_.resize(anchor + 1);
      }
      anchors_[anchor].complete = false;  // a redefined anchor is not complete until it ends
    }
    return f;
  }

  void end_collection() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    f.height += 1;
    complete(std::move(f));
  }

  // A finished node: kept for its aliases if anchored, then placed into its parent.
  void complete(Frame f) {
    if (f.anchor != YAML::NullAnchor) {
      Anchor& a = anchors_[f.anchor];
      a.value = f.value;
      a.size = f.size;
      a.height = f.height;
      a.complete = true;
    }
    if (stack_.empty()) {
      root = std::move(f.value);
      return;
    }
    Frame& parent = stack_.back();
    parent.size += f.size;
    parent.height = std::max(parent.height, f.height);
    if (parent.map) {
      parent.value[parent.key] = std::move(f.value);
      parent.has_key = false;
    } else {
      parent.value.push_back(std::move(f.value));
    }
  }

  std::map<std::string, int>& lines_;
  std::vector<Frame> stack_;
  std::vector<Anchor> anchors_;
  std::size_t aliases_ = 0;
  std::size_t expanded_ = 0;
};

// A ROS 2 parameter file: a one-key map (the node) whose value holds ros__parameters.
bool ros2_parameters(const nlohmann::json& root) {
  if (!root.is_object() || root.size() != 1) {
    return false;
  }
  const nlohmann::json& node = root.begin().value();
  return node.is_object() && node.contains("ros__parameters");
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
  // yaml-cpp's parser recurses: nesting bounded first, as JSON's is.
  check_yaml_nesting(text, source);
  YamlDocument y;
  y.source = source;
  std::map<std::string, int> lines;
  JsonBuilder builder(lines);
  try {
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    parser.HandleNextDocument(builder);
    // Read to the end: a second document (or text after "---" that is no YAML) is an error.
    if (parser.HandleNextDocument(builder) || builder.documents > 1) {
      throw InputError("", "line " + std::to_string(builder.second_document_line),
                       "expected one YAML document, got a second");
    }
  } catch (const InputError& e) {
    throw InputError(source, e.where(), e.expected());
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "expected valid YAML (" + e.msg + ")");
  }
  if (!builder.root.is_object()) {
    throw InputError(source, "line 1", "expected a YAML mapping of " + what);
  }
  y.ros2 = ros2_parameters(builder.root);
  if (!y.ros2) {
    y.doc = std::move(builder.root);
    y.lines = std::move(lines);
    return y;
  }
  // Key paths relative to ros__parameters, as the table's readers name them.
  const std::string prefix = builder.root.begin().key() + ".ros__parameters";
  for (auto& [path, line] : lines) {
    if (path == prefix) {
      y.lines[""] = line;
    } else if (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
               (path[prefix.size()] == '.' || path[prefix.size()] == '[')) {
      y.lines[path.substr(prefix.size() + (path[prefix.size()] == '.' ? 1 : 0))] = line;
    }
  }
  y.doc = std::move(builder.root.begin().value()["ros__parameters"]);
  try {
    if (!y.doc.is_object()) {
      throw InputError("", "line " + std::to_string(y.lines[""]),
                       "expected ros__parameters to be a map of " + what);
    }
    user_values_from_text(y.doc, "");
  } catch (const InputError& e) {
    throw y.located(e);
  }
  return y;
}

}  // namespace gaittrust::io::detail
