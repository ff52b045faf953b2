#pragma once
// The workbench's own preferences, beside the document: theme, UI scale, which panels show, the
// folder the file chooser starts in. Saved with the session (io::SessionUi); changed only through
// actions (menus, keys, the panels' close buttons).
#include <string>

namespace gaittrust::gui {

enum class Theme { dark, light };

// The panels the View menu switches on and off.
enum class Panel { gait, view3d, deviation, trust, replay, status_bar };

struct PanelVisibility {
  bool gait = true, view3d = true, deviation = true, trust = true, status_bar = true;
  bool operator==(const PanelVisibility&) const = default;
};

struct UiSettings {
  Theme theme = Theme::dark;
  // 0: follow the monitor's content scale (glfwGetWindowContentScale); else this factor.
  double ui_scale = 0.0;
  PanelVisibility panels;
  std::string last_folder;  // where the file chooser starts; "" the working directory
  bool operator==(const UiSettings&) const = default;

  static constexpr double kMinScale = 0.5, kMaxScale = 4.0;
};

// The scale the UI is drawn at: the override if set, else the monitor's (at least kMinScale).
double effective_ui_scale(const UiSettings& ui, double monitor_scale);

}  // namespace gaittrust::gui
