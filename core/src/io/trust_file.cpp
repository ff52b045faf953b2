// The trust file's public entry points: the format by name or extension, and each format's writer
// and reader (trust_document.hpp holds the model they share; one file per format).
#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/text/atomic_file.hpp>

#include "text/json_reader.hpp"
#include "trust_document.hpp"

namespace gaittrust::io {

TrustFileFormat parse_trust_file_format(std::string_view name, const std::string& source) {
  if (name == "json") {
    return TrustFileFormat::json;
  }
  if (name == "csv") {
    return TrustFileFormat::csv;
  }
  if (name == "yaml") {
    return TrustFileFormat::yaml;
  }
  if (name == "cpp") {
    return TrustFileFormat::cpp;
  }
  if (name == "ros2") {
    return TrustFileFormat::ros2;
  }
  throw InputError(source, "",
                   "expected json, csv, yaml, ros2 or cpp, got '" + std::string(name) + "'");
}

TrustFileFormat trust_file_format_for_path(std::string_view path) {
  auto ends = [&](std::string_view ext) {
    return path.size() >= ext.size() && path.substr(path.size() - ext.size()) == ext;
  };
  if (ends(".csv")) {
    return TrustFileFormat::csv;
  }
  if (ends(".yaml") || ends(".yml")) {
    return TrustFileFormat::yaml;
  }
  if (ends(".hpp") || ends(".h")) {
    return TrustFileFormat::cpp;
  }
  return TrustFileFormat::json;
}

bool valid_ros2_node_name(std::string_view name) {
  if (name == "/**") {
    return true;
  }
  if (!name.empty() && name.front() == '/') {
    name.remove_prefix(1);
  }
  bool token_start = true;
  for (const char c : name) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (c == '/') {
      if (token_start) {
        return false;
      }
      token_start = true;
    } else if (letter || (digit && !token_start)) {
      token_start = false;
    } else {
      return false;
    }
  }
  return !token_start;
}

std::string format_trust(const TrustTable& table, TrustFileFormat format,
                         std::string_view ros2_node) {
  switch (format) {
    case TrustFileFormat::json:
      return detail::table_to_json(table).dump(2) + "\n";
    case TrustFileFormat::csv:
      return detail::format_trust_csv(table);
    case TrustFileFormat::yaml:
      return detail::format_trust_yaml(table);
    case TrustFileFormat::cpp:
      return detail::format_trust_cpp(table);
    case TrustFileFormat::ros2:
      if (!valid_ros2_node_name(ros2_node)) {
        throw InputError("ROS 2 node name", "",
                         "expected a ROS 2 node name ([/namespace/]name of letters, digits and "
                         "'_', not starting with a digit, or /**), got '" +
                             std::string(ros2_node) + "'");
      }
      return detail::format_trust_ros2(table, std::string(ros2_node));
  }
  return {};
}

void write_trust_file(const std::string& path, const TrustTable& table, TrustFileFormat format,
                      std::string_view ros2_node) {
  write_file_atomically(path, format_trust(table, format, ros2_node));
}

TrustTable parse_trust(std::string_view text, const std::string& source) {
  text = checked_text(text, source);  // a byte-order mark would pass for YAML
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    throw InputError(source, "line 1",
                     "expected a trust table (JSON, CSV or YAML), got an empty file");
  }
  if (text[first] == '{') {
    return detail::table_from_json(detail::parse_json(text, source), source);
  }
  if (text.substr(first).rfind("# " + std::string(kTrustFormat), 0) == 0) {
    return detail::parse_trust_csv(text, source);
  }
  return detail::parse_trust_yaml(text, source);
}

TrustTable read_trust_file(const std::string& path) {
  return parse_trust(read_text_file(path), path);
}

}  // namespace gaittrust::io
