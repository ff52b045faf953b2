#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/text/atomic_file.hpp>

#include "text/json_reader.hpp"

namespace gaittrust::io {

namespace {

using detail::ObjectReader;

// Reads the registry's values of `group` ("robot", "lateral", ...; "" for the top level) that
// object `r` holds; an absent key keeps the gait's value. A second unit of one field
// (spatial_freq_cycles) may stand for the field's key, not beside it.
void read_values(ObjectReader& r, std::string_view group, Gait& g) {
  for (const ParameterDef& p : gait_parameters()) {
    const std::string key(p.field());
    if (p.group() != group || !r.has(key)) {
      continue;
    }
    if (!p.same_field_as.empty()) {
      const std::string other(find_parameter(p.same_field_as)->field());
      if (r.has(other)) {
        r.fail(key, "expected " + other + " or " + key + ", not both");
      }
    }
    if (p.is_integer) {
      // Range-checked before it is narrowed to an int.
      const long long v = r.integer(key);
      if (v < static_cast<long long>(p.valid_min) || v > static_cast<long long>(p.valid_max)) {
        r.fail(key, p.expected() + ", got " + std::to_string(v));
      }
      p.set(g, static_cast<double>(v));
    } else {
      p.set(g, r.number(key));
    }
  }
}

// The registry's stored values of `group`, in registry (file) order.
nlohmann::ordered_json values_json(const Gait& g, std::string_view group) {
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  for (const ParameterDef& p : gait_parameters()) {
    if (p.group() == group && p.same_field_as.empty()) {
      const double v = p.get(g);
      o[std::string(p.field())] = p.is_integer ? nlohmann::ordered_json(static_cast<long long>(v))
                                               : nlohmann::ordered_json(v);
    }
  }
  return o;
}

// A list of numbers (robot.joint_signs, robot.joint_offsets_rad), at most kMaxJoints long.
std::vector<double> number_list(ObjectReader& r, const std::string& key) {
  const nlohmann::json& v = r.get(key);
  if (!v.is_array() || v.size() > static_cast<std::size_t>(kMaxJoints)) {
    r.fail(key, "expected an array of at most " + std::to_string(kMaxJoints) + " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
      r.fail(key + "[" + std::to_string(i) + "]", "expected a finite number");
    }
    out.push_back(v[i].get<double>());
  }
  return out;
}

// The robot's URDF keys (conventions.md 18); the camera axis and signs are checked here, the link
// names and lengths when the URDF is read.
void read_robot_source(ObjectReader& robot, int joints, RobotSource& s) {
  s.urdf = robot.string_or("urdf", "");
  s.head_link = robot.string_or("head_link", "");
  s.tip_link = robot.string_or("tip_link", "");
  s.camera_link = robot.string_or("camera_link", "");
  s.camera_axis = robot.string_or("camera_axis", "");
  CameraAxis axis;
  if (!s.camera_axis.empty() && !parse_camera_axis(s.camera_axis, &axis)) {
    robot.fail("camera_axis", "expected \"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\", got \"" +
                                  s.camera_axis + "\"");
  }
  if (robot.has("joint_signs")) {
    s.joint_signs = number_list(robot, "joint_signs");
    for (std::size_t i = 0; i < s.joint_signs.size(); ++i) {
      if (s.joint_signs[i] != 1.0 && s.joint_signs[i] != -1.0) {
        robot.fail("joint_signs[" + std::to_string(i) + "]", "expected 1 or -1");
      }
    }
  }
  if (robot.has("joint_offsets_rad")) {
    s.joint_offsets_rad = number_list(robot, "joint_offsets_rad");
  }
  const bool options = !s.head_link.empty() || !s.tip_link.empty() || !s.camera_link.empty() ||
                       !s.camera_axis.empty() || !s.joint_signs.empty() ||
                       !s.joint_offsets_rad.empty();
  if (s.urdf.empty() && options) {
    robot.fail("urdf",
               "expected a URDF file with the robot's head_link, tip_link, camera_link, "
               "camera_axis, joint_signs or joint_offsets_rad");
  }
  for (auto [key, v] :
       {std::pair{"joint_signs", &s.joint_signs}, {"joint_offsets_rad", &s.joint_offsets_rad}}) {
    if (!v->empty() && static_cast<int>(v->size()) != joints) {
      robot.fail(key, "expected " + std::to_string(joints) + " values (robot.joints), got " +
                          std::to_string(v->size()));
    }
  }
}

void write_robot_source(const RobotSource& s, nlohmann::ordered_json& robot) {
  if (s.empty()) {
    return;
  }
  robot["urdf"] = s.urdf;
  for (auto [key, value] : {std::pair{"head_link", &s.head_link},
                            {"tip_link", &s.tip_link},
                            {"camera_link", &s.camera_link},
                            {"camera_axis", &s.camera_axis}}) {
    if (!value->empty()) {
      robot[key] = *value;
    }
  }
  if (!s.joint_signs.empty()) {
    robot["joint_signs"] = s.joint_signs;
  }
  if (!s.joint_offsets_rad.empty()) {
    robot["joint_offsets_rad"] = s.joint_offsets_rad;
  }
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
    read_values(robot, "robot", g);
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
      read_values(mount, "robot.camera_mount", g);
      mount.finish(&g.user_keys);
    }
    read_robot_source(robot, g.robot.joints, g.robot.source);
    robot.finish(&g.user_keys);
  }
  for (const char* wave : {"lateral", "dorsal"}) {
    ObjectReader w = root.object(wave);
    read_values(w, wave, g);
    w.finish(&g.user_keys);
  }
  read_values(root, "", g);
  root.finish(&g.user_keys);
  validate(g, source);
  return g;
}

Gait read_gait_file(const std::string& path) {
  return parse_gait(read_text_file(path, kSmallDocumentMaxBytes), path);
}

std::string format_gait(const Gait& g) {
  using J = nlohmann::ordered_json;
  J doc;
  doc["format"] = kGaitFormat;
  doc["name"] = g.name;
  doc["description"] = g.description;
  J robot = values_json(g, "robot");
  robot["first_joint"] = g.robot.first_joint == WaveKind::lateral ? "lateral" : "dorsal";
  robot["camera_mount"] = values_json(g, "robot.camera_mount");
  write_robot_source(g.robot.source, robot);
  doc["robot"] = robot;
  doc["lateral"] = values_json(g, "lateral");
  doc["dorsal"] = values_json(g, "dorsal");
  doc.update(values_json(g, ""));
  detail::insert_user_keys(doc, g.user_keys);
  return doc.dump(2) + "\n";
}

void write_gait_file(const std::string& path, const Gait& gait) {
  write_file_atomically(path, format_gait(gait));
}

}  // namespace gaittrust::io
