// The Gait timing panel's logic without a window: its settings as document values (undo, --set,
// errors), in the session (round trip, older sessions), the table it shows and exports against
// the timing designer run directly, playback on the designed timing, and its frames drawn.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <limits>

#include "gui/scripted_run.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

namespace {

gui::action::SetValue set(const std::string& key, double v, double now_s) {
  return gui::action::SetValue{key, v, now_s, ""};
}

// The designer run directly on the workbench's curve and table, as `gaittrust timing` runs it.
TimingTable designed_directly(const gui::Workbench& wb, double base) {
  const TimingDesigner d(wb.curve, wb.table, wb.doc.timing().limit_deg_s());
  return d.design(base, wb.doc.gait().name, wb.table.sensor);
}

}  // namespace

TEST(TimingSettings, EditsAreUndoableSliderDragsMergeAndTheGaitStaysClean) {
  gui::Workbench wb;
  const TimingSettings before = wb.doc.timing();
  for (int i = 0; i < 10; ++i) {
    wb.actions.push(set("timing.blur_px", 1.0 + 0.1 * i, 5.0 + 0.02 * i));  // one drag
  }
  wb.actions.push(set("timing.rate", 1, 7.0));
  wb.actions.push(set("timing.average_cycles_per_s", 0.3, 8.0));
  wb.apply_actions(gui::Workbench::OnError::rethrow);
  EXPECT_DOUBLE_EQ(wb.doc.timing().blur_px, 1.9);
  EXPECT_EQ(wb.doc.timing().rate, TimingRateKind::average);
  EXPECT_FALSE(wb.doc.dirty());  // the gait file holds no timing
  ASSERT_TRUE(wb.doc.undo());
  EXPECT_DOUBLE_EQ(wb.doc.timing().average_cycles_per_s, before.average_cycles_per_s);
  ASSERT_TRUE(wb.doc.undo());
  EXPECT_EQ(wb.doc.timing().rate, TimingRateKind::base);
  ASSERT_TRUE(wb.doc.undo());
  EXPECT_EQ(wb.doc.timing(), before);
  EXPECT_FALSE(wb.doc.undo());
  ASSERT_TRUE(wb.doc.redo());
  EXPECT_DOUBLE_EQ(wb.doc.timing().blur_px, 1.9);
}

TEST(TimingSettings, OutOfRangeValuesAreRejectedNamingTheKey) {
  gui::Workbench wb;
  const TimingSettings before = wb.doc.timing();
  for (const auto& [key, v] :
       std::vector<std::pair<std::string, double>>{{"timing.blur_px", 0.0},
                                                   {"timing.exposure_s", -0.01},
                                                   {"timing.mode", 2},
                                                   {"timing.limit", 0.5},
                                                   {"timing.dwell_factor", 0.5},
                                                   {"timing.cycles_per_s", 0.0},
                                                   {"timing.camera_rate_hz", std::nan("")}}) {
    try {
      wb.doc.set_value(key, v, 0.0);
      ADD_FAILURE() << key << " = " << v << " passed";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "key " + key);
    }
  }
  EXPECT_EQ(wb.doc.timing(), before);
  EXPECT_FALSE(wb.doc.can_undo());
}

