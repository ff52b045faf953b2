#include <imgui.h>

#include <cstdio>
#include <gaittrust/render/snake_view.hpp>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/row_layout.hpp"

namespace gaittrust::gui {

void snake_view_panel(PanelContext& c) {
  const Workbench& wb = c.wb;
  if (ImGui::Button("Top")) {
    c.view.camera.top();
  }
  item_tooltip("Look down from above (left drag orbits, right drag pans, the wheel zooms)");
  same_line_if_fits(button_width("Side"));
  if (ImGui::Button("Side")) {
    c.view.camera.side();
  }
  item_tooltip("Look from the side, the view level");
  same_line_if_fits(button_width("Front"));
  if (ImGui::Button("Front")) {
    c.view.camera.front();
  }
  item_tooltip("Look from the front, the view level");
  const char* ghosts_label = "ghosts (most aligned, most deviated)";
  same_line_if_fits(checkbox_width(ghosts_label));
  ImGui::Checkbox(ghosts_label, &c.view.ghosts);
  item_tooltip(
      "Also draw, faded, the poses of the cycle with the least and the largest head "
      "deviation");
  char where[64];
  std::snprintf(where, sizeof where, "phase %.3f  deviation %.2f deg", c.view.phase,
                wb.pose.deviation_deg);
  same_line_if_fits(text_width(where));
  ImGui::TextDisabled("%s", where);
  std::vector<const GaitPose*> ghosts;
  if (c.view.ghosts) {
    ghosts = {&wb.aligned_pose, &wb.deviated_pose};
  }
  c.drawn.view_deviation_deg = wb.pose.deviation_deg;
  // A URDF robot: its links as segments, the view scaled by its mean point spacing.
  render::SnakeViewStyle style;
  double length_m = wb.doc.gait().robot.module_length_m;
  if (wb.robot_active()) {
    style.links_as_segments = true;
    length_m = render::mean_point_spacing_m(wb.pose);
  }
  render::draw_snake_view("##snake", ImGui::GetContentRegionAvail(), wb.pose, ghosts, length_m,
                          c.view.camera, style, true);
}

}  // namespace gaittrust::gui
