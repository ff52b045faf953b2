#pragma once
// The XDG desktop portal's file chooser (org.freedesktop.portal.FileChooser, OpenFile and
// SaveFile) asked over the session bus with GIO's GDBus, on a thread of its own so the frame loop
// never waits for the bus or the user. Whether there is a portal is found out at run time: no
// session bus address in the environment means no connection is tried at all (GIO's own lookup
// could start a bus), and a bus without org.freedesktop.portal.Desktop answers "unavailable".
#include <memory>
#include <string>
#include <string_view>

namespace gaittrust::gui {

struct PortalQuestion {
  std::string title;
  bool save = false;           // SaveFile, else OpenFile
  bool folder = false;         // OpenFile of a folder ("directory")
  std::string current_folder;  // where the chooser starts ("": the portal's choice)
  std::string current_name;    // SaveFile: the proposed file name
};

struct PortalAnswer {
  enum class Kind {
    waiting,
    chosen,       // path is the chosen file
    cancelled,    // response 1: the user closed the chooser
    unavailable,  // no session bus or no portal on it: another chooser asks
    failed,       // an error or response 2: another chooser asks, reason says why
  };
  Kind kind = Kind::waiting;
  std::string path;
  std::string reason;
};

// DBUS_SESSION_BUS_ADDRESS, else unix:path=$XDG_RUNTIME_DIR/bus when that socket exists, else "".
std::string session_bus_address();

// The local path of a file:// URI, percent-decoded ("file:///a%20b" -> "/a b", an optional
// "localhost" host); "" for anything else (another scheme or host, a bad escape, a NUL).
std::string path_of_file_uri(std::string_view uri);

// One question to the portal, asked when constructed.
class PortalRequest {
 public:
  explicit PortalRequest(PortalQuestion q);
  // A question still open is withdrawn (Request.Close closes the portal's window) and the thread
  // joined; every bus call has a timeout, so this never waits for the user.
  ~PortalRequest();
  PortalRequest(const PortalRequest&) = delete;
  PortalRequest& operator=(const PortalRequest&) = delete;

  // Kind::waiting until the portal answered (or could not).
  PortalAnswer answer() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace gaittrust::gui