TEST(TimingSettings, SetOnTheCommandLineGoesThroughTheSliderPath) {
  gui::Workbench wb;
  gui::ScriptOptions opt;
  opt.set = {"timing.limit=1", "timing.max_speed_deg_s=42.5", "timing.mode=0"};
  gui::ScriptedRun run(opt, wb);
  EXPECT_EQ(wb.doc.timing().limit, TimingLimitKind::speed_deg_s);
  EXPECT_EQ(wb.doc.timing().max_speed_deg_s, 42.5);
  EXPECT_EQ(wb.doc.timing().mode, TimingMode::dwell);
  gui::ScriptOptions bad;
  bad.set = {"timing.focal_px=0"};
  try {
    gui::ScriptedRun fails(bad, wb);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("timing.focal_px"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--set"), std::string::npos) << e.what();
  }
}

TEST(TimingSession, RoundTripAndOlderSessionsStillRead) {
  gui::Workbench wb;
  wb.doc.set_value("timing.limit", 1, 0.0);
  wb.doc.set_value("timing.max_speed_deg_s", 33.25, 1.0);
  wb.doc.set_value("timing.exposure_s", 0.008, 2.0);
  wb.doc.set_value("timing.rate", 1, 3.0);
  wb.doc.set_value("timing.average_cycles_per_s", 0.4, 4.0);
  wb.doc.set_value("timing.camera_rate_hz", 60, 5.0);
  const std::string text = io::format_session(gui::session_of(wb));
  EXPECT_NE(text.find("\"limit\": \"speed_deg_s\""), std::string::npos) << text;
  gui::Workbench back;
  gui::apply_session(io::parse_session(text, "s.session.json"), "s.session.json", back);
  EXPECT_EQ(back.doc.timing(), wb.doc.timing());
  EXPECT_EQ(io::parse_session(text, "s"), gui::session_of(back));

  // A session written before the designer: only the dwell factor and the camera rate.
  const std::string gait =
      text.substr(text.find("\"gait\":"), text.find("\"gait_path\"") - text.find("\"gait\":"));
  const std::string rule =
      text.substr(text.find("\"rule\":"), text.find("\"view\"") - text.find("\"rule\":"));
  const std::string old = "{\"format\": \"gaittrust.session/1\", " + gait + rule +
                          "\"timing\": {\"dwell_factor\": 4.5, \"camera_rate_hz\": 25}}";
  const io::Session o = io::parse_session(old, "old.session.json");
  EXPECT_EQ(o.timing.mode, TimingMode::dwell);  // what it ran
  EXPECT_EQ(o.timing.dwell_factor, 4.5);
  EXPECT_EQ(o.timing.camera_rate_hz, 25);
  EXPECT_EQ(o.timing.blur_px, TimingSettings{}.blur_px);
  // With no timing at all: the defaults (the designer).
  const std::string none = "{\"format\": \"gaittrust.session/1\", " + gait +
                           rule.substr(0, rule.find_last_of('}') + 1) + "}";
  EXPECT_EQ(io::parse_session(none, "none.session.json").timing, TimingSettings{});

  auto error_of = [&](const std::string& timing) {
    try {
      io::parse_session(
          "{\"format\": \"gaittrust.session/1\", " + gait + rule + "\"timing\": " + timing + "}",
          "bad.session.json");
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("{\"mode\": \"fast\"}"), "key timing.mode");
  EXPECT_EQ(error_of("{\"mode\": \"designed\", \"blur_px\": 0}"), "key timing.blur_px");
  EXPECT_EQ(error_of("{\"exposure_s\": \"1/60\"}"), "key timing.exposure_s");
  EXPECT_EQ(error_of("{\"rate\": 1}"), "key timing.rate");
  EXPECT_EQ(error_of("{\"focus\": 3}"), "key timing.focus");
}

TEST(TimingModel, ShowsTheDesignersTableAndItsSummary) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.view.show_timing_tab = true;
  imgui.frame(wb, 0.0);
  ASSERT_TRUE(wb.timing.table()) << wb.timing.message();
  const TimingSettings& s = wb.doc.timing();
  ASSERT_EQ(s.mode, TimingMode::designed);
  EXPECT_EQ(*wb.timing.table(), designed_directly(wb, s.cycles_per_s));
  const gui::TimingSummary& m = wb.timing.summary();
  EXPECT_DOUBLE_EQ(m.uniform_cycle_time_s, 1.0 / s.cycles_per_s);
  EXPECT_GT(wb.timing.table()->cycle_time_s, m.uniform_cycle_time_s);  // slowing costs time
  EXPECT_NEAR(m.worst_blur_px, s.blur_px, 1e-4 * s.blur_px);           // at the limit, not above
  EXPECT_GT(m.uniform_worst_blur_px, s.blur_px);
  EXPECT_GT(m.trusted_frames_per_cycle, m.uniform_trusted_frames_per_cycle);

  // Every plotted speed at a trusted sample is within the limit; outside, it is the base rate's.
  const gui::TimingSeries& series = wb.timing.series();
  ASSERT_EQ(series.phase.size(), std::size_t(gui::TimingModel::kPlotSamples));
  int trusted = 0;
  for (std::size_t k = 0; k < series.phase.size(); ++k) {
    const int i =
        std::min(wb.curve.samples - 1, static_cast<int>(series.phase[k] * wb.curve.samples));
    if (wb.table.evaluate(wb.curve.phase(i)) > 0.0) {
      ++trusted;
      EXPECT_LE(series.speed_deg_s[k], s.limit_deg_s() * (1.0 + 1e-9)) << k;
    }
  }
  EXPECT_GT(trusted, 20);  // the slowed stretches take a good share of the time axis

  // An average rate: the base rate found makes a cycle last 1/A.
  wb.actions.push(set("timing.rate", 1, 1.0));
  wb.actions.push(set("timing.average_cycles_per_s", 0.3, 1.0));
  imgui.frame(wb, 1.0);
  ASSERT_TRUE(wb.timing.table()) << wb.timing.message();
  EXPECT_NEAR(wb.timing.table()->cycle_time_s, 1.0 / 0.3, 1e-9);
  EXPECT_EQ(*wb.timing.table(), designed_directly(wb, wb.timing.summary().base_cycles_per_s));
  // ... out of reach: no table, the reason instead, export refused, the frame still draws.
  wb.actions.push(set("timing.average_cycles_per_s", 5.0, 2.0));
  imgui.frame(wb, 2.0);
  EXPECT_FALSE(wb.timing.table());
  EXPECT_NE(wb.timing.message().find("average rate below"), std::string::npos)
      << wb.timing.message();
  wb.actions.push(gui::action::ExportTiming{"never.timing.json", io::TimingFileFormat::json});
  imgui.frame(wb, 3.0);
  EXPECT_FALSE(std::filesystem::exists("never.timing.json"));
  EXPECT_NE(wb.status.find("expected a timing to export"), std::string::npos) << wb.status;
}

TEST(TimingModel, RecomputesOnlyWhenTheDocumentChanged) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  imgui.frame(wb, 0.0);
  const long long r = wb.timing.revision();
  EXPECT_EQ(r, wb.doc.revision());
  const TimingTable* table = &*wb.timing.table();
  const double ms = wb.timing.compute_ms();
  for (int i = 1; i < 5; ++i) imgui.frame(wb, i * 0.1);
  EXPECT_EQ(wb.timing.revision(), r);
  EXPECT_EQ(&*wb.timing.table(), table);
  EXPECT_EQ(wb.timing.compute_ms(), ms);
  wb.actions.push(set("timing.blur_px", 3.0, 1.0));
  imgui.frame(wb, 1.0);
  EXPECT_EQ(wb.timing.revision(), wb.doc.revision());
  EXPECT_NE(wb.timing.revision(), r);
  EXPECT_EQ(*wb.timing.table(), designed_directly(wb, wb.doc.timing().cycles_per_s));
}

