// The recorded-curve overlay and the speed artefacts on the deviation plot, headless: loaded
// through the action (as File > Overlay a recorded curve and a drop queue it), drawn (the plot
// reports the bins it drew), cleared; and sidewind with a lateral slope marks its two artefact
// samples and scales the speed axis to the rest.
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/slam/recorded_curve.hpp>

#include "../support/shared_helpers.hpp"
#include "gui/dropped_file.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

namespace {

// A recorded curve of 40 bins: the deviation 10 + 5 sin, its band 1 deg either side.
std::string recorded_csv() {
  RecordedCurve r;
  r.cycles_per_s = 0.5;
  r.cycles = 12.0;
  r.poses_used = 1200;
  for (int i = 0; i < 40; ++i) {
    RecordedBin b;
    b.cycles = 12;
    b.deviation_deg = 10.0 + 5.0 * std::sin(2.0 * std::numbers::pi * i / 40.0);
    b.deviation_min_deg = b.deviation_deg - 1.0;
    b.deviation_max_deg = b.deviation_deg + 1.0;
    b.speed_cycles = 12;
    b.angular_speed_deg_s = 100.0;
    r.bins.push_back(b);
  }
  return io::format_recorded_curve_csv(r, "+z", "+x");
}

}  // namespace

TEST(RecordedOverlay, LoadedThroughTheActionItIsDrawnAndClears) {
  const auto dir = test_support::fresh_temp_dir("gaittrust_recorded_overlay");
  const std::string path = (dir / "run.curve.csv").string();
  std::ofstream(path, std::ios::binary) << recorded_csv();
  HeadlessImGui imgui;
  gui::Workbench wb;
  imgui.frame(wb, 0);
  EXPECT_EQ(wb.drawn.plot_recorded_bins, 0);
  wb.actions.push(gui::action::LoadRecordedCurve{path});
  imgui.frame(wb, 1);
  ASSERT_TRUE(wb.recorded_curve.has_value());
  EXPECT_EQ(wb.recorded_curve_path, path);
  EXPECT_TRUE(wb.recorded_curve->recorded);
  EXPECT_EQ(wb.recorded_curve->deviation_max_deg.size(), 40u);
  EXPECT_EQ(wb.drawn.plot_recorded_bins, 40);  // drawn in the frame that loaded it
  wb.actions.push(gui::action::ClearRecordedCurve{});
  imgui.frame(wb, 2);
  EXPECT_FALSE(wb.recorded_curve.has_value());
  EXPECT_EQ(wb.drawn.plot_recorded_bins, 0);

  // Dropped: told by its content (the name says nothing), then drawn like the menu's.
  const std::string unnamed = (dir / "unnamed").string();
  std::filesystem::copy_file(path, unnamed);
  EXPECT_EQ(gui::classify_dropped_file(unnamed), gui::DroppedKind::curve_csv);
  wb.actions.push(gui::action::DropFiles{{unnamed}});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, 3 + i);
  EXPECT_EQ(wb.message, "");
  EXPECT_EQ(wb.recorded_curve_path, unnamed);
  EXPECT_EQ(wb.drawn.plot_recorded_bins, 40);

  // A broken one: the message names the file and the line, the loaded curve stays.
  std::string text = recorded_csv();
  const auto third_row = text.find("\n0.05,");
  ASSERT_NE(third_row, std::string::npos);
  text.replace(third_row + 1, 4, "0.07");  // row 2 (line 5) at the wrong phase
  const std::string bad = (dir / "bad.curve.csv").string();
  std::ofstream(bad, std::ios::binary) << text;
  wb.actions.push(gui::action::LoadRecordedCurve{bad});
  imgui.frame(wb, 10);
  EXPECT_NE(wb.message.find("bad.curve.csv: line 5"), std::string::npos) << wb.message;
  EXPECT_EQ(wb.recorded_curve_path, unnamed);
}

TEST(RecordedOverlay, SpeedArtefactsAreMarkedAndLeftOffTheAxis) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.actions.push(gui::action::SetGait{*find_preset("sidewind")});
  imgui.frame(wb, 0);
  EXPECT_EQ(wb.drawn.plot_speed_spikes, 0);
  const double plain_top = wb.drawn.plot_speed_axis_max_deg_s;
  EXPECT_GT(plain_top, 700.0);
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_slope_rad", 0.2, 1.0, ""});
  imgui.frame(wb, 1);
  double highest = 0.0;
  for (int i = 0; i < wb.curve.samples; ++i) {
    highest = std::max(highest, wb.curve.angular_speed_deg_s(i));
  }
  EXPECT_GT(highest, 100000.0);  // the two half-turn steps
  EXPECT_EQ(wb.drawn.plot_speed_spikes, 2);
  // The axis fits the rest of the curve (under 2 000 deg/s), not the artefacts.
  EXPECT_GT(wb.drawn.plot_speed_axis_max_deg_s, 1000.0);
  EXPECT_LT(wb.drawn.plot_speed_axis_max_deg_s, 3000.0);
}
