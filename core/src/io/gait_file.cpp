#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/parameter_registry.hpp>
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
