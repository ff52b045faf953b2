#include "gui/session.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <limits>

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

// A file in the session's folder (or below it) is stored relative to that folder, so the folder
// can be copied or moved with its data; any other file absolute, so the session file alone can be
// copied anywhere. A relative "../" path would break in both cases.
std::string stored_path(const std::string& path, const std::string& dir) {
  if (path.empty() || dir.empty()) {
    return path;
  }
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec).lexically_normal();
  const auto base = std::filesystem::absolute(dir, ec).lexically_normal();
  if (ec) {
    return path;
  }
  const auto rel = abs.lexically_relative(base);
  const bool inside = !rel.empty() && *rel.begin() != ".." && rel != ".";
  return inside ? rel.string() : abs.string();
}

// Relative paths (written as above, or by hand) are relative to the session file's folder.
std::string resolved_against(const std::string& path, const std::string& dir) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) {
    return path;
  }
  return (std::filesystem::path(dir) / path).lexically_normal().string();
}

}  // namespace

io::Session session_of(const Workbench& wb, const std::string& session_dir) {
  io::Session s;
  s.gait = wb.doc.gait();
  s.gait_path = stored_path(wb.doc.path(), session_dir);
  s.gait_unsaved = wb.doc.dirty();
  s.rule = wb.doc.rule();
  const ViewState& v = wb.view;
  s.view = {v.phase,
            v.play_speed,
            v.show_speed,
            v.ghosts,
            v.dwell_playback,
            {v.camera.yaw_deg, v.camera.pitch_deg, v.camera.zoom, v.camera.pan_x, v.camera.pan_y}};
  s.timing = wb.doc.timing();
  s.export_path = wb.fields.export_path;
  s.recent_files = wb.doc.recent_files();
  s.robot_urdf = stored_path(wb.robot_path, session_dir);
  s.joint_log = stored_path(wb.joint_log_path, session_dir);
  const ReplayFiles& f = wb.replay.files;
  auto rel = [&](const std::string& p) { return stored_path(p, session_dir); };
  io::SessionReplay& r = s.replay;
  r.open = wb.replay.open;
  r.input = rel(f.input);
  r.stamps = rel(f.stamps);
  r.phase_log = rel(f.phase_log);
  r.use_phase_log = f.use_phase_log;
  r.t0_s = f.t0_s;
  r.groundtruth = rel(f.groundtruth);
  r.trust_file = rel(f.trust_file);
  r.use_workbench_trust = f.use_workbench_trust;
  r.layout = static_cast<int>(wb.replay.layout);
  r.coloring = static_cast<int>(wb.replay.coloring);
  r.axes = wb.replay.axes;
  r.timeline = wb.replay.timeline;
  const UiSettings& ui = wb.ui;
  s.ui.light_theme = ui.theme == Theme::light;
  s.ui.ui_scale = ui.ui_scale;
  s.ui.panels = {ui.panels.gait, ui.panels.view3d, ui.panels.deviation, ui.panels.trust,
                 ui.panels.status_bar};
  s.ui.last_folder = ui.last_folder;
  return s;
}

