#pragma once
// The workbench: the document, what is derived from it (curve, trust table, poses), the view
// state, and one function per panel. No GLFW and no OpenGL here: main_gui.cpp owns the window;
// a frame is plain ImGui, so tests can drive it in a context without a window.
#include <gaittrust/curve.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/pose.hpp>
#include <gaittrust/render/snake_view.hpp>
#include <gaittrust/trust.hpp>
#include <optional>
#include <string>

#include "gui/document.hpp"
#include "gui/replay_panel.hpp"

namespace gaittrust::gui {

struct ViewState {
  double phase = 0.0;
  bool playing = false;
  double play_speed = 0.25;  // times the gait's own rate
  bool dwell_playback = false;
  bool show_speed = true;
  bool ghosts = true;
  render::OrbitCamera camera;
};

struct TimingInputs {
  double dwell_factor = 3.0;
  double camera_rate_hz = 30.0;
};

class Workbench {
 public:
  Workbench();

  Document doc;
  ViewState view;
  TimingInputs timing;
  ReplayPanel replay;

  // Derived from the document; recompute() refreshes them when its revision moved.
  DeviationCurve curve;
  TrustTable table;
  std::vector<CurveMinimum> minima;
  GaitPose pose, aligned_pose, deviated_pose;
  double curve_compute_ms = 0.0;
  double last_frame_ms = 0.0;

  std::optional<TrustTable> overlay;
  std::string overlay_path;
  std::string export_path = "trust.json";
  io::TrustFileFormat export_format = io::TrustFileFormat::json;
  std::string last_export;  // the path last written, shown in the panel
  std::string status;       // the last message (errors included)

  // Draws every panel for one frame (the caller has called ImGui::NewFrame). now_s is the time
  // used to merge slider edits into one undo step; dt_s advances playback.
  void frame(double now_s, double dt_s);
  void recompute();

  // Writes the current trust table exactly as `gaittrust trust` would for this gait and rule.
  void export_trust(const std::string& path, io::TrustFileFormat format);

  // Quit and open go through here so unsaved changes are never lost silently.
  void request_quit();
  bool quit_confirmed() const { return quit_confirmed_; }
  // The unsaved-changes question is showing (or about to show).
  bool asking_about_unsaved_changes() const { return pending_ != Pending::none; }
  void request_open(const std::string& path);
  // Opens at once (the command line's FILE); throws InputError.
  void open_now(const std::string& path);

 private:
  void gait_editor_panel(double now_s);
  void file_panel();
  void view_panel();
  void plot_panel(double now_s);
  void trust_panel(double now_s);
  void timing_panel();
  void status_bar();
  void unsaved_changes_modal();
  void shortcuts();
  void advance_playback(double dt_s);
  void open_reporting(const std::string& path);  // open_now, with the outcome in the status bar
  void update_poses();

  CurveWorkspace workspace_;
  long long computed_revision_ = -1;
  double posed_phase_ = -1.0;
  std::string path_field_;
  std::string overlay_field_;
  enum class Pending { none, quit, open } pending_ = Pending::none;
  std::string pending_path_;
  bool quit_confirmed_ = false;
  bool open_modal_ = false;
};

}  // namespace gaittrust::gui
