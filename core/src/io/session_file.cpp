#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>

#include "text/json_reader.hpp"
#include "trust_rule_codec.hpp"

namespace gaittrust::io {

namespace {

using detail::ObjectReader;
using J = nlohmann::ordered_json;

bool boolean_or(ObjectReader& r, const std::string& key, bool fallback) {
  if (!r.has(key)) {
    return fallback;
  }
  const auto& v = r.get(key);
  if (!v.is_boolean()) {
    r.fail(key, "expected true or false, got " + detail::type_name(v));
  }
  return v.get<bool>();
}

int int_in_range(ObjectReader& r, const std::string& key, long long fallback, long long lo,
                 long long hi) {
  const long long v = r.integer_or(key, fallback);
  if (v < lo || v > hi) {
    r.fail(key, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                    ", got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

double number_at_least(ObjectReader& r, const std::string& key, double fallback, double lo,
                       bool exclusive, const std::string& expected) {
  const double v = r.number_or(key, fallback);
  if (exclusive ? !(v > lo) : !(v >= lo)) {
    r.fail(key, expected);
  }
  return v;
}

std::vector<std::string> string_list(ObjectReader& r, const std::string& key) {
  std::vector<std::string> out;
  if (!r.has(key)) {
    return out;
  }
  const auto& v = r.get(key);
  if (!v.is_array()) {
    r.fail(key, "expected an array of file paths, got " + detail::type_name(v));
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) {
      r.fail(key + "[" + std::to_string(i) + "]",
             "expected a file path (a string), got " + detail::type_name(v[i]));
    }
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

// The gait is a whole gait document inside the session: read by the gait reader, its errors
// placed under the key "gait".
Gait read_gait(ObjectReader& root, const std::string& source) {
  const auto& value = root.get("gait");
  if (!value.is_object()) {
    root.fail("gait", "expected a gait object, got " + detail::type_name(value));
  }
  try {
    return parse_gait(value.dump(), source);
  } catch (const InputError& e) {
    const std::string& where = e.where();
    const std::string key =
        where.rfind("key ", 0) == 0 ? "key gait." + where.substr(4) : "key gait";
    throw InputError(source, key, e.expected());
  }
}

// Every kind's values (switching the kind back restores them), through the one rule codec.
// Sessions written before the kind was named carry it as 0, 1 or 2; they still read.
TrustRule read_rule(ObjectReader& root) {
  nlohmann::json rule = root.get("rule");
  if (rule.is_object() && rule.contains("kind") && rule["kind"].is_number_integer()) {
    const auto k = rule["kind"].get<long long>();
    if (k < 0 || k > 2) {
      root.fail("rule.kind",
                "expected \"threshold\", \"window\" or \"smooth\" (or 0, 1, 2 of "
                "earlier sessions), got " +
                    std::to_string(k));
    }
    rule["kind"] = rule_kind_name(static_cast<TrustRuleKind>(k));
  }
  ObjectReader r(rule, root.source(), "rule");
  return detail::read_trust_rule_settings(r, nullptr);
}

SessionView read_view(ObjectReader r) {
  SessionView v;
  v.phase = r.number_or("phase", v.phase);
  v.play_speed = number_at_least(r, "play_speed", v.play_speed, 0.0, true,
                                 "expected a positive number (times the gait's rate)");
  v.show_speed = boolean_or(r, "show_speed", v.show_speed);
  v.ghosts = boolean_or(r, "ghosts", v.ghosts);
  v.dwell_playback = boolean_or(r, "dwell_playback", v.dwell_playback);
  if (r.has("camera")) {
    ObjectReader c = r.object("camera");
    v.camera.yaw_deg = c.number_or("yaw_deg", v.camera.yaw_deg);
    v.camera.pitch_deg = c.number_or("pitch_deg", v.camera.pitch_deg);
    v.camera.zoom =
        number_at_least(c, "zoom", v.camera.zoom, 0.0, true, "expected a positive zoom factor");
    v.camera.pan_x = c.number_or("pan_x", v.camera.pan_x);
    v.camera.pan_y = c.number_or("pan_y", v.camera.pan_y);
    c.finish(nullptr);
  }
  r.finish(nullptr);
  return v;
}

// The timing settings by the registry's "timing." rows (their ranges are checked there); the three
// choices by name. A section without "mode" was written before the designer: its timing was the
// dwell factor, and it is restored as that.
template <class Kind>
Kind choice(ObjectReader& r, const std::string& key, Kind fallback,
            std::string_view (*name)(Kind)) {
  if (!r.has(key)) {
    return fallback;
  }
  const std::string got = r.string(key);
  for (const Kind k : {static_cast<Kind>(0), static_cast<Kind>(1)}) {
    if (got == name(k)) {
      return k;
    }
  }
  r.fail(key, "expected \"" + std::string(name(static_cast<Kind>(0))) + "\" or \"" +
                  std::string(name(static_cast<Kind>(1))) + "\", got \"" + got + "\"");
}

SessionTiming read_timing(ObjectReader r) {
  SessionTiming t;
  t.mode = r.has("mode") ? choice(r, "mode", t.mode, timing_mode_name) : TimingMode::dwell;
  t.limit = choice(r, "limit", t.limit, timing_limit_name);
  t.rate = choice(r, "rate", t.rate, timing_rate_name);
  for (const ParameterDef& p : timing_parameters()) {
    if (p.is_integer) {
      continue;  // the choices above
    }
    const std::string key(p.field());
    const double v = r.number_or(key, p.get(t));
    if (!p.in_valid_range(v)) {
      r.fail(key, p.expected() + ", got " + format_number(v));
    }
    p.set(t, v);
  }
  r.finish(nullptr);
  return t;
}

SessionReplay read_replay(ObjectReader r) {
  SessionReplay p;
  p.open = boolean_or(r, "open", p.open);
  p.input = r.string_or("input", "");
  p.stamps = r.string_or("stamps", "");
  p.phase_log = r.string_or("phase_log", "");
  p.use_phase_log = boolean_or(r, "use_phase_log", p.use_phase_log);
  p.t0_s = r.number_or("t0_s", p.t0_s);
  p.groundtruth = r.string_or("groundtruth", "");
  p.trust_file = r.string_or("trust_file", "");
  p.use_workbench_trust = boolean_or(r, "use_workbench_trust", p.use_workbench_trust);
  p.layout = int_in_range(r, "layout", p.layout, 0, 1);
  p.coloring = int_in_range(r, "coloring", p.coloring, 0, 2);
  p.axes = boolean_or(r, "axes", p.axes);
  p.timeline = r.number_or("timeline", p.timeline);
  if (p.timeline < 0.0 || p.timeline > 1.0) {
    r.fail("timeline", "expected a fraction of the time span in [0, 1]");
  }
  r.finish(nullptr);
  return p;
}

SessionUi read_ui(ObjectReader r) {
  SessionUi u;
  const std::string theme = r.string_or("theme", "dark");
  if (theme != "dark" && theme != "light") {
    r.fail("theme", "expected \"dark\" or \"light\", got \"" + theme + "\"");
  }
  u.light_theme = theme == "light";
  u.ui_scale = r.number_or("ui_scale", u.ui_scale);
  if (u.ui_scale != 0.0 && !(u.ui_scale >= 0.5 && u.ui_scale <= 4.0)) {
    r.fail("ui_scale", "expected 0 (the monitor's scale) or a factor in [0.5, 4]");
  }
  if (r.has("panels")) {
    ObjectReader p = r.object("panels");
    SessionPanels& v = u.panels;
    v.gait = boolean_or(p, "gait", v.gait);
    v.view3d = boolean_or(p, "view3d", v.view3d);
    v.deviation = boolean_or(p, "deviation", v.deviation);
    v.trust = boolean_or(p, "trust", v.trust);
    v.status_bar = boolean_or(p, "status_bar", v.status_bar);
    p.finish(nullptr);
  }
  u.last_folder = r.string_or("last_folder", "");
  r.finish(nullptr);
  return u;
}

}  // namespace

Session parse_session(std::string_view text, const std::string& source) {
  const nlohmann::json doc = detail::parse_json(text, source);
  ObjectReader root(doc, source, "");
  const std::string format = root.string("format");
  if (format != kSessionFormat) {
    root.fail("format", "expected \"" + std::string(kSessionFormat) + "\", got \"" + format + "\"");
  }
  Session s;
  s.gait = read_gait(root, source);
  s.gait_path = root.string_or("gait_path", "");
  s.gait_unsaved = boolean_or(root, "gait_unsaved", false);
  s.rule = read_rule(root);
  if (root.has("view")) {
    s.view = read_view(root.object("view"));
  }
  if (root.has("timing")) {
    s.timing = read_timing(root.object("timing"));
  }
  s.export_path = root.string_or("export_path", s.export_path);
  s.recent_files = string_list(root, "recent_files");
  if (root.has("replay")) {
    s.replay = read_replay(root.object("replay"));
  }
  if (root.has("ui")) {
    s.ui = read_ui(root.object("ui"));
  }
  s.robot_urdf = root.string_or("robot_urdf", "");
  s.joint_log = root.string_or("joint_log", "");
  root.finish(nullptr);
  return s;
}

Session read_session_file(const std::string& path) {
  return parse_session(read_text_file(path), path);
}

std::string format_session(const Session& s) {
  J doc;
  doc["format"] = kSessionFormat;
  doc["gait"] = J::parse(format_gait(s.gait));
  doc["gait_path"] = s.gait_path;
  doc["gait_unsaved"] = s.gait_unsaved;
  doc["rule"] = detail::write_trust_rule_settings(s.rule);
  const SessionView& v = s.view;
  doc["view"] = J{{"phase", v.phase},
                  {"play_speed", v.play_speed},
                  {"show_speed", v.show_speed},
                  {"ghosts", v.ghosts},
                  {"dwell_playback", v.dwell_playback},
                  {"camera", J{{"yaw_deg", v.camera.yaw_deg},
                               {"pitch_deg", v.camera.pitch_deg},
                               {"zoom", v.camera.zoom},
                               {"pan_x", v.camera.pan_x},
                               {"pan_y", v.camera.pan_y}}}};
  J timing;
  timing["mode"] = timing_mode_name(s.timing.mode);
  timing["limit"] = timing_limit_name(s.timing.limit);
  timing["rate"] = timing_rate_name(s.timing.rate);
  for (const ParameterDef& p : timing_parameters()) {
    if (!p.is_integer) {
      timing[std::string(p.field())] = p.get(s.timing);
    }
  }
  doc["timing"] = timing;
  doc["export_path"] = s.export_path;
  doc["recent_files"] = s.recent_files;
  doc["robot_urdf"] = s.robot_urdf;
  doc["joint_log"] = s.joint_log;
  const SessionReplay& p = s.replay;
  doc["replay"] = J{{"open", p.open},
                    {"input", p.input},
                    {"stamps", p.stamps},
                    {"phase_log", p.phase_log},
                    {"use_phase_log", p.use_phase_log},
                    {"t0_s", p.t0_s},
                    {"groundtruth", p.groundtruth},
                    {"trust_file", p.trust_file},
                    {"use_workbench_trust", p.use_workbench_trust},
                    {"layout", p.layout},
                    {"coloring", p.coloring},
                    {"axes", p.axes},
                    {"timeline", p.timeline}};
  const SessionUi& u = s.ui;
  doc["ui"] = J{{"theme", u.light_theme ? "light" : "dark"},
                {"ui_scale", u.ui_scale},
                {"panels", J{{"gait", u.panels.gait},
                             {"view3d", u.panels.view3d},
                             {"deviation", u.panels.deviation},
                             {"trust", u.panels.trust},
                             {"status_bar", u.panels.status_bar}}},
                {"last_folder", u.last_folder}};
  return doc.dump(2) + "\n";
}

void write_session_file(const std::string& path, const Session& session) {
  write_file_atomically(path, format_session(session));
}

}  // namespace gaittrust::io
