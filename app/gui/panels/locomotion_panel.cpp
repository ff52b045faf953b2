// The Locomotion readout at the top of the 3D view (issue 23 section 7): the numbers of the
// physics run of the current gait, robot and timing (report.json's), greyed and marked while a
// newer run is on its way, and the switches of the run's timing and of Play physics.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/row_layout.hpp"

namespace gaittrust::gui {

namespace {

// The readout's numbers in one line (what `locomote` reports, rounded for reading).
std::string locomotion_numbers(const LocomotionResult& r) {
  char text[200];
  char cot[24] = "-";
  if (std::isfinite(r.cost_of_transport)) {
    std::snprintf(cot, sizeof cot, "%.2f", r.cost_of_transport);
  }
  std::snprintf(text, sizeof text, "%.3f m/cycle, %.3f m/s, %.0f deg, slip %.2f, CoT %s",
                r.distance_m_per_cycle, r.speed_m_s, r.direction_deg, r.slip, cot);
  return text;
}

}  // namespace

void locomotion_readout(PanelContext& c) {
  const Workbench& wb = c.wb;
  const LocomotionReadout& readout = wb.locomotion;
  const auto& r = readout.result();
  c.drawn.locomotion_shown_id = r ? r->id : -1;
  c.drawn.locomotion_shown_stale = wb.locomotion_stale();
  if (!locomotion_physics_built()) {
    ImGui::TextDisabled("Locomotion: physics not built");
    item_tooltip("This build has no MuJoCo (GAITTRUST_BUILD_PHYSICS, libmujoco-dev)");
    return;
  }
  std::string line = "Locomotion: ";
  if (!r) {
    line += "simulating...";
  } else if (!r->error.empty()) {
    line += r->error;
  } else {
    line += locomotion_numbers(*r);
  }
  if (r && wb.locomotion_stale()) {
    line += "  (updating)";
  }
  // Wrapped to the view's width (the numbers take two lines in the default layout).
  const bool dim = !r || wb.locomotion_stale() || !r->error.empty();
  if (dim) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  }
  ImGui::TextWrapped("%s", line.c_str());
  if (dim) {
    ImGui::PopStyleColor();
  }
  note_item(c, "locomotion readout");
  item_tooltip(
      "The gait on MuJoCo physics as gaittrust locomote runs it (4 cycles, the robot's limits), "
      "over cycles 2 to 4: distance per cycle and speed, the direction of travel against the "
      "body's long axis (counter-clockwise, the white arrow), slip, and cost of transport (CoT); "
      "recomputed in the background after each edit");
  ImGui::Checkbox("Play physics", &c.view.play_physics);
  note_item(c, "Play physics");
  item_tooltip(
      "Show the simulated body over its own path (playback runs the simulation's clock) instead "
      "of the gait's pose");
  const char* timed_label = "with the gait timing";
  same_line_if_fits(checkbox_width(timed_label));
  ImGui::Checkbox(timed_label, &c.view.locomotion_timed);
  item_tooltip("The simulation's phase follows the Gait timing tab's table (locomote --timing)");
}

}  // namespace gaittrust::gui
