#pragma once
// The workbench's one action path. Widgets, keyboard shortcuts, the unsaved-changes dialog, the
// window's close button, the command line's --set and --drag and the tests never change the
// document themselves: they push an Action here, and Workbench::apply_actions() applies the queue
// at one point of each frame (its start, before any panel reads the document), so every panel of
// a frame draws the same state. The model is MuJoCo simulate's pending actions.
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "gui/file_dialog.hpp"
#include "gui/optimize_settings.hpp"
#include "gui/ui_settings.hpp"

namespace gaittrust::gui {

namespace action {

// One value by key path (a slider, a typed value, --set, --drag). Edits of the same key less than
// Document::kMergeSeconds apart are one undo step. `origin` names who made the edit in error
// messages ("--set", "--drag"); empty for the workbench's own widgets.
struct SetValue {
  std::string key;
  double value = 0.0;
  double now_s = 0.0;
  std::string origin;
};
// The whole gait, as one undo step (a preset chosen, the first joint switched).
struct SetGait {
  Gait gait;
};
// The whole trust rule, as one undo step (its kind switched, its speed limit on or off).
struct SetRule {
  TrustRule rule;
};
// The gait back to the preset of its name.
struct ResetToPreset {};
struct Undo {};
struct Redo {};
// Opens a gait file or a session (*.session.json, or by its format); asks first when the gait has
// unsaved changes.
struct Open {
  std::string path;
};
// Saves to the document's file (or the typed path when it has none yet).
struct Save {
  std::string fallback_path;
};
struct SaveAs {
  std::string path;
};
// Writes the current trust table exactly as `gaittrust trust` would.
struct ExportTrust {
  std::string path;
  io::TrustFileFormat format = io::TrustFileFormat::json;
};
// Writes the Gait timing panel's table exactly as `gaittrust timing` would.
struct ExportTiming {
  std::string path;
  io::TimingFileFormat format = io::TimingFileFormat::json;
};
// A trust table file drawn over the plot for comparison.
struct LoadOverlay {
  std::string path;
};
struct ClearOverlay {};
// A curve CSV (`gaittrust curve --recording`, or a model's) drawn over the deviation plot: its
// mean deviation as a line and, for a recorded curve, the band from its min to its max.
struct LoadRecordedCurve {
  std::string path;
};
struct ClearRecordedCurve {};
// A robot from URDF (conventions.md 18) the gait is evaluated on; Clear: the built-in chain.
struct LoadRobot {
  std::string path;
};
struct ClearRobot {};
// A joint-log CSV (File > Open joint log..., or dropped): its measured curve over the model curve
// on the current robot, and the gait fit's readout against the current gait (gui/
// joint_log_readout.hpp). Clear: forgets it. UseFittedGait: the fitted gait replaces the gait,
// as one undo step.
struct LoadJointLog {
  std::string path;
};
struct ClearJointLog {};
struct UseFittedGait {};
// The Optimise panel: Run starts `optimize`'s search from the current gait and rule (on the
// current robot) in the background; Cancel stops it; a point of the front clicked replaces the
// gait with that point's, as one undo step (`what` names it in the status bar).
struct StartOptimize {
  OptimizeSettings settings;
};
struct CancelOptimize {};
struct UseFrontGait {
  Gait gait;
  std::string what;
};
// Quits; asks first when the gait has unsaved changes.
struct Quit {};
// The answer to the unsaved-changes question (asked by Open or Quit, and at start when the last
// session holds unsaved changes and a file is to be opened: keep_recovery_file writes them to a
// session file of their own, which Open recent lists, then opens the file).
struct AnswerUnsaved {
  enum class Choice { save, discard, cancel, keep_recovery_file } choice = Choice::cancel;
};

// ---- menus, keys, dialogs and drops ----

// A new, unsaved document holding the preset of this name; asks first when the gait has unsaved
// changes.
struct NewFromPreset {
  std::string name;
};
// Asks for a file for `purpose` (the desktop's chooser, else a typed path); the answer becomes the
// purpose's action (Open, SaveAs, ExportTrust, ...) in a later frame.
struct ChooseFile {
  FilePurpose purpose = FilePurpose::open;
};
// The 3D view and the deviation plot as a PNG, as `gaittrust render` draws them.
struct ExportFigure {
  std::string path;
};
// The deviation curve as `gaittrust curve` writes it.
struct ExportCurveCsv {
  std::string path;
};
// What the deviation plot shows, from its right-click menu: a PNG figure of the plot in `view`, or
// the rows of the curve CSV whose phase lies in the visible phase range.
enum class PlotExportFormat { png, csv };
struct ExportPlot {
  std::string path;
  PlotExportFormat format = PlotExportFormat::csv;
  render::PlotView view;
};
// Opens the replay panel on a TUM/KITTI trajectory, a g2o graph or a simulation folder and loads
// it (with the panel's phase source; the gait's rate and t0 when no phase log is given).
struct OpenReplay {
  std::string path;
  std::string groundtruth;  // optional: dropped together with the input
  std::string stamps;       // optional: KITTI's times.txt dropped with or after the poses
};
// The replay's phase log (a dropped `timestamp_s,phase` file); reloads a loaded replay.
struct SetReplayPhaseLog {
  std::string path;
};
// Files dropped on the window, each opened by what its content is (gui/dropped_file.hpp).
struct DropFiles {
  std::vector<std::string> paths;
};
// The replay's graphs drawn after their background optimisation (on) or as gated (off).
struct ShowOptimizedReplay {
  bool shown = true;
};
struct TogglePlay {};
// Moves the phase cursor by `delta` cycles (wrapped), or to `to` (Home, End).
struct StepPhase {
  double delta = 0.0;
};
struct SetPhase {
  double to = 0.0;
};
struct SetTheme {
  Theme theme = Theme::dark;
};
// 0 follows the monitor; else in [UiSettings::kMinScale, kMaxScale].
struct SetUiScale {
  double scale = 0.0;
};
// The window's content scale changed (another monitor, a desktop setting).
struct MonitorScaleChanged {
  double scale = 1.0;
};
struct ShowPanel {
  Panel panel = Panel::gait;
  bool shown = true;
};
// Every panel shown, at its default place and size.
struct ResetLayout {};
enum class HelpWindow { shortcuts, about };
struct ShowHelp {
  HelpWindow window = HelpWindow::shortcuts;
  bool shown = true;
};
// Closes the error message (its text stays in the status bar).
struct DismissMessage {};

}  // namespace action

using Action = std::variant<
    action::SetValue, action::SetGait, action::SetRule, action::ResetToPreset, action::Undo,
    action::Redo, action::Open, action::Save, action::SaveAs, action::ExportTrust,
    action::LoadOverlay, action::ClearOverlay, action::Quit, action::AnswerUnsaved,
    action::ExportTiming, action::NewFromPreset, action::ChooseFile, action::ExportFigure,
    action::ExportCurveCsv, action::OpenReplay, action::SetReplayPhaseLog,
    action::ShowOptimizedReplay, action::DropFiles, action::TogglePlay, action::StepPhase,
    action::SetPhase, action::SetTheme, action::SetUiScale, action::MonitorScaleChanged,
    action::ShowPanel, action::ResetLayout, action::ShowHelp, action::DismissMessage,
    action::ExportPlot, action::LoadRecordedCurve, action::ClearRecordedCurve, action::LoadRobot,
    action::ClearRobot, action::LoadJointLog, action::ClearJointLog, action::UseFittedGait,
    action::StartOptimize, action::CancelOptimize, action::UseFrontGait>;

// First in, first out. Only the workbench takes from it.
class ActionQueue {
 public:
  void push(Action a) { pending_.push_back(std::move(a)); }
  bool empty() const { return pending_.empty(); }
  std::size_t size() const { return pending_.size(); }
  // Everything queued so far; actions pushed while these apply wait for the next take().
  std::vector<Action> take() { return std::exchange(pending_, {}); }

 private:
  std::vector<Action> pending_;
};

}  // namespace gaittrust::gui
