#include "gui/session.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <nlohmann/json.hpp>

namespace gaittrust::gui {

std::string config_dir() {
  std::filesystem::path dir;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) {
    dir = std::filesystem::path(xdg) / "gaittrust";
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    dir = std::filesystem::path(home) / ".config" / "gaittrust";
  } else {
    return "";
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return ec ? "" : dir.string();
}

namespace {

std::string relative_to(const std::string& path, const std::string& dir) {
  if (path.empty() || dir.empty()) {
    return path;
  }
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  if (ec) {
    return path;
  }
  const auto rel = std::filesystem::relative(abs, std::filesystem::absolute(dir, ec), ec);
  return ec || rel.empty() ? abs.string() : rel.string();
}

std::string resolved_against(const std::string& path, const std::string& dir) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) {
    return path;
  }
  return (std::filesystem::path(dir) / path).lexically_normal().string();
}

}  // namespace

std::string format_session(const Workbench& wb, const std::string& session_dir) {
  using J = nlohmann::ordered_json;
  J doc;
  doc["format"] = "gaittrust.session/1";
  doc["gait"] = J::parse(io::format_gait(wb.doc.gait()));
  doc["gait_path"] = wb.doc.path();
  doc["gait_unsaved"] = wb.doc.dirty();
  const TrustRule& r = wb.doc.rule();
  doc["rule"] = J{{"kind", static_cast<int>(r.kind)},
                  {"threshold_deg", r.threshold_deg},
                  {"window", r.window},
                  {"full_deg", r.full_deg},
                  {"zero_deg", r.zero_deg},
                  {"max_speed_deg_s", r.max_speed_deg_s ? J(*r.max_speed_deg_s) : J(nullptr)},
                  {"samples", r.samples}};
  const ViewState& v = wb.view;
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
  doc["timing"] =
      J{{"dwell_factor", wb.timing.dwell_factor}, {"camera_rate_hz", wb.timing.camera_rate_hz}};
  doc["export_path"] = wb.export_path;
  doc["recent_files"] = wb.doc.recent_files();
  const ReplayFiles& f = wb.replay.files;
  auto rel = [&](const std::string& p) { return relative_to(p, session_dir); };
  doc["replay"] = J{{"open", wb.replay.open},
                    {"input", rel(f.input)},
                    {"stamps", rel(f.stamps)},
                    {"phase_log", rel(f.phase_log)},
                    {"use_phase_log", f.use_phase_log},
                    {"t0_s", f.t0_s},
                    {"groundtruth", rel(f.groundtruth)},
                    {"trust_file", rel(f.trust_file)},
                    {"use_workbench_trust", f.use_workbench_trust},
                    {"layout", static_cast<int>(wb.replay.layout)},
                    {"coloring", static_cast<int>(wb.replay.coloring)},
                    {"axes", wb.replay.axes},
                    {"timeline", wb.replay.timeline}};
  return doc.dump(2) + "\n";
}

void apply_session(const std::string& text, const std::string& source, Workbench& wb) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
    if (doc.value("format", "") != "gaittrust.session/1") {
      throw InputError(source, "key format", "expected \"gaittrust.session/1\"");
    }
    const Gait gait = io::parse_gait(doc.at("gait").dump(), source + " (gait)");
    TrustRule rule;
    const auto& r = doc.at("rule");
    rule.kind = static_cast<TrustRuleKind>(r.at("kind").get<int>());
    rule.threshold_deg = r.at("threshold_deg").get<double>();
    rule.window = r.at("window").get<double>();
    rule.full_deg = r.at("full_deg").get<double>();
    rule.zero_deg = r.at("zero_deg").get<double>();
    if (!r.at("max_speed_deg_s").is_null()) {
      rule.max_speed_deg_s = r.at("max_speed_deg_s").get<double>();
    }
    rule.samples = r.at("samples").get<int>();
    validate(rule, source);
    // The file the gait came from, if it still reads; then the session's (possibly unsaved) gait.
    const std::string path = doc.value("gait_path", "");
    if (!path.empty() && std::filesystem::exists(path)) {
      try {
        wb.doc.open(path);
      } catch (const InputError&) {
      }
    }
    wb.doc.set_recent_files(doc.value("recent_files", std::vector<std::string>{}));
    wb.doc.set_gait(gait);
    wb.doc.set_rule(rule);
    const auto& v = doc.at("view");
    wb.view.phase = wrap_phase(v.value("phase", 0.0));
    wb.view.play_speed = v.value("play_speed", 0.25);
    wb.view.show_speed = v.value("show_speed", true);
    wb.view.ghosts = v.value("ghosts", true);
    wb.view.dwell_playback = v.value("dwell_playback", false);
    const auto& c = v.at("camera");
    wb.view.camera.yaw_deg = c.value("yaw_deg", -60.0);
    wb.view.camera.pitch_deg = c.value("pitch_deg", 30.0);
    wb.view.camera.zoom = c.value("zoom", 1.0);
    wb.view.camera.pan_x = c.value("pan_x", 0.0);
    wb.view.camera.pan_y = c.value("pan_y", 0.0);
    if (doc.contains("timing")) {
      wb.timing.dwell_factor = doc["timing"].value("dwell_factor", 3.0);
      wb.timing.camera_rate_hz = doc["timing"].value("camera_rate_hz", 30.0);
    }
    wb.export_path = doc.value("export_path", wb.export_path);
    if (doc.contains("replay")) {
      const auto& r = doc["replay"];
      const std::string dir = std::filesystem::path(source).parent_path().string();
      auto path = [&](const char* key) { return resolved_against(r.value(key, ""), dir); };
      ReplayFiles& f = wb.replay.files;
      f.input = path("input");
      f.stamps = path("stamps");
      f.phase_log = path("phase_log");
      f.use_phase_log = r.value("use_phase_log", true);
      f.t0_s = r.value("t0_s", 0.0);
      f.groundtruth = path("groundtruth");
      f.trust_file = path("trust_file");
      f.use_workbench_trust = r.value("use_workbench_trust", true);
      wb.replay.layout =
          r.value("layout", 0) == 1 ? ReplayLayout::side_by_side : ReplayLayout::overlay;
      const int c = r.value("coloring", 0);
      wb.replay.coloring =
          c == 1 ? ReplayColoring::trust : (c == 2 ? ReplayColoring::error : ReplayColoring::phase);
      wb.replay.axes = r.value("axes", true);
      wb.replay.timeline = std::clamp(r.value("timeline", 1.0), 0.0, 1.0);
      wb.replay.open = r.value("open", false);
      // Files that moved or no longer read leave the panel empty with a message, not a failure.
      if (wb.replay.open && !f.input.empty()) {
        try {
          wb.recompute();
          wb.replay.load(wb.table, wb.doc.gait().temporal_freq_rad_s);
        } catch (const std::exception& e) {
          wb.status = std::string("replay not restored: ") + e.what();
        }
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "", std::string("expected a gaittrust session (") + e.what() + ")");
  }
}

}  // namespace gaittrust::gui
