#pragma once
// The workbench: the document, what is derived from it (curve, trust table, poses), the view
// state, the action queue, and the frame that lays out the panels (one file each, panels.hpp).
// No GLFW and no OpenGL here: gui/platform/ owns the window; a frame is plain ImGui, so tests can
// drive it in a context without a window.
#include <array>
#include <future>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/render/orbit_camera.hpp>
#include <gaittrust/timing/timing.hpp>
#include <gaittrust/trust/trust.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "gui/actions.hpp"
#include "gui/document.hpp"
#include "gui/file_dialog.hpp"
#include "gui/joint_log_readout.hpp"
#include "gui/locomotion_readout.hpp"
#include "gui/optimize_model.hpp"
#include "gui/panel_cover.hpp"
#include "gui/panels/replay_panel.hpp"
#include "gui/timing_model.hpp"
#include "gui/ui_settings.hpp"

namespace gaittrust::gui {

struct ViewState {
  double phase = 0.0;
  bool playing = false;
  double play_speed = 0.25;        // times the gait's own rate
  bool dwell_playback = false;     // playback follows the Gait timing panel's timing
  bool show_timing_tab = false;    // once: bring the Gait timing tab to the front (--show-timing)
  bool show_optimize_tab = false;  // once: bring the Optimise tab to the front (--optimize-vary)
  bool show_speed = true;
  bool ghosts = true;
  render::OrbitCamera camera;
  render::PlotView plot;  // the deviation plot's zoom and pan (not the document's)
  // The deviation plot's series hidden from its legend (render::series_bit()s; view state, not
  // the document's, not saved in the session).
  unsigned plot_hidden = 0;
  // The Locomotion readout: its run follows the Gait timing tab's table (else the gait's rate);
  // Play physics shows the simulated body at physics_time_s of that run (playback moves it).
  bool locomotion_timed = false;
  bool play_physics = false;
  double physics_time_s = 0.0;
};

// Text being typed into the panels' fields: not part of the document until an action uses it.
struct FieldState {
  std::string gait_path = "sidewind.gait.json";
  std::string overlay_path;
  std::string export_path = "trust.json";
  io::TrustFileFormat export_format = io::TrustFileFormat::json;
  std::string timing_export_path = "gait.timing.json";
  io::TimingFileFormat timing_export_format = io::TimingFileFormat::json;
  OptimizeSettings optimize;  // the Optimise panel's fields
};

// What the panels of the last frame read from the derived data, recorded as they drew it (tests
// check that an edit shows in the frame that applied it).
struct DrawnFrame {
  long long plot_revision = -1;  // the document revision of the curve the plot drew
  double plot_max_deviation_deg = 0.0;
  int plot_speed_spikes = 0;  // speed samples the plot marked as artefacts (conventions.md 17)
  double plot_speed_axis_max_deg_s = 0.0;
  int plot_recorded_bins = 0;     // the recorded curve's bins the plot drew (0: none)
  long long trust_revision = -1;  // ... of the table the Trust panel listed
  double trust_trusted_fraction = 0.0;
  double view_deviation_deg = 0.0;  // the 3D view's pose
  // The Locomotion readout's run the 3D view showed (its request id, -1: none), whether marked
  // stale, and the sample of it Play physics drew (-1: the gait's pose).
  long long locomotion_shown_id = -1;
  bool locomotion_shown_stale = false;
  long long physics_sample_drawn = -1;
  // The travel arrow in the drawn pose's chassis frame (zero: none drawn).
  Eigen::Vector3d travel_in_chassis = Eigen::Vector3d::Zero();
  // Where named widgets (menus, menu items, sliders by key) were last drawn, in pixels: min x, min
  // y, max x, max y. Tests that click with real input events (xdotool) read them (--probe).
  std::map<std::string, std::array<float, 4>> items;
};

struct PanelContext;

// Where the workbench keeps its files, for Help > About (set by main_gui.cpp).
struct DataPaths {
  std::string config_dir, session_file, layout_file, font_file;
};

class Workbench {
 public:
  Workbench();

  // Changed only by apply_actions() (and by open_now and the session's restore before the first
  // frame); panels read it.
  Document doc;
  ViewState view;
  FieldState fields;
  ReplayPanel replay;
  ActionQueue actions;
  // The Optimise panel's search (in the background) and its front.
  OptimizeModel optimizer;

  // Derived from the document; recompute() refreshes them when its revision moved.
  DeviationCurve curve;
  TrustTable table;
  std::vector<CurveMinimum> minima;
  TimingModel timing;  // the Gait timing panel's table, summary and plots
  GaitPose pose, aligned_pose, deviated_pose;
  double curve_compute_ms = 0.0;
  double last_frame_ms = 0.0;
  long long computed_revision() const { return computed_revision_; }

