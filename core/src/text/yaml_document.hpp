#pragma once
// YAML documents of our tables (internal), shared by the trust and timing formats: the JSON model
// emitted so that ROS 1's rosparam loads it (no nulls are written by the callers; reals carry a
// decimal point), and read back from either that shape or a ROS 2 parameter file (a lone node key
// over ros__parameters), with the line of every key path for messages.
#include <cstddef>
#include <gaittrust/error.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io::detail {

// Block maps, flow sequences of scalars, block sequences of maps; reals through format_real,
// strings double-quoted. Ends with a newline.
std::string format_yaml_document(const nlohmann::ordered_json& doc);

// A ROS 2 parameter file: {node_name: {ros__parameters: params}}.
nlohmann::ordered_json ros2_parameter_file(const std::string& node_name,
                                           nlohmann::ordered_json params);

// ROS 2 parameters are scalars or homogeneous arrays: every "x-" user value travels as its JSON
// text, in any map (and is parsed back on reading).
void user_values_to_text(nlohmann::ordered_json& map);
void user_values_from_text(nlohmann::json& map, const std::string& path);

struct YamlDocument {
  nlohmann::json doc;  // the table's keys (under ros__parameters for a ROS 2 file)
  bool ros2 = false;
  std::string source;
  std::map<std::string, int> lines;  // key path ("a.b[2]") -> line
  // "key a.b[2]" gains the line of the deepest key path of it that the document recorded.
  InputError located(const InputError& e) const;
};

// What aliases may repeat: at most this many aliases in a document, together copying at most
// this many nodes and bytes of keys and scalars (a few hundred bytes of anchors referencing
// anchors would otherwise expand into gigabytes).
inline constexpr std::size_t kMaxYamlAliases = 10000;
inline constexpr std::size_t kMaxYamlAliasExpansion = 1000000;

// One YAML document (text after it is an error), bounded nesting and aliases, valid YAML, a mapping
// (`what` names its keys in the message), UTF-8 keys and strings, each key once; a ROS 2 file's
// user values parsed back. Errors name source and line.
YamlDocument parse_yaml_document(std::string_view text, const std::string& source,
                                 const std::string& what);

}  // namespace gaittrust::io::detail
