#pragma once
// Trust tables (formats.md): JSON, CSV, YAML (a ROS 1 parameter file), a ROS 2 parameter file,
// and a C++ header for robot controllers.
#include <gaittrust/trust/trust.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::string_view kTrustFormat = "gaittrust.trust/1";

enum class TrustFileFormat { json, csv, yaml, cpp, ros2 };

// The ROS 2 parameter file's node name unless one is given.
inline constexpr std::string_view kDefaultRos2Node = "gaittrust_trust";

// "json", "csv", "yaml", "cpp", "ros2"; throws InputError naming `source` otherwise.
TrustFileFormat parse_trust_file_format(std::string_view name, const std::string& source);
// By extension: .csv, .yaml/.yml, .hpp/.h, else json (ros2 only by name).
TrustFileFormat trust_file_format_for_path(std::string_view path);

// ROS 2 node names: letters, digits and '_', not starting with a digit; an optional namespace of
// such tokens before it ("/robot/gate"); "/**" matches every node.
bool valid_ros2_node_name(std::string_view name);

// `ros2_node` names the ROS 2 file's node (valid ROS 2 node name, optionally with a namespace:
// "[/ns/]name", or "/**" for every node); the other formats ignore it.
std::string format_trust(const TrustTable& table, TrustFileFormat format,
                         std::string_view ros2_node = kDefaultRos2Node);
void write_trust_file(const std::string& path, const TrustTable& table, TrustFileFormat format,
                      std::string_view ros2_node = kDefaultRos2Node);

// Reads JSON, CSV or YAML, ROS 2 parameter files too (by content: '{' starts JSON, '#' or
// "begin"/"phase" CSV, else YAML).
TrustTable parse_trust(std::string_view text, const std::string& source);
TrustTable read_trust_file(const std::string& path);

}  // namespace gaittrust::io
