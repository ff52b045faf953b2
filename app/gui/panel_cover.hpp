#pragma once
// Which of the workbench's panels need their own background, and which are hidden entirely under
// another one. On llvmpipe (software OpenGL) filling a panel's background costs as much as
// drawing what is in it, and the frame is already cleared to the panels' background colour:
// a panel with nothing below it needs no background of its own, and a panel that another one
// covers completely (the replay panel over the 3D view and the plot) need not be drawn at all.
// Decided from the windows' rectangles and display order of the last frame (ImGui keeps them),
// so a panel dragged over another one gets its background one frame later.
#include <imgui.h>

#include <string>
#include <vector>

namespace gaittrust::gui {

class PanelCover {
 public:
  // After ImGui::NewFrame, before any panel begins: the titles of the panels that may go without
  // a background or be skipped (ImGui window names, "###id" suffixes included).
  void plan(const std::vector<std::string>& titles);
  // Whether the panel is covered completely by a panel in front of it: then it is not drawn.
  bool hidden(const std::string& title) const;
  // ImGuiWindowFlags_NoBackground when no visible window lies below the panel, else 0.
  ImGuiWindowFlags background_flags(const std::string& title) const;
  // ImGuiWindowFlags_NoFocusOnAppearing for a panel that was skipped last frame, else 0: ImGui
  // focuses (brings to the front) a window that begins again after a frame without it, and a
  // panel coming back from under the replay panel must stay where it was in the display order.
  ImGuiWindowFlags return_flags(const std::string& title) const;

 private:
  struct Entry {
    std::string title;
    bool hidden = false;
    bool needs_background = true;
    bool skipped_last_frame = false;
  };
  const Entry* find(const std::string& title) const;
  std::vector<Entry> entries_;
  std::vector<ImGuiID> skipped_;  // the panels hidden this frame
};

}  // namespace gaittrust::gui
