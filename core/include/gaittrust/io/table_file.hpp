#pragma once
// The file formats trust tables and timing tables share (formats.md): one list of formats, picked
// by name or by the output's extension, and the ROS 2 node name rule. trust_file.hpp and
// timing_file.hpp read and write each kind of table in them.
#include <string>
#include <string_view>

namespace gaittrust::io {

enum class TableFileFormat { json, csv, yaml, cpp, ros2 };

// "json", "csv", "yaml", "cpp", "ros2"; throws InputError naming `source` otherwise.
TableFileFormat parse_table_file_format(std::string_view name, const std::string& source);
// By extension: .csv, .yaml/.yml, .hpp/.h, else json (ros2 only by name).
TableFileFormat table_file_format_for_path(std::string_view path);

// ROS 2 node names: letters, digits and '_', not starting with a digit; an optional namespace of
// such tokens before it ("/robot/gate"); "/**" matches every node.
bool valid_ros2_node_name(std::string_view name);

}  // namespace gaittrust::io
