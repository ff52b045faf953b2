#pragma once
// Trust tables (formats.md): JSON, CSV, YAML (a ROS 1 parameter file), a ROS 2 parameter file,
// and a C++ header for robot controllers.
#include <gaittrust/io/table_file.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::string_view kTrustFormat = "gaittrust.trust/1";

// The formats of every table file (table_file.hpp: by name, by extension).
using TrustFileFormat = TableFileFormat;

// The ROS 2 parameter file's node name unless one is given.
inline constexpr std::string_view kDefaultRos2Node = "gaittrust_trust";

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