TEST(TimingModel, DwellFactorIsAChoiceAsATimingTable) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.actions.push(set("timing.mode", 0, 0.0));
  wb.actions.push(set("timing.dwell_factor", 3.0, 0.0));
  wb.actions.push(set("timing.cycles_per_s", 1.0, 0.0));
  imgui.frame(wb, 0.0);
  ASSERT_TRUE(wb.timing.table()) << wb.timing.message();
  const DwellTiming d = dwell_timing(wb.table, wb.doc.gait().temporal_freq_rad_s, 3.0, 30.0);
  EXPECT_NEAR(wb.timing.table()->cycle_time_s, d.cycle_time_s, 1e-12);
  EXPECT_NEAR(wb.timing.table()->trusted_time_share, d.trusted_time_share, 1e-12);
  EXPECT_NO_THROW(validate(*wb.timing.table(), "dwell"));
  // Inside a trusted interval the phase runs three times slower than outside.
  const TrustInterval& iv = wb.table.intervals.front();
  EXPECT_NEAR(wb.timing.table()->rate_cycles_per_s(iv.begin + 0.5 * iv.width()), 1.0 / 3.0, 1e-12);
}

TEST(TimingModel, PlaybackFollowsTheDesignedTimingAndExportWritesItsTable) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  imgui.frame(wb, 0.0);
  const TimingTable t = *wb.timing.table();
  wb.view.playing = true;
  wb.view.dwell_playback = true;
  wb.view.play_speed = 0.5;
  wb.view.phase = 0.2;
  // One cycle of playback lasts the designed cycle time divided by the speed.
  const int frames = 131;
  const double dt = t.cycle_time_s / wb.view.play_speed / frames;
  double now = 0.0;
  double slowest = 1.0, fastest = 0.0;
  for (int i = 0; i < frames; ++i) {
    const double before = wb.view.phase;
    ImGui::NewFrame();
    wb.frame(now += dt, dt);
    ImGui::Render();
    const double step = wrap_phase(wb.view.phase - before);
    slowest = std::min(slowest, step);
    fastest = std::max(fastest, step);
  }
  EXPECT_NEAR(wb.view.phase, 0.2, 1e-9);
  EXPECT_NEAR(fastest, t.base_cycles_per_s * 0.5 * dt, 1e-9);  // outside: the base rate
  EXPECT_LT(slowest, 0.5 * fastest);                           // inside: slowed

  const auto dir = std::filesystem::temp_directory_path() / "gaittrust_timing_panel_test";
  std::filesystem::create_directories(dir);
  for (auto f :
       {io::TimingFileFormat::json, io::TimingFileFormat::csv, io::TimingFileFormat::cpp}) {
    std::string name(1, 't');  // appended: GCC 12 warns falsely (-Wrestrict) on "t" + to_string
    name += std::to_string(static_cast<int>(f));
    const std::string path = (dir / name).string();
    wb.actions.push(gui::action::ExportTiming{path, f});
    imgui.frame(wb, now += dt);
    EXPECT_EQ(wb.last_export, path) << wb.status;
    EXPECT_EQ(io::read_text_file(path), io::format_timing(t, f));
  }
  std::filesystem::remove_all(dir);
}

