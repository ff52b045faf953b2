#include <imgui.h>

#include <gaittrust/render/snake_view.hpp>

#include "gui/panels.hpp"

namespace gaittrust::gui {

void snake_view_panel(PanelContext& c) {
  const Workbench& wb = c.wb;
  if (ImGui::Button("Top")) {
    c.view.camera.top();
  }
  ImGui::SameLine();
  if (ImGui::Button("Side")) {
    c.view.camera.side();
  }
  ImGui::SameLine();
  if (ImGui::Button("Front")) {
    c.view.camera.front();
  }
  ImGui::SameLine();
  ImGui::Checkbox("ghosts (most aligned, most deviated)", &c.view.ghosts);
  ImGui::SameLine();
  ImGui::TextDisabled("phase %.3f  deviation %.2f deg", c.view.phase, wb.pose.deviation_deg);
  std::vector<const GaitPose*> ghosts;
  if (c.view.ghosts) {
    ghosts = {&wb.aligned_pose, &wb.deviated_pose};
  }
  c.drawn.view_deviation_deg = wb.pose.deviation_deg;
  render::draw_snake_view("##snake", ImGui::GetContentRegionAvail(), wb.pose, ghosts,
                          wb.doc.gait().robot.module_length_m, c.view.camera,
                          render::SnakeViewStyle{}, true);
}

}  // namespace gaittrust::gui
