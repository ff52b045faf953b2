#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <gaittrust/render/snake_view.hpp>
#include <numbers>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/row_layout.hpp"

namespace gaittrust::gui {

namespace {

// The travel arrow of the readout's run in the frame of `pose`: the simulated body's own (Play
// physics), else direction_deg from the gait pose's long axis on its x-y plane (counter-clockwise
// about the run's up, which is the chassis z or its opposite).
render::SnakeViewTravel travel_of(const LocomotionResult& r, const GaitPose& pose, bool physics,
                                  bool stale) {
  render::SnakeViewTravel t;
  t.stale = stale;
  if (!r.error.empty()) {
    return t;
  }
  if (physics) {
    t.path = r.path;
    t.direction = r.travel;
    return t;
  }
  if (r.travel.norm() > 0.0) {
    const double d = r.direction_deg * std::numbers::pi / 180.0;
    t.direction =
        pose.chassis.axes * Eigen::Vector3d(std::cos(d), r.chassis_z_up * std::sin(d), 0.0);
  }
  return t;
}

}  // namespace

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
  // Play physics: the simulated body at the run's sample, else the gait's pose.
  const auto& run = wb.locomotion.result();
  const std::optional<std::size_t> sample =
      c.view.play_physics ? wb.physics_sample() : std::nullopt;
  const GaitPose& pose = sample ? run->poses[*sample] : wb.pose;
  c.drawn.physics_sample_drawn = sample ? static_cast<long long>(*sample) : -1;
  char where[96];
  if (sample) {
    std::snprintf(where, sizeof where, "t %.2f s  phase %.3f  deviation %.2f deg",
                  run->time_s[*sample], c.view.phase, pose.deviation_deg);
  } else {
    std::snprintf(where, sizeof where, "phase %.3f  deviation %.2f deg", c.view.phase,
                  pose.deviation_deg);
  }
  same_line_if_fits(text_width(where));
  ImGui::TextDisabled("%s", where);
  locomotion_readout(c);
  std::vector<const GaitPose*> ghosts;
  if (c.view.ghosts && !sample) {
    ghosts = {&wb.aligned_pose, &wb.deviated_pose};
  }
  c.drawn.view_deviation_deg = pose.deviation_deg;
  // A URDF robot: its links as segments, the view scaled by its mean point spacing.
  render::SnakeViewStyle style;
  double length_m = wb.doc.gait().robot.module_length_m;
  if (wb.robot_active()) {
    style.links_as_segments = true;
    length_m = render::mean_point_spacing_m(wb.pose);
  }
  render::SnakeViewTravel travel;
  if (run) {
    travel = travel_of(*run, pose, sample.has_value(), wb.locomotion_stale());
  }
  c.drawn.travel_in_chassis = pose.chassis.axes.transpose() * travel.direction;
  render::draw_snake_view("##snake", ImGui::GetContentRegionAvail(), pose, ghosts, length_m,
                          c.view.camera, style, true, run ? &travel : nullptr);
}

}  // namespace gaittrust::gui
