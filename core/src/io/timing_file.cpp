// Timing tables as JSON and CSV (the C++ header is in timing_file_cpp.cpp, the ROS parameter files
// in timing_file_yaml.cpp). Every reader builds the same JSON document and checks it in one place,
// so the formats reject alike.
#include <gaittrust/error.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/text_file.hpp>

#include "text/json_reader.hpp"
#include "text/key_value_line.hpp"
#include "text/text_lines.hpp"
#include "text/tokens.hpp"
#include "io/table_writers.hpp"
#include "timing_document.hpp"

namespace gaittrust::io {

namespace detail {

TimingTable timing_from_json(const nlohmann::json& doc, const std::string& source) {
  detail::ObjectReader root(doc, source, "");
  TimingTable t;
  const std::string format = root.string("format");
  if (format != kTimingFormat) {
    root.fail("format", "expected \"" + std::string(kTimingFormat) + "\", got \"" + format + "\"");
  }
  t.gait = root.string_or("gait", "");
  t.sensor = root.string_or("sensor", "head_camera");
  t.base_cycles_per_s = root.number("base_cycles_per_s");
  t.max_speed_deg_s = root.number("max_speed_deg_s");
  t.cycle_time_s = root.number("cycle_time_s");
  t.trusted_time_share = root.number("trusted_time_share");
  const nlohmann::json& knots = root.get("knots");
  if (!knots.is_array()) {
    root.fail("knots",
              "expected an array of {\"phase\", \"time_s\"}, got " + detail::type_name(knots));
  }
  t.knot_phase.clear();
  t.knot_time_s.clear();
  for (std::size_t k = 0; k < knots.size(); ++k) {
    detail::ObjectReader knot(knots[k], source, "knots[" + std::to_string(k) + "]");
    t.knot_phase.push_back(knot.number("phase"));
    t.knot_time_s.push_back(knot.number("time_s"));
    knot.finish(nullptr);
  }
  root.finish(&t.user_keys);
  validate(t, source);
  return t;
}

}  // namespace detail

namespace {

using J = nlohmann::json;

// The scalar keys after "format", in file order (JSON object order, CSV comment line order).
constexpr const char* kNumberKeys[] = {"base_cycles_per_s", "max_speed_deg_s", "cycle_time_s",
                                       "trusted_time_share"};

double number_of(const TimingTable& t, std::string_view key) {
  if (key == "base_cycles_per_s") return t.base_cycles_per_s;
  if (key == "max_speed_deg_s") return t.max_speed_deg_s;
  if (key == "cycle_time_s") return t.cycle_time_s;
  return t.trusted_time_share;
}

std::string format_json(const TimingTable& t) {
  std::string out = "{\n  \"format\": " + J(std::string(kTimingFormat)).dump();
  out += ",\n  \"gait\": " + J(t.gait).dump();
  out += ",\n  \"sensor\": " + J(t.sensor).dump();
  for (const char* key : kNumberKeys) {
    out += std::string(",\n  \"") + key + "\": " + format_number(number_of(t, key));
  }
  for (const auto& [key, text] : t.user_keys) {
    out += ",\n  " + J(key).dump() + ": " + J::parse(text).dump();
  }
  out += ",\n  \"knots\": [";
  for (std::size_t k = 0; k < t.knot_phase.size(); ++k) {
    out += std::string(k ? ",\n" : "\n") + "    {\"phase\": " + format_number(t.knot_phase[k]) +
           ", \"time_s\": " + format_number(t.knot_time_s[k]) + "}";
  }
  out += "\n  ]\n}\n";
  return out;
}

std::string format_csv(const TimingTable& t) {
  std::string out = "# " + std::string(kTimingFormat);
  out += detail::key_value_item("gait", t.gait);
  out += detail::key_value_item("sensor", t.sensor);
  for (const char* key : kNumberKeys) {
    out += std::string(" ") + key + "=" + format_number(number_of(t, key));
  }
  for (const auto& [key, text] : t.user_keys) {
    out += detail::key_value_item(key, J::parse(text));
  }
  out += "\nphase,time_s\n";
  for (std::size_t k = 0; k < t.knot_phase.size(); ++k) {
    out += format_number(t.knot_phase[k]) + "," + format_number(t.knot_time_s[k]) + "\n";
  }
  return out;
}

TimingTable parse_csv(std::string_view text, const std::string& source) {
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t line_no = 0;
  lines.next(line, line_no);
  std::string head(line);
  if (!head.empty() && head.back() == '\r') {
    head.pop_back();
  }
  J doc;
  doc["format"] = kTimingFormat;
  for (auto& [key, value] :
       detail::parse_key_value_line(head, "# " + std::string(kTimingFormat), source, "line 1")) {
    if (key == "format" || key == "knots") {
      throw InputError(source, "line 1", "expected no " + key + " key in the comment line");
    }
    doc[key] = std::move(value);
  }
  if (!lines.next(line, line_no) || detail::trim(line) != "phase,time_s") {
    throw InputError(source, "line 2", "expected the header 'phase,time_s'");
  }
  J knots = J::array();
  std::vector<std::size_t> knot_line;  // the line of each knot, for messages
  while (lines.next(line, line_no)) {
    const std::string where = "line " + std::to_string(line_no);
    if (detail::trim(line).empty()) {
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string_view::npos || line.find(',', comma + 1) != std::string_view::npos) {
      throw InputError(source, where, "expected two comma-separated numbers: phase,time_s");
    }
    double phase = 0.0, time_s = 0.0;
    if (!detail::parse_finite(detail::trim(line.substr(0, comma)), phase) ||
        !detail::parse_finite(detail::trim(line.substr(comma + 1)), time_s)) {
      throw InputError(
          source, where,
          "expected two finite numbers: phase,time_s, got '" + std::string(line) + "'");
    }
    knots.push_back(J{{"phase", phase}, {"time_s", time_s}});
    knot_line.push_back(line_no);
  }
  doc["knots"] = std::move(knots);
  try {
    return detail::timing_from_json(doc, source);
  } catch (const InputError& e) {
    // Point at the CSV line: a knot's row, or the comment line for the other keys.
    const std::string& where = e.where();
    const auto lb = where.find("knots["), rb = where.find(']');
    if (lb != std::string::npos && rb != std::string::npos) {
      const auto k = std::stoul(where.substr(lb + 6, rb - lb - 6));
      throw InputError(source, "line " + std::to_string(knot_line.at(k)) + ", " + where,
                       e.expected());
    }
    throw InputError(source, "line 1, " + where, e.expected());
  }
}

const detail::TableWriters<TimingTable> kTimingWriters{
    format_json, format_csv, detail::format_timing_yaml, detail::format_timing_cpp,
    detail::format_timing_ros2,
};

}  // namespace

std::string format_timing(const TimingTable& table, TimingFileFormat format,
                          std::string_view ros2_node) {
  return detail::format_table(table, format, ros2_node, kTimingWriters);
}

void write_timing_file(const std::string& path, const TimingTable& table, TimingFileFormat format,
                       std::string_view ros2_node) {
  write_file_atomically(path, format_timing(table, format, ros2_node));
}

TimingTable parse_timing(std::string_view text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    throw InputError(source, "line 1",
                     "expected a timing table (JSON, CSV or YAML), got an empty file");
  }
  if (text[first] == '{') {
    return detail::timing_from_json(detail::parse_json(text, source), source);
  }
  if (text.rfind("# " + std::string(kTimingFormat), 0) == 0) {
    return parse_csv(text, source);
  }
  return detail::parse_timing_yaml(text, source);
}

TimingTable read_timing_file(const std::string& path) {
  return parse_timing(read_text_file(path, kTableMaxBytes), path);
}

}  // namespace gaittrust::io