TEST(TimingModel, NoTrustedPhaseIsAMessageInEitherMode) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.view.show_timing_tab = true;
  wb.actions.push(set("rule.threshold_deg", 0.0, 0.0));  // nothing is that well aligned
  imgui.frame(wb, 0.0);
  ASSERT_EQ(wb.table.trusted_fraction(), 0.0);
  EXPECT_FALSE(wb.timing.table());
  EXPECT_NE(wb.timing.message().find("expected a trusted interval"), std::string::npos)
      << wb.timing.message();
  wb.actions.push(set("timing.mode", 0, 1.0));
  imgui.frame(wb, 1.0);
  EXPECT_FALSE(wb.timing.table());
  EXPECT_NE(wb.timing.message().find("no trusted sample"), std::string::npos)
      << wb.timing.message();
  // Playback without a timing runs uniformly.
  wb.view.playing = true;
  wb.view.dwell_playback = true;
  wb.view.play_speed = 1.0;
  wb.view.phase = 0.0;
  imgui.frame(wb, 2.0);
  EXPECT_NEAR(wb.view.phase, std::fabs(wb.doc.gait().cycles_per_s()) / 60.0, 1e-12);
}

// With the robot's joint speed limit (the gait's robot.max_joint_speed_rad_s): the tab's table is
// the servo-feasible designer's (as `gaittrust timing` makes it by default), every plotted joint
// speed is under the limit, the plot's marks say where the warp is at it, and a limit the gait
// never reaches marks nothing.
TEST(TimingModel, JointSpeedLimitGivesTheServoFeasibleTableAndMarksWhereItHolds) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.view.show_timing_tab = true;
  wb.actions.push(set("robot.max_joint_speed_rad_s", 1.5, 0.0));  // sidewind peaks at 3.77 / cycle
  imgui.frame(wb, 0.0);
  ASSERT_TRUE(wb.timing.table()) << wb.timing.message();
  const TimingDesigner head(wb.curve, wb.table, wb.doc.timing().limit_deg_s());
  const ServoFeasibleDesigner servo(wb.doc.gait(), {1.5, std::numeric_limits<double>::infinity()},
                                    &head);
  EXPECT_EQ(*wb.timing.table(),
            servo.design_base(wb.doc.timing().cycles_per_s, wb.doc.gait().name, wb.table.sensor));
  const gui::TimingSummary& m = wb.timing.summary();
  EXPECT_EQ(m.joint_limit_rad_s, 1.5);
  EXPECT_EQ(m.highest_average_cycles_per_s, servo.highest_average_rate());
  const gui::TimingSeries& series = wb.timing.series();
  ASSERT_EQ(series.joint_speed_rad_s.size(), std::size_t(gui::TimingModel::kPlotSamples));
  double peak = 0.0, unwarped = 0.0;
  for (std::size_t k = 0; k < series.joint_speed_rad_s.size(); ++k) {
    peak = std::max(peak, series.joint_speed_rad_s[k]);
    unwarped = std::max(unwarped, series.unwarped_joint_rad_s[k]);
  }
  EXPECT_LE(peak, 1.5 * (1 + 1e-9));
  EXPECT_GT(unwarped, 1.5);  // the base rate alone would break it
  ASSERT_FALSE(series.at_joint_limit_s.empty());
  for (const auto& [a, b] : series.at_joint_limit_s) {
    const int k = std::min(
        static_cast<int>(a / wb.timing.table()->cycle_time_s * gui::TimingModel::kPlotSamples),
        gui::TimingModel::kPlotSamples - 1);
    EXPECT_GE(series.joint_speed_rad_s[k], 0.999 * 1.5);
    EXPECT_LT(a, b);
  }
  // A limit above every speed: the joint plot, no marks.
  wb.actions.push(set("robot.max_joint_speed_rad_s", 30.0, 1.0));
  imgui.frame(wb, 1.0);
  ASSERT_TRUE(wb.timing.table());
  EXPECT_FALSE(wb.timing.series().joint_speed_rad_s.empty());
  EXPECT_TRUE(wb.timing.series().at_joint_limit_s.empty());
  // An average rate above the highest: no table, the reason.
  wb.actions.push(set("robot.max_joint_speed_rad_s", 1.5, 2.0));
  wb.actions.push(set("timing.rate", 1, 2.0));
  wb.actions.push(set("timing.average_cycles_per_s", 2.0, 2.0));
  imgui.frame(wb, 2.0);
  EXPECT_FALSE(wb.timing.table());
  EXPECT_NE(wb.timing.message().find("the highest average rate is"), std::string::npos)
      << wb.timing.message();
  // No limit (0): the head designer's table, no joint plot.
  wb.actions.push(set("robot.max_joint_speed_rad_s", 0.0, 3.0));
  wb.actions.push(set("timing.rate", 0, 3.0));
  imgui.frame(wb, 3.0);
  ASSERT_TRUE(wb.timing.table());
  EXPECT_EQ(*wb.timing.table(), designed_directly(wb, wb.doc.timing().cycles_per_s));
  EXPECT_TRUE(wb.timing.series().joint_speed_rad_s.empty());
}
