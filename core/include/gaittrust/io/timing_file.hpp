#pragma once
// Timing tables (formats.md, gaittrust.timing/1): JSON, CSV, YAML (a ROS 1 parameter file), a ROS 2
// parameter file, and a C++ header for robot controllers. Every number is written in its shortest
// round-trip form, so a table read back is equal to the one written.
#include <gaittrust/io/table_file.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::string_view kTimingFormat = "gaittrust.timing/1";

// The formats of every table file (table_file.hpp: by name, by extension).
using TimingFileFormat = TableFileFormat;

// The ROS 2 parameter file's node name unless one is given.
inline constexpr std::string_view kDefaultTimingRos2Node = "gaittrust_timing";

// `ros2_node` names the ROS 2 file's node (a valid ROS 2 node name, valid_ros2_node_name in
// table_file.hpp); the other formats ignore it.
std::string format_timing(const TimingTable& table, TimingFileFormat format,
                          std::string_view ros2_node = kDefaultTimingRos2Node);
void write_timing_file(const std::string& path, const TimingTable& table, TimingFileFormat format,
                       std::string_view ros2_node = kDefaultTimingRos2Node);

// Reads JSON, CSV or YAML, ROS 2 parameter files too (by content: '{' starts JSON, the
// "# gaittrust.timing/1" line CSV, else YAML). Strict:
// unknown keys other than "x-" ones, bad numbers and broken knots are InputError naming the
// source and the line or key.
TimingTable parse_timing(std::string_view text, const std::string& source);
TimingTable read_timing_file(const std::string& path);

}  // namespace gaittrust::io
