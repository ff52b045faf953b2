#pragma once
// What the workbench restores on start (formats.md, `gaittrust.session/1`): the gait being edited
// (even unsaved), its file, the trust rule, the view, the recent files, the replay panel's files. Stored in the user's config
// directory ($XDG_CONFIG_HOME/gaittrust or ~/.config/gaittrust), beside ImGui's window layout.
#include <string>

#include "gui/workbench.hpp"

namespace gaittrust::gui {

std::string config_dir();  // created if missing; "" if there is no home

// The replay panel's files are stored relative to session_dir (the session file's folder) when
// given, so a session travels with its data; they are resolved against the session's folder on
// apply.
std::string format_session(const Workbench& wb, const std::string& session_dir = "");
// Applies a session to the workbench; throws InputError on a malformed file.
void apply_session(const std::string& text, const std::string& source, Workbench& wb);

}  // namespace gaittrust::gui
