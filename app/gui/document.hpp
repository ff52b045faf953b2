#pragma once
// The workbench's document: the gait being edited and the trust rule, with undo/redo over every
// edit, the unsaved-changes state and the file it belongs to. No window code: tests drive it
// headless, and the sliders, the command line's --set and the undo keys all go through it.
#include <deque>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/timing/timing_settings.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>
#include <vector>

namespace gaittrust::gui {

struct Snapshot {
  Gait gait;
  TrustRule rule;
  TimingSettings timing;  // the Gait timing panel's: undone with the rest, not in the gait file
  bool operator==(const Snapshot&) const = default;
};

class Document {
 public:
  Document();

  const Gait& gait() const { return current_.gait; }
  const TrustRule& rule() const { return current_.rule; }
  const TimingSettings& timing() const { return current_.timing; }
  // Grows on every change: views recompute when it moves.
  long long revision() const { return revision_; }

  // Sets a value by key path: a key of gait_parameters(), rule_parameters() or timing_parameters()
  // (gaittrust/model/parameter_registry.hpp), checked against the registry's valid range.
  // Edits of the same key less than kMergeSeconds apart are one undo step (a slider drag).
  // Throws InputError (and changes nothing) when the result would be invalid.
  void set_value(const std::string& key, double value, double now_s);
  double value(const std::string& key) const;
  // Replaces the whole gait or rule as one undo step (preset choice, reset).
  void set_gait(const Gait& gait);
  void set_rule(const TrustRule& rule);
  void set_timing(const TimingSettings& timing);
  void set_name(const std::string& name);

  bool can_undo() const { return !undo_.empty(); }
  std::size_t undo_steps() const { return undo_.size(); }
  bool can_redo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

  // Unsaved changes: the gait differs from the one last opened or saved.
  bool dirty() const { return !(current_.gait == saved_gait_); }
  const std::string& path() const { return path_; }
  const std::vector<std::string>& recent_files() const { return recent_; }

  // Open replaces the document (undo history cleared); save writes atomically. Both throw
  // InputError / OutputError and leave the document as it was.
  void open(const std::string& path);
  void save_as(const std::string& path);
  void save() { save_as(path_); }
  // A new document holding `gait` with no file yet (history cleared, nothing unsaved); the recent
  // files stay. Throws InputError (and changes nothing) for an invalid gait.
  void start_new(const Gait& gait);
  // Back to the gait last opened or saved (one undo step): "Discard changes".
  void discard_changes();
  // Listed once each, by absolute path (a relative and an absolute name of one file are one).
  void set_recent_files(const std::vector<std::string>& files);

  static constexpr double kMergeSeconds = 0.5;
  static constexpr std::size_t kMaxUndo = 100;
  static constexpr std::size_t kMaxRecent = 10;

 private:
  void push_undo(const std::string& key, double now_s);
  void remember_recent(const std::string& path);

  Snapshot current_;
  Gait saved_gait_;
  std::deque<Snapshot> undo_, redo_;
  std::string last_key_;
  double last_edit_s_ = -1e300;
  long long revision_ = 0;
  std::string path_;
  std::vector<std::string> recent_;
};

}  // namespace gaittrust::gui
