#pragma once
// Choosing a file: the desktop's own chooser where there is one (zenity or kdialog, looked up on
// PATH at run time, never at build time), run as a child process so the frame loop keeps drawing,
// and the typed path, an ImGui modal that always works (no chooser installed, the chooser failed,
// or GAITTRUST_FILE_CHOOSER=typed). The XDG desktop portal is not used: Debian 12's zenity and
// kdialog cover GNOME and KDE without a D-Bus client.
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
};

enum class Chooser { typed, zenity, kdialog };

const char* purpose_title(FilePurpose p);
bool purpose_writes(FilePurpose p);
bool purpose_wants_folder(FilePurpose p);
// The program's name ("zenity"), "typed path" for the modal.
const char* chooser_name(Chooser c);

// GAITTRUST_FILE_CHOOSER (typed, zenity or kdialog) if set, else zenity, then kdialog, whichever
// is found first on PATH, else the typed path.
Chooser detect_chooser();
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
  ~FileDialog();  // ends a chooser still open (SIGTERM) and waits for it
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
  void fall_back(const std::string& why);
  std::optional<FileChoice> typed_frame();

  std::optional<FilePurpose> purpose_;
  bool typed_ = false, focus_field_ = false;
  std::unique_ptr<Child> child_;
  std::string fallback_reason_;
};

}  // namespace gaittrust::gui
