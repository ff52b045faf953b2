#include <imgui.h>

#include <gaittrust/timing.hpp>

#include "gui/panels.hpp"

namespace gaittrust::gui {

void timing_panel(PanelContext& c) {
  TimingInputs& timing = c.timing;
  const double freq = c.wb.doc.gait().temporal_freq_rad_s;
  ImGui::TextUnformatted("Gait timing (slow down where trusted)");
  const double one = 1.0, ten = 10.0, lo_rate = 1.0, hi_rate = 120.0;
  ImGui::SetNextItemWidth(-150);
  ImGui::SliderScalar("dwell factor", ImGuiDataType_Double, &timing.dwell_factor, &one, &ten,
                      "%.2fx");
  ImGui::SetNextItemWidth(-150);
  ImGui::SliderScalar("camera rate (Hz)", ImGuiDataType_Double, &timing.camera_rate_hz, &lo_rate,
                      &hi_rate, "%.0f");
  const DwellTiming t = dwell_timing(c.wb.table, freq, timing.dwell_factor, timing.camera_rate_hz);
  const DwellTiming plain = dwell_timing(c.wb.table, freq, 1.0, timing.camera_rate_hz);
  ImGui::Text("cycle time: %.3f s (without dwell %.3f s)", t.cycle_time_s, t.nominal_cycle_time_s);
  ImGui::Text("time trusted: %.1f %% (without dwell %.1f %%)", 100.0 * t.trusted_time_share,
              100.0 * plain.trusted_time_share);
  ImGui::Text("trusted frames/s: %.2f (without dwell %.2f)", t.trusted_frames_per_s,
              plain.trusted_frames_per_s);
}

}  // namespace gaittrust::gui