  std::optional<TrustTable> overlay;
  std::string overlay_path;
  std::optional<io::CurveCsv> recorded_curve;  // drawn over the deviation plot
  std::string recorded_curve_path;
  // A robot from URDF (File > Open robot...); used while its joint count is the gait's, else the
  // built-in chain (the status bar says so).
  std::shared_ptr<const RobotChain> robot;
  std::string robot_path;
  bool robot_active() const;
  // The robot the gait is evaluated on: the URDF's while robot_active(), else the built-in chain.
  RobotChain current_chain() const;
  // A joint log (File > Open joint log...): its measured curve is recorded_curve; the readout is
  // computed off the UI thread (about 30 ms for 1600 rows of 12 joints), so joint_log_path is set
  // while joint_log is still empty and joint_log_computing().
  std::optional<JointLogReadout> joint_log;
  std::string joint_log_path;
  bool joint_log_computing() const { return joint_log_job_.valid(); }
  // The log time of the gait's phase 0 while the gait is the one "Use fitted gait" put in (its
  // log's clock: a log of the same run is compared with the command at that time).
  std::optional<double> gait_t0_s() const;
  // Waits for the joint log's job and takes its readout (scripted runs); throws its InputError.
  void finish_joint_log_now();
  // The Locomotion readout (the 3D view's): a run on physics of the gait, robot and timing,
  // requested by recompute() when one of them changed, off the UI thread.
  LocomotionReadout locomotion;
  static constexpr double kLocomotionCycles = 4.0;  // `locomote`'s default
  // An edit cancels the running run at once; the next starts once the gait, robot and timing
  // have stayed the same this long (frame clock), so a slider drag starts none mid-motion.
  static constexpr double kLocomotionSettle_s = 0.1;
  // An edit's run is waiting for the edits to settle.
  bool locomotion_pending() const { return locomotion_pending_; }
  // What the readout shows is not the current gait's (a run pending or on its way).
  bool locomotion_stale() const { return locomotion_pending_ || locomotion.stale(); }
  // Starts the pending run now and waits for it (scripted runs' last frame).
  void finish_locomotion_now();
  // Play physics: the sample of the readout's run at view.physics_time_s (none: no run).
  std::optional<std::size_t> physics_sample() const;
  std::string last_export;  // the path last written, shown in the panel
  std::string status;       // the last message (errors included)
  DrawnFrame drawn;

  // Menus, dialogs, look. `ui` is saved with the session; the rest is this run's.
  UiSettings ui;
  double monitor_scale = 1.0;  // the window's content scale (GLFW), 1 without a window
  float layout_scale = 1.0f;   // the scale the style and fonts were last built at (main_gui.cpp)
  FileDialog dialog;
  std::string message;  // an error shown in a dismissable window until DismissMessage
  bool show_shortcuts = false, show_about = false;
  DataPaths data_paths;
  // The scale the UI should be drawn at now (the override, else the monitor's).
  double ui_scale() const;

  // One frame (the caller has called ImGui::NewFrame): applies the queued actions, recomputes,
  // advances playback by dt_s, then draws every panel from that one state. Panels queue what they
  // change; now_s stamps their edits (slider drags merge into one undo step).
  void frame(double now_s, double dt_s);
  // Applies the queued actions in order. `report`: a failing action leaves the document as it was
  // and its message in `status`, and the others still apply. `rethrow`: the first failure throws
  // (InputError / OutputError) and the rest of the queue is dropped (the command line's --set).
  enum class OnError { report, rethrow };
  void apply_actions(OnError on_error = OnError::report);
  void recompute();

  // Quit and open go through the queue so unsaved changes are never lost silently.
  void request_quit() { actions.push(action::Quit{}); }
  void request_open(const std::string& path) { actions.push(action::Open{path}); }
  bool quit_confirmed() const { return quit_confirmed_; }
  // Whether frames must keep coming with no input (playback, the replay panel's background
  // optimisation showing its progress, a file chooser whose answer is awaited): else the window
  // sleeps.
  bool animating() const {
    return view.playing || dialog.asking() || joint_log_computing() || locomotion.running() ||
           locomotion_pending_ || optimizer.running() ||
           (replay.open && replay.model().optimization_progress().running);
  }
  // What the unsaved-changes question is about; none when it is not asked. recovered_edit: the
  // last session, restored at start, holds unsaved changes and pending_path() is the file the
  // command line asked to open (restore them, keep them in a recovery file, or discard them).
  enum class Pending { none, quit, open, new_document, recovered_edit };
  Pending pending() const { return pending_; }
  const std::string& pending_path() const { return pending_path_; }
  // Before the first frame: asks about the restored session's unsaved changes before opening
  // `then_open`; a recovery file goes into recovery_dir.
  void ask_about_recovered_edit(const std::string& then_open, const std::string& recovery_dir);
  // While the restored session's unsaved changes are offered back, the session file keeps them:
  // nothing may overwrite it (SessionAutosave) until the question is answered. Quitting then
  // leaves it as it was, and the next start asks again.
  bool session_on_hold() const { return pending_ == Pending::recovered_edit; }
  // The recovery file last written ("" for none).
  const std::string& recovery_file() const { return recovery_file_; }
  // Not while the Save answer of an untitled gait waits for its file chooser.
  bool asking_about_unsaved_changes() const {
    return pending_ != Pending::none && !saving_before_pending_;
  }
  // Opens at once (the command line's FILE, before the first frame); throws InputError.
  void open_now(const std::string& path);
  // Opens a gait file or a session at once (after the unsaved-changes question); throws.
  void open_document(const std::string& path);

