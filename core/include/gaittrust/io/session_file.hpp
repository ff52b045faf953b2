#pragma once
// Workbench sessions (*.session.json, formats.md): format "gaittrust.session/1". What the
// workbench restores on start: the gait being edited (even unsaved) and its file, the trust rule,
// the view, the timing settings, the recent files and the replay panel's files. Plain data:
// the workbench maps it to its own state; this file only reads and writes it, as strictly as
// every other format (unknown keys, wrong types and out-of-range values are InputError naming the
// file and the key path).
#include <gaittrust/model/gait.hpp>
#include <gaittrust/timing/timing_settings.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::io {

inline constexpr std::string_view kSessionFormat = "gaittrust.session/1";

struct SessionCamera {
  double yaw_deg = -60.0;
  double pitch_deg = 30.0;
  double zoom = 1.0;
  double pan_x = 0.0;
  double pan_y = 0.0;
  bool operator==(const SessionCamera&) const = default;
};

struct SessionView {
  double phase = 0.0;  // wrapped into [0, 1) by the workbench
  double play_speed = 0.25;
  bool show_speed = true;
  bool ghosts = true;
  bool dwell_playback = false;
  SessionCamera camera;
  bool operator==(const SessionView&) const = default;
};

// The Gait timing panel's settings (the timing designer's inputs, or the dwell factor).
using SessionTiming = TimingSettings;

// The replay panel's files as written (relative to the session file's folder, or absolute) and
// its display.
struct SessionReplay {
  bool open = false;
  std::string input, stamps, phase_log;
  bool use_phase_log = true;
  double t0_s = 0.0;
  std::string groundtruth, trust_file;
  bool use_workbench_trust = true;
  int layout = 0;    // 0 overlaid, 1 side by side
  int coloring = 0;  // 0 phase, 1 trust, 2 error
  bool axes = true;
  double timeline = 1.0;  // fraction of the time span shown, in [0, 1]
  bool operator==(const SessionReplay&) const = default;
};

// The workbench's look and panels, and where its file chooser starts.
struct SessionPanels {
  bool gait = true, view3d = true, deviation = true, trust = true, status_bar = true;
  bool operator==(const SessionPanels&) const = default;
};

struct SessionUi {
  bool light_theme = false;  // "theme": "dark" or "light"
  double ui_scale = 0.0;     // 0: the monitor's content scale; else a factor in [0.5, 4]
  SessionPanels panels;
  std::string last_folder;
  bool operator==(const SessionUi&) const = default;
};

struct Session {
  Gait gait;
  std::string gait_path;  // "" when the gait was never saved
  bool gait_unsaved = false;
  TrustRule rule;  // every kind's values, so switching the kind back restores them
  SessionView view;
  SessionTiming timing;
  std::string export_path = "trust.json";
  std::vector<std::string> recent_files;
  SessionReplay replay;
  SessionUi ui;
  // File > Open robot...'s URDF and File > Open joint log...'s log ("" for none), paths as the
  // replay's files are written.
  std::string robot_urdf, joint_log;
  bool operator==(const Session&) const = default;
};

// Parses and validates; throws InputError naming `source` and the line (syntax) or key path.
// Only `format`, `gait` and `rule` are required; the other sections take their defaults.
Session parse_session(std::string_view text, const std::string& source);
Session read_session_file(const std::string& path);
std::string format_session(const Session& session);
void write_session_file(const std::string& path, const Session& session);

}  // namespace gaittrust::io