void apply_session(const io::Session& s, const std::string& session_path, Workbench& wb) {
  // The file the gait came from, if it still reads; then the session's (possibly unsaved) gait.
  const std::string dir = std::filesystem::path(session_path).parent_path().string();
  const std::string gait_path = resolved_against(s.gait_path, dir);
  std::string missing;  // what did not restore, for the status bar
  if (!gait_path.empty()) {
    std::error_code ec;
    if (!std::filesystem::exists(gait_path, ec)) {
      missing =
          "gait file " + gait_path + " not found (the session's copy of the gait is restored)";
    } else {
      try {
        wb.open_now(gait_path);
      } catch (const InputError& e) {
        missing = std::string("gait file not restored: ") + e.what() +
                  " (the session's copy of the gait is restored)";
      }
    }
  }
  wb.doc.set_recent_files(s.recent_files);
  wb.doc.set_gait(s.gait);
  wb.doc.set_rule(s.rule);
  wb.doc.set_timing(s.timing);
  const io::SessionView& v = s.view;
  wb.view.phase = wrap_phase(v.phase);
  wb.view.play_speed = v.play_speed;
  wb.view.show_speed = v.show_speed;
  wb.view.ghosts = v.ghosts;
  wb.view.dwell_playback = v.dwell_playback;
  wb.view.camera = {v.camera.yaw_deg, v.camera.pitch_deg, v.camera.zoom, v.camera.pan_x,
                    v.camera.pan_y};
  wb.fields.export_path = s.export_path;
  // Loaded by the first frame, as the menus would: one that no longer reads says so there.
  if (!s.robot_urdf.empty()) {
    wb.actions.push(action::LoadRobot{resolved_against(s.robot_urdf, dir)});
  }
  if (!s.joint_log.empty()) {
    wb.actions.push(action::LoadJointLog{resolved_against(s.joint_log, dir)});
  }

  const io::SessionReplay& r = s.replay;
  ReplayFiles& f = wb.replay.files;
  f.input = resolved_against(r.input, dir);
  f.stamps = resolved_against(r.stamps, dir);
  f.phase_log = resolved_against(r.phase_log, dir);
  f.use_phase_log = r.use_phase_log;
  f.t0_s = r.t0_s;
  f.groundtruth = resolved_against(r.groundtruth, dir);
  f.trust_file = resolved_against(r.trust_file, dir);
  f.use_workbench_trust = r.use_workbench_trust;
  wb.replay.layout = r.layout == 1 ? ReplayLayout::side_by_side : ReplayLayout::overlay;
  wb.replay.coloring = r.coloring == 1   ? ReplayColoring::trust
                       : r.coloring == 2 ? ReplayColoring::error
                                         : ReplayColoring::phase;
  wb.replay.axes = r.axes;
  wb.replay.timeline = r.timeline;
  wb.replay.open = r.open;
  UiSettings& ui = wb.ui;
  ui.theme = s.ui.light_theme ? Theme::light : Theme::dark;
  ui.ui_scale = s.ui.ui_scale;
  const io::SessionPanels& p = s.ui.panels;
  ui.panels = {p.gait, p.view3d, p.deviation, p.trust, p.status_bar};
  ui.last_folder = s.ui.last_folder;
  // Files that moved or no longer read leave the panel empty with a message, not a failure.
  if (wb.replay.open && !f.input.empty()) {
    try {
      wb.recompute();
      wb.replay.load(wb.table, wb.doc.gait().temporal_freq_rad_s);
    } catch (const std::exception& e) {
      missing += (missing.empty() ? "" : "; ") + std::string("replay not restored: ") + e.what();
    }
  }
  if (!missing.empty()) {
    wb.status = missing;
    wb.message = missing;
  }
}

bool restore_session(const std::string& path, Workbench& wb) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) {
    return false;
  }
  io::Session s;
  try {
    s = io::read_session_file(path);
  } catch (const InputError& e) {
    // Kept for the user to look at or repair; the next save must not overwrite it with defaults.
    const std::string bad = path + ".bad";
    std::filesystem::rename(path, bad, ec);
    wb.status =
        std::string("last session not restored: ") + e.what() +
        (ec ? " (could not set it aside: " + ec.message() + ")" : " (set aside as " + bad + ")");
    wb.message = wb.status;
    return false;
  }
  wb.status = "restored the last session";
  apply_session(s, path, wb);
  return true;
}

void open_at_start(const std::string& session_path, const std::string& file, Workbench& wb) {
  const bool session = file.size() > 13 && file.compare(file.size() - 13, 13, ".session.json") == 0;
  std::optional<io::Session> given;
  if (session) {
    given = io::read_session_file(file);
  } else {
    (void)io::read_gait_file(file);  // a bad FILE ends the start here (exit 2)
  }
  if (restore_session(session_path, wb) && wb.doc.dirty()) {
    wb.ask_about_recovered_edit(
        file, (std::filesystem::path(session_path).parent_path() / "recovered").string());
    return;
  }
  if (given) {
    apply_session(*given, file, wb);
  } else {
    wb.open_now(file);
  }
}

SessionAutosave::SessionAutosave(std::string path) : path_(std::move(path)) {
  if (!path_.empty()) {
    dir_ = std::filesystem::path(path_).parent_path().string();
  }
}

void SessionAutosave::write(Workbench& wb, io::Session session) {
  try {
    io::write_session_file(path_, session);
  } catch (const std::exception& e) {
    // Reported once: the next change tries again.
    wb.status = std::string("session not saved: ") + e.what();
  }
  written_ = std::move(session);
}

void SessionAutosave::after_frame(Workbench& wb, double now_s) {
  if (path_.empty() || wb.session_on_hold()) {
    return;
  }
  pending_ = true;
  if (now_s - last_check_s_ < kMinIntervalS) {
    return;
  }
  last_check_s_ = now_s;
  pending_ = false;
  io::Session now = session_of(wb, dir_);
  if (written_ && *written_ == now) {
    return;
  }
  write(wb, std::move(now));
}

double SessionAutosave::due_in_s(double now_s) const {
  if (path_.empty() || !pending_) {
    return std::numeric_limits<double>::infinity();
  }
  return std::max(0.0, last_check_s_ + kMinIntervalS - now_s);
}

void SessionAutosave::flush(Workbench& wb) {
  if (path_.empty() || wb.session_on_hold()) {
    return;
  }
  io::Session now = session_of(wb, dir_);
  if (!written_ || !(*written_ == now)) {
    write(wb, std::move(now));
  }
}

}  // namespace gaittrust::gui
