#pragma once
// The trust table's document model (internal): the JSON object that every format shares. JSON is
// it verbatim, YAML maps onto it and CSV flattens it into a comment line and rows; each format's
// reader builds this document and hands it to table_from_json, so every format checks alike.
#include <gaittrust/trust/trust.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io::detail {

nlohmann::ordered_json table_to_json(const TrustTable& table);
// Strict: unknown keys (other than "x-" user keys) and out-of-range values are InputError naming
// the key path; the result is validated.
TrustTable table_from_json(const nlohmann::json& doc, const std::string& source);

// The formats around the model, one file each.
std::string format_trust_csv(const TrustTable& table);
TrustTable parse_trust_csv(std::string_view text, const std::string& source);
std::string format_trust_yaml(const TrustTable& table);
// Reads both YAML shapes: the ROS 1 one (format_trust_yaml; older files with `~` nulls too) and
// the ROS 2 parameter file (format_trust_ros2), told apart by a lone node key over ros__parameters.
TrustTable parse_trust_yaml(std::string_view text, const std::string& source);
std::string format_trust_ros2(const TrustTable& table, const std::string& node_name);
// A self-contained C++ header for robot controllers (write only).
std::string format_trust_cpp(const TrustTable& table);

}  // namespace gaittrust::io::detail
