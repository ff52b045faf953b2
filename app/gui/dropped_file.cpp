#include "gui/dropped_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <nlohmann/json.hpp>
#include <string_view>

namespace gaittrust::gui {

namespace {

constexpr const char* kKinds =
    "a gait file, a session, a trust table, a curve CSV, a phase log, a TUM or KITTI trajectory, "
    "KITTI times (one time per row), a g2o graph, a URDF robot, a joint log or a simulation folder";

constexpr std::size_t kHeadBytes = 64 * 1024;

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// The file's first bytes, enough to tell the formats apart without reading a large trajectory.
std::string head_of(const std::string& path, std::size_t max_bytes) {
  return io::read_file_head(path, max_bytes);
}

// The first line that is not blank or a '#' comment.
std::string_view first_data_line(std::string_view text) {
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    const auto start = line.find_first_not_of(" \t\r");
    if (start != std::string_view::npos && line[start] != '#') {
      return line.substr(start);
    }
    if (nl == std::string_view::npos) {
      break;
    }
    text.remove_prefix(nl + 1);
  }
  return {};
}

// KITTI's times.txt: every data line one number, the numbers strictly increasing (the replay's
// stamps reader takes the same rows). No trajectory or graph has a single column.
bool looks_like_times(std::string_view text) {
  std::size_t rows = 0;
  double last = 0.0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    if (nl == std::string_view::npos) {
      break;  // a last line the head may have cut: not judged
    }
    const std::string line(text.substr(0, nl));
    text.remove_prefix(nl + 1);
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') {
      continue;
    }
    char* end = nullptr;
    const double t = std::strtod(line.c_str() + start, &end);
    if (end == line.c_str() + start ||
        line.find_first_not_of(" \t\r", end - line.c_str()) != std::string::npos) {
      return false;
    }
    if (!std::isfinite(t) || (rows > 0 && !(t > last))) {
      return false;
    }
    last = t;
    ++rows;
  }
  return rows > 0;
}

DroppedKind json_kind(const std::string& path) {
  const std::string text = io::read_text_file(path, io::kTableMaxBytes);
  const auto doc = nlohmann::json::parse(text, nullptr, false);
  std::string format;
  if (doc.is_object() && doc.contains("format") && doc["format"].is_string()) {
    format = doc["format"].get<std::string>();
  }
  if (format == io::kSessionFormat || (format.empty() && ends_with(path, ".session.json"))) {
    return DroppedKind::session;
  }
  if (format == io::kTrustFormat || (format.empty() && ends_with(path, ".trust.json"))) {
    return DroppedKind::trust_table;
  }
  if (format == "gaittrust.gait/1" || format.empty()) {
    // A gait file, or JSON that is not: the gait reader says where and what it expected.
    return DroppedKind::gait;
  }
  throw InputError(path, "key format",
                   "expected a gait file, a session or a trust table, got \"" + format + "\"");
}

// A joint log: comma-separated (TUM and KITTI trajectories are not), and its complete lines read
// by the joint-log reader with its default column rules (angles plus one time column).
bool looks_like_joint_log(const std::string& head, std::string_view first,
                          const std::string& path) {
  if (first.find(',') == std::string_view::npos) {
    return false;
  }
  const auto last_nl = head.rfind('\n');
  const std::string lines = last_nl == std::string::npos ? head : head.substr(0, last_nl + 1);
  try {
    return io::parse_joint_log(lines, path, {}).joints >= 2;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

DroppedKind classify_dropped_file(const std::string& path) {
  if (is_simulation_folder(path)) {
    return DroppedKind::replay_folder;  // the replay loader's own test (io/replay_inputs.hpp)
  }
  std::string head = head_of(path, kHeadBytes);
  if (head.find('\0') != std::string::npos) {
    throw InputError(path, "", std::string("expected a text file: ") + kKinds);
  }
  if (std::string_view(head).substr(0, 3) == "\xEF\xBB\xBF") {
    head.erase(0, 3);
  }
  const std::string_view first = first_data_line(head);
  if (!first.empty() && first[0] == '{') {
    return json_kind(path);
  }
  if (!first.empty() && first[0] == '<' && head.find("<robot") != std::string::npos) {
    return DroppedKind::robot;  // the URDF reader says what else is wrong with it
  }
  if (head.find(io::kTrustFormat) != std::string::npos) {
    return DroppedKind::trust_table;  // CSV's comment line, YAML's or ROS 2's format key
  }
  if (head.rfind("# " + std::string(io::kCurveFormat), 0) == 0 ||
      first.rfind("phase,deviation_deg,angular_speed_deg_s", 0) == 0) {
    return DroppedKind::curve_csv;  // the recorded curve's comment line, or either header
  }
  if (first.rfind("timestamp_s", 0) == 0 && first.find("phase") != std::string_view::npos) {
    return DroppedKind::phase_log;
  }
  if (looks_like_joint_log(head, first, path)) {
    return DroppedKind::joint_log;
  }
  // Read whole (shorter than the head): its last line is complete even without a newline.
  const bool whole = head.size() < kHeadBytes && !head.empty() && head.back() != '\n';
  if (looks_like_times(whole ? head + '\n' : head)) {
    return DroppedKind::replay_stamps;
  }
  if (io::looks_like_g2o(head)) {
    return DroppedKind::replay_input;
  }
  // A trajectory: its first complete lines must read as TUM or KITTI.
  const auto last_nl = head.rfind('\n');
  const std::string lines = last_nl == std::string::npos ? head : head.substr(0, last_nl + 1);
  try {
    io::parse_trajectory(lines, path);
  } catch (const InputError& e) {
    throw InputError(
        path, e.where(),
        std::string("expected ") + kKinds + " (read as a trajectory: " + e.expected() + ")");
  }
  return DroppedKind::replay_input;
}

}  // namespace gaittrust::gui
