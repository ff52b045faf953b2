#pragma once
// The workbench's one action path. Widgets, keyboard shortcuts, the unsaved-changes dialog, the
// window's close button, the command line's --set and --drag and the tests never change the
// document themselves: they push an Action here, and Workbench::apply_actions() applies the queue
// at one point of each frame (its start, before any panel reads the document), so every panel of
// a frame draws the same state. The model is MuJoCo simulate's pending actions.
#include <gaittrust/gait.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/trust.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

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
// Opens a gait file; asks first when the gait has unsaved changes.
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
// Quits; asks first when the gait has unsaved changes.
struct Quit {};
// The answer to the unsaved-changes question (asked by Open or Quit).
struct AnswerUnsaved {
  enum class Choice { save, discard, cancel } choice = Choice::cancel;
};

}  // namespace action

using Action =
    std::variant<action::SetValue, action::SetGait, action::SetRule, action::ResetToPreset,
                 action::Undo, action::Redo, action::Open, action::Save, action::SaveAs,
                 action::ExportTrust, action::LoadOverlay, action::ClearOverlay, action::Quit,
                 action::AnswerUnsaved, action::ExportTiming>;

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
