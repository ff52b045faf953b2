#pragma once
// The workbench's side of sessions (core's io/session_file.hpp reads and writes the file): the
// mapping between the Workbench and io::Session, the restore of the last session on start, and
// its saving on change. Sessions live in the user's config directory ($XDG_CONFIG_HOME/gaittrust
// or ~/.config/gaittrust), beside ImGui's window layout.
#include <gaittrust/io/session_file.hpp>
#include <optional>
#include <string>

#include "gui/workbench.hpp"

namespace gaittrust::gui {

std::string config_dir();  // created if missing; "" if there is no home

// The gait's file and the replay panel's files, when session_dir (the session file's folder) is
// given: relative to it when they are in it or below it (the folder travels with its data),
// absolute otherwise (the session file alone travels). Without session_dir: as they are.
io::Session session_of(const Workbench& wb, const std::string& session_dir = "");
// Applies a (valid) session; relative paths are resolved against the folder of session_path. A
// gait file that is missing or no longer reads keeps the session's copy of the gait; replay files
// that no longer read leave the panel empty; the status bar and the message name the file.
void apply_session(const io::Session& session, const std::string& session_path, Workbench& wb);

// Restores the session at `path` if there is one. A corrupt session (bad JSON, wrong types, values
// out of range) is never applied, dropped or overwritten: it is renamed to PATH.bad, the status
// bar says why, and the workbench starts clean. Returns whether a session was restored.
bool restore_session(const std::string& path, Workbench& wb);

// The command line's FILE (a gait or a session): the last session at `session_path` is restored
// first, so its recent files, look, panels, folders and replay panel survive, then FILE opens as
// File > Open would open it. When the restored session holds unsaved changes, they are offered
// back first (Workbench::Pending::recovered_edit; a recovery file goes to SESSION_DIR/recovered)
// and the session file is not written until that is answered. A FILE that does not read throws
// InputError before anything is restored.
void open_at_start(const std::string& session_path, const std::string& file, Workbench& wb);

// Saves the session when it changed (the document, the view, the timing inputs, the replay
// panel's files), so that a crash or a killed process loses at most the last second; and on exit.
// Driven by the frames that run: the workbench draws frames only after input or while something
// plays, and each one may have changed the session; it is compared at most once every
// kMinIntervalS (so at most one write a second), and an idle window calls nothing at all. Nothing
// is written while Workbench::session_on_hold().
class SessionAutosave {
 public:
  explicit SessionAutosave(std::string path);     // "" saves nothing
  void after_frame(Workbench& wb, double now_s);  // a failed write goes to the status bar
  void flush(Workbench& wb);                      // on exit: whatever changed since the last write
  // Seconds from now_s until after_frame would compare a frame that ran since the last
  // comparison (0: now); infinity when no frame ran since then. An idle loop sleeps that long.
  double due_in_s(double now_s) const;
  const std::string& path() const { return path_; }

  static constexpr double kMinIntervalS = 1.0;

 private:
  void write(Workbench& wb, io::Session session);

  std::string path_, dir_;
  std::optional<io::Session> written_;
  double last_check_s_ = -1e300;
  bool pending_ = false;  // a frame ran since the last comparison
};

}  // namespace gaittrust::gui