 private:
  void apply(const Action& a);
  void apply_one(const action::SetValue& a);
  void apply_one(const action::SetGait& a);
  void apply_one(const action::SetRule& a);
  void apply_one(const action::ResetToPreset& a);
  void apply_one(const action::Undo& a);
  void apply_one(const action::Redo& a);
  void apply_one(const action::Open& a);
  void apply_one(const action::Save& a);
  void apply_one(const action::SaveAs& a);
  void apply_one(const action::ExportTrust& a);
  void apply_one(const action::ExportTiming& a);
  void apply_one(const action::LoadOverlay& a);
  void apply_one(const action::ClearOverlay& a);
  void apply_one(const action::LoadRecordedCurve& a);
  void apply_one(const action::ClearRecordedCurve& a);
  void apply_one(const action::LoadRobot& a);
  void apply_one(const action::ClearRobot& a);
  void apply_one(const action::LoadJointLog& a);
  void apply_one(const action::ClearJointLog& a);
  void apply_one(const action::UseFittedGait& a);
  void apply_one(const action::StartOptimize& a);
  void apply_one(const action::CancelOptimize& a);
  void apply_one(const action::UseFrontGait& a);
  void take_optimize_progress();
  void take_joint_log_readout();
  void use_joint_log_readout(JointLogReadout readout);
  void compare_joint_log_with_gait();
  GaitPose pose_at(double phase) const;
  void apply_one(const action::Quit& a);
  void apply_one(const action::AnswerUnsaved& a);
  void apply_one(const action::NewFromPreset& a);
  void apply_one(const action::ChooseFile& a);
  void apply_one(const action::ExportFigure& a);
  void apply_one(const action::ExportCurveCsv& a);
  void apply_one(const action::OpenReplay& a);
  void apply_one(const action::SetReplayPhaseLog& a);
  void apply_one(const action::ShowOptimizedReplay& a);
  void apply_one(const action::DropFiles& a);
  void apply_one(const action::TogglePlay& a);
  void apply_one(const action::StepPhase& a);
  void apply_one(const action::SetPhase& a);
  void apply_one(const action::SetTheme& a);
  void apply_one(const action::SetUiScale& a);
  void apply_one(const action::MonitorScaleChanged& a);
  void apply_one(const action::ShowPanel& a);
  void apply_one(const action::ResetLayout& a);
  void apply_one(const action::ShowHelp& a);
  void apply_one(const action::DismissMessage& a);
  void apply_one(const action::ExportPlot& a);
  void load_replay();
  void keep_recovery_file();
  void report_error(const std::string& what);
  std::string initial_path_for(FilePurpose p) const;
  void take_file_choice();
  void layout_panels(PanelContext& c, float top);
  void trust_tabs(PanelContext& c);
  void tabbed_panel(PanelContext& c, ImVec2 pos, ImVec2 size, ImGuiCond cond);
  void advance_playback(double dt_s);
  void request_locomotion(bool now = false);
  void update_poses();

  CurveWorkspace workspace_;
  PanelCover cover_;  // panels that need no background or are hidden under another
  long long computed_revision_ = -1;
  bool robot_changed_ = false;
  std::future<JointLogReadout> joint_log_job_;
  // What a locomotion run is asked for, what the last request ran (cleared when it was
  // cancelled), and the inputs last seen with the frame time they first were.
  struct LocomotionInputs {
    Gait gait;
    std::shared_ptr<const RobotChain> robot;
    std::optional<TimingTable> timing;
    bool operator==(const LocomotionInputs&) const = default;
  };
  std::optional<LocomotionInputs> locomotion_requested_, locomotion_seen_;
  double locomotion_seen_since_s_ = 0.0;
  bool locomotion_pending_ = false;
  double frame_s_ = 0.0;  // the time of the frame being drawn
  long long joint_log_revision_ = -1;
  std::optional<std::pair<Gait, double>>
      timed_gait_;  // a fitted gait and its t0_s  // the document revision the readout compares
                    // with
  double posed_phase_ = -1.0;
  Pending pending_ = Pending::none;
  std::string pending_path_;  // the file to open, or the preset of a new document
  std::string recovery_dir_, recovery_file_;
  // "Save" answered for a gait with no file: the save-as chooser is asked, and the pending
  // action goes on only once that save succeeded (cancelled or failed: the question again).
  bool saving_before_pending_ = false;
  void go_on_with_pending();
  bool reset_layout_ = false;
  bool replay_was_open_ = false;   // last frame: the replay panel comes to the front on opening
  std::string replay_raised_for_;  // the input it was last brought to the front for
  float laid_out_scale_ = -1.0f;
  std::optional<bool> laid_out_tabbed_;  // the last frame's arrangement (layout_panels)
  bool replay_place_stale_ = false;      // reset while closed: placed again when it opens
  bool quit_confirmed_ = false;
};

}  // namespace gaittrust::gui
