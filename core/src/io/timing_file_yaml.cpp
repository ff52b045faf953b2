// Timing tables as ROS parameters: the document model as YAML that ROS 1's rosparam loads, and
// reshaped into a ROS 2 parameter file (flat, homogeneous arrays, no lists of maps).
#include <gaittrust/error.hpp>
#include <gaittrust/io/timing_file.hpp>

#include "text/json_reader.hpp"
#include "text/yaml_document.hpp"
#include "timing_document.hpp"

namespace gaittrust::io::detail {

using J = nlohmann::ordered_json;

namespace {

// The model (formats.md) with every real a double, so the emitter writes a decimal point.
J timing_to_json(const TimingTable& t) {
  J doc;
  doc["format"] = kTimingFormat;
  doc["gait"] = t.gait;
  doc["sensor"] = t.sensor;
  doc["base_cycles_per_s"] = t.base_cycles_per_s;
  doc["max_speed_deg_s"] = t.max_speed_deg_s;
  doc["cycle_time_s"] = t.cycle_time_s;
  doc["trusted_time_share"] = t.trusted_time_share;
  insert_user_keys(doc, t.user_keys);
  J knots = J::array();
  for (std::size_t k = 0; k < t.knot_phase.size(); ++k) {
    knots.push_back(J{{"phase", t.knot_phase[k]}, {"time_s", t.knot_time_s[k]}});
  }
  doc["knots"] = std::move(knots);
  return doc;
}

// knots: {phase: [...], time_s: [...]} back to the model's list of {phase, time_s}.
nlohmann::json knots_from_columns(const nlohmann::json& columns) {
  if (!columns.is_object()) {
    throw InputError("", "key knots",
                     "expected a map of phase and time_s, got " + type_name(columns));
  }
  for (const auto& [key, v] : columns.items()) {
    if (key != "phase" && key != "time_s") {
      throw InputError("", "key knots." + key, "expected phase or time_s");
    }
  }
  for (const char* name : {"phase", "time_s"}) {
    if (!columns.contains(name) || !columns[name].is_array()) {
      throw InputError("", std::string("key knots.") + name, "expected an array of numbers");
    }
  }
  const auto& phase = columns["phase"];
  const auto& time_s = columns["time_s"];
  if (phase.size() != time_s.size()) {
    throw InputError("", "key knots.time_s",
                     "expected as many values as knots.phase (" + std::to_string(phase.size()) +
                         "), got " + std::to_string(time_s.size()));
  }
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < phase.size(); ++k) {
    list.push_back({{"phase", phase[k]}, {"time_s", time_s[k]}});
  }
  return list;
}

}  // namespace

std::string format_timing_yaml(const TimingTable& t) {
  return format_yaml_document(timing_to_json(t));
}

std::string format_timing_ros2(const TimingTable& t, const std::string& node_name) {
  J params = timing_to_json(t);
  user_values_to_text(params);
  params["knots"] = J{{"phase", t.knot_phase}, {"time_s", t.knot_time_s}};
  return format_yaml_document(ros2_parameter_file(node_name, std::move(params)));
}

TimingTable parse_timing_yaml(std::string_view text, const std::string& source) {
  YamlDocument y = parse_yaml_document(text, source, "the timing table's keys");
  try {
    if (y.ros2 && y.doc.contains("knots")) {
      y.doc["knots"] = knots_from_columns(y.doc["knots"]);
    }
    return timing_from_json(y.doc, source);
  } catch (const InputError& e) {
    throw y.located(e);
  }
}

}  // namespace gaittrust::io::detail
