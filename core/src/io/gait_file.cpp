#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/gait_file.hpp>

#include "json_reader.hpp"

namespace gaittrust::io {

namespace {

using detail::ObjectReader;

int checked_int(ObjectReader& r, const std::string& key, long long fallback, long long lo,
                long long hi) {
  const long long v = r.integer_or(key, fallback);
  if (v < lo || v > hi) {
    r.fail(key, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                    ", got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

Wave read_wave(ObjectReader r, std::map<std::string, std::string>* user_keys) {
  Wave w;
  w.offset_rad = r.number_or("offset_rad", 0.0);
  w.amplitude_rad = r.number_or("amplitude_rad", 0.0);
  w.amplitude_slope_rad = r.number_or("amplitude_slope_rad", 0.0);
  const bool rad = r.has("spatial_freq_rad"), cycles = r.has("spatial_freq_cycles");
  if (rad && cycles) {
    r.fail("spatial_freq_cycles", "expected spatial_freq_rad or spatial_freq_cycles, not both");
  }
  if (rad) {
    w.spatial_freq_rad = r.number("spatial_freq_rad");
  }
  if (cycles) {
    w.spatial_freq_rad = 2.0 * std::numbers::pi * r.number("spatial_freq_cycles");
  }
  w.temporal_multiplier = checked_int(r, "temporal_multiplier", 1, 1, kMaxTemporalMultiplier);
  r.finish(user_keys);
  return w;
}

}  // namespace

Gait parse_gait(std::string_view text, const std::string& source) {
  const nlohmann::json doc = detail::parse_json(text, source);
  ObjectReader root(doc, source, "");
  Gait g;
  const std::string format = root.string("format");
  if (format != kGaitFormat) {
    root.fail("format", "expected \"" + std::string(kGaitFormat) + "\", got \"" + format + "\"");
  }
  g.name = root.string_or("name", "");
  g.description = root.string_or("description", "");
  {
    ObjectReader robot = root.object("robot");
    if (!robot.has("joints")) {
      robot.fail("joints", "expected this key, it is missing");
    }
    g.robot.joints = checked_int(robot, "joints", 0, kMinJoints, kMaxJoints);
    g.robot.module_length_m = robot.number_or("module_length_m", g.robot.module_length_m);
    const std::string first = robot.string_or("first_joint", "lateral");
    if (first == "lateral") {
      g.robot.first_joint = WaveKind::lateral;
    } else if (first == "dorsal") {
      g.robot.first_joint = WaveKind::dorsal;
    } else {
      robot.fail("first_joint", "expected \"lateral\" or \"dorsal\", got \"" + first + "\"");
    }
    if (robot.has("camera_mount")) {
      ObjectReader mount = robot.object("camera_mount");
      g.robot.camera_mount.pitch_deg = mount.number_or("pitch_deg", 0.0);
      g.robot.camera_mount.yaw_deg = mount.number_or("yaw_deg", 0.0);
      mount.finish(&g.user_keys);
    }
    robot.finish(&g.user_keys);
  }
  g.lateral = read_wave(root.object("lateral"), &g.user_keys);
  g.dorsal = read_wave(root.object("dorsal"), &g.user_keys);
  g.dorsal_phase_shift_rad = root.number_or("dorsal_phase_shift_rad", 0.0);
  g.temporal_freq_rad_s = root.number_or("temporal_freq_rad_s", g.temporal_freq_rad_s);
  root.finish(&g.user_keys);
  validate(g, source);
  return g;
}

Gait read_gait_file(const std::string& path) {
  return parse_gait(read_text_file(path, kSmallDocumentMaxBytes), path);
}

std::string format_gait(const Gait& g) {
  using J = nlohmann::ordered_json;
  auto wave = [](const Wave& w) {
    return J{{"offset_rad", w.offset_rad},
             {"amplitude_rad", w.amplitude_rad},
             {"amplitude_slope_rad", w.amplitude_slope_rad},
             {"spatial_freq_rad", w.spatial_freq_rad},
             {"temporal_multiplier", w.temporal_multiplier}};
  };
  J doc;
  doc["format"] = kGaitFormat;
  doc["name"] = g.name;
  doc["description"] = g.description;
  doc["robot"] = J{{"joints", g.robot.joints},
                   {"module_length_m", g.robot.module_length_m},
                   {"first_joint", g.robot.first_joint == WaveKind::lateral ? "lateral" : "dorsal"},
                   {"camera_mount", J{{"pitch_deg", g.robot.camera_mount.pitch_deg},
                                      {"yaw_deg", g.robot.camera_mount.yaw_deg}}}};
  doc["lateral"] = wave(g.lateral);
  doc["dorsal"] = wave(g.dorsal);
  doc["dorsal_phase_shift_rad"] = g.dorsal_phase_shift_rad;
  doc["temporal_freq_rad_s"] = g.temporal_freq_rad_s;
  detail::insert_user_keys(doc, g.user_keys);
  return doc.dump(2) + "\n";
}

void write_gait_file(const std::string& path, const Gait& gait) {
  write_file_atomically(path, format_gait(gait));
}

}  // namespace gaittrust::io
