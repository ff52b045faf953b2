// The formats trust and timing tables share: by name, by extension, and the ROS 2 node name.
#include <gaittrust/error.hpp>
#include <gaittrust/io/table_file.hpp>

#include "io/table_writers.hpp"

namespace gaittrust::io {

TableFileFormat parse_table_file_format(std::string_view name, const std::string& source) {
  if (name == "json") {
    return TableFileFormat::json;
  }
  if (name == "csv") {
    return TableFileFormat::csv;
  }
  if (name == "yaml") {
    return TableFileFormat::yaml;
  }
  if (name == "cpp") {
    return TableFileFormat::cpp;
  }
  if (name == "ros2") {
    return TableFileFormat::ros2;
  }
  throw InputError(source, "",
                   "expected json, csv, yaml, ros2 or cpp, got '" + std::string(name) + "'");
}

TableFileFormat table_file_format_for_path(std::string_view path) {
  auto ends = [&](std::string_view ext) {
    return path.size() >= ext.size() && path.substr(path.size() - ext.size()) == ext;
  };
  if (ends(".csv")) {
    return TableFileFormat::csv;
  }
  if (ends(".yaml") || ends(".yml")) {
    return TableFileFormat::yaml;
  }
  if (ends(".hpp") || ends(".h")) {
    return TableFileFormat::cpp;
  }
  return TableFileFormat::json;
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

namespace detail {

void check_ros2_node_name(std::string_view name) {
  if (!valid_ros2_node_name(name)) {
    throw InputError("ROS 2 node name", "",
                     "expected a ROS 2 node name ([/namespace/]name of letters, digits and "
                     "'_', not starting with a digit, or /**), got '" +
                         std::string(name) + "'");
  }
}

}  // namespace detail

}  // namespace gaittrust::io
