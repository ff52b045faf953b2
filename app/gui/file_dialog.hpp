#pragma once
// Choosing a file: the desktop's own chooser where there is one, found at run time (never at
// build time), in this order: the XDG desktop portal's FileChooser when the session bus has
// org.freedesktop.portal.Desktop (gui/portal_chooser.hpp), else zenity or kdialog looked up on
// PATH, run as a child process; both wait beside the frame loop, which keeps drawing. Last, the
// typed path, an ImGui modal that always works (no chooser, the chooser failed, or
// GAITTRUST_FILE_CHOOSER=typed).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui/portal_chooser.hpp"

namespace gaittrust::gui {

// What the file is for; the answer becomes that purpose's action.
enum class FilePurpose {
  open,                 // a gait file or a session
  save_as,              // the gait
  export_trust,         // the trust table (format by extension)
  export_figure,        // PNG
  export_curve_csv,     // the deviation curve
  load_overlay,         // a trust table drawn over the plot
  load_recorded_curve,  // a curve CSV drawn over the plot
  open_replay,          // a TUM/KITTI trajectory or a g2o graph
  open_replay_folder,
  export_plot_png,  // the deviation plot's visible range as a figure
  export_plot_csv,  // ... as the curve CSV's rows in that range
  open_robot,       // a URDF robot description
  open_joint_log,   // a joint-log CSV: its measured curve and the gait fit's readout
};

enum class Chooser { typed, zenity, kdialog, portal };

const char* purpose_title(FilePurpose p);
bool purpose_writes(FilePurpose p);
bool purpose_wants_folder(FilePurpose p);
// The program's name ("zenity"), "desktop portal", "typed path" for the modal.
const char* chooser_name(Chooser c);

// GAITTRUST_FILE_CHOOSER (portal, zenity, kdialog or typed) if set; else the portal when there is
// a session bus address (whether the portal is on that bus, the first question finds out; then
// detect_program_chooser()); else detect_program_chooser().
Chooser detect_chooser();
// zenity, then kdialog, whichever is found first on PATH, else the typed path.
Chooser detect_program_chooser();
// The desktop chooser's argv for `purpose`, starting at `initial` (a folder, or a file path for
// the writing purposes).
std::vector<std::string> chooser_command(Chooser c, FilePurpose p, const std::string& initial);

struct FileChoice {
  FilePurpose purpose = FilePurpose::open;
  std::string path;
};

class FileDialog {
 public:
  FileDialog();
  ~FileDialog();  // ends a chooser still open (SIGTERM; the portal's Request.Close), waits for it
  FileDialog(const FileDialog&) = delete;
  FileDialog& operator=(const FileDialog&) = delete;

  // Unset: detected at the first ask (run time).
  std::optional<Chooser> chooser;

  // Asks for a file; a question already open is replaced.
  void ask(FilePurpose p, const std::string& initial_path);
  bool asking() const;
  std::optional<FilePurpose> purpose() const;
  // Once a frame, inside an ImGui frame: draws the typed-path modal or polls the chooser. Returns
  // the chosen path once; nothing while waiting or when cancelled.
  std::optional<FileChoice> frame();
  // Why the desktop chooser was not used last time ("" when it was): shown in the modal.
  const std::string& fallback_reason() const { return fallback_reason_; }
  std::string typed_path;  // the modal's field

 private:
  struct Child;
  void start(Chooser c);
  void fall_back(const std::string& why);
  std::optional<FileChoice> typed_frame();

  std::optional<FilePurpose> purpose_;
  Chooser running_ = Chooser::typed;  // the one asking now (the portal may hand over)
  bool typed_ = false, focus_field_ = false;
  std::unique_ptr<Child> child_;
  std::unique_ptr<PortalRequest> portal_;
  std::string initial_path_;
  std::string fallback_reason_;
};

}  // namespace gaittrust::gui
