#pragma once
// The timing table's formats around one document model (internal): every reader builds the JSON
// document of formats.md and hands it to timing_from_json, so every format checks alike.
#include <gaittrust/timing/timing_table.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io::detail {

// Strict: unknown keys (other than "x-" user keys) and broken knots are InputError naming the key
// path; the result is validated.
TimingTable timing_from_json(const nlohmann::json& doc, const std::string& source);

// YAML that ROS 1's rosparam loads (reals with a decimal point, the knots a list of maps), and a
// ROS 2 parameter file (the knots as two double arrays `knots.phase`, `knots.time_s`).
std::string format_timing_yaml(const TimingTable& table);
std::string format_timing_ros2(const TimingTable& table, const std::string& node_name);
// Reads both YAML shapes, told apart by a lone node key over ros__parameters.
TimingTable parse_timing_yaml(std::string_view text, const std::string& source);

// A self-contained C++ header for robot controllers (write only).
std::string format_timing_cpp(const TimingTable& table);

}  // namespace gaittrust::io::detail
