// The workbench's Locomotion readout and Play physics, headless (issue 23 section 7): an edit
// starts a run off the UI thread once the edits settle (the frame that starts it returns while
// the run goes on, the readout marked stale; a drag starts none mid-motion), a newer edit cancels
// the older run and the older result is never taken,
// the numbers are `gaittrust locomote`'s report.json for the same gait (and the same timing
// table), and Play physics draws the run's simulated body at the run's time.
#include <gtest/gtest.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <nlohmann/json.hpp>
#include <thread>

#include "../support/scratch_files.hpp"
#include "../support/shared_helpers.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

namespace {

// Frames until the readout's newest run is done and the cancelled ones stopped (at most 60 s);
// `seen` gets every run id the 3D view showed.
void loco_frames_until_done(HeadlessImGui& imgui, gui::Workbench& wb, double& t,
                            std::vector<long long>* seen = nullptr) {
  for (int i = 0; i < 6000 && (wb.locomotion_pending() || wb.locomotion.running() ||
                               wb.locomotion.winding_down() > 0);
       ++i) {
    imgui.frame(wb, t += 0.01);
    if (seen) {
      seen->push_back(wb.drawn.locomotion_shown_id);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  imgui.frame(wb, t += 0.01);
}

// `gaittrust locomote` on the gait (and timing table) into dir; its report.json.
nlohmann::json loco_cli_report(const Gait& gait, const std::filesystem::path& dir,
                               const std::string& extra = "") {
  const std::string g = (dir / "g.gait.json").string();
  std::ofstream(g, std::ios::binary) << io::format_gait(gait);
  const std::string out = (dir / "run").string();
  const std::string cmd = std::string(GAITTRUST_CLI) + " locomote --gait " + g + extra + " --out " +
                          out + " 2> /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return nlohmann::json::parse(test_support::slurp(out + "/report.json"));
}

void expect_report_numbers(const nlohmann::json& report, const gui::LocomotionResult& r) {
  EXPECT_EQ(report.at("distance_m_per_cycle").get<double>(), r.distance_m_per_cycle);
  EXPECT_EQ(report.at("speed_m_s").get<double>(), r.speed_m_s);
  EXPECT_EQ(report.at("direction_deg").get<double>(), r.direction_deg);
  EXPECT_EQ(report.at("slip").get<double>(), r.slip);
  EXPECT_EQ(report.at("cost_of_transport").get<double>(), r.cost_of_transport);
  EXPECT_EQ(report.at("heading_change_deg_per_cycle").get<double>(),
            r.heading_change_deg_per_cycle);
}

// One frame that advances playback by dt_s.
void loco_frame_dt(gui::Workbench& wb, double t, double dt_s) {
  ImGui::NewFrame();
  wb.frame(t, dt_s);
  ImGui::Render();
}

}  // namespace

TEST(LocomotionReadout, AnEditStartsARunOffTheUiThreadAndItsNumbersAreLocomotes) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  loco_frames_until_done(imgui, wb, t);
  ASSERT_TRUE(wb.locomotion.result().has_value());
  EXPECT_EQ(wb.locomotion.result()->gait, wb.doc.gait());
  EXPECT_FALSE(wb.locomotion.stale());
  EXPECT_FALSE(wb.drawn.locomotion_shown_stale);
  const long long before = wb.locomotion.last_request_id();

  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.5, t, ""});
  imgui.frame(wb, t += 0.01);
  // The edit's run waits for the edits to settle; the older numbers are shown, marked stale.
  EXPECT_TRUE(wb.locomotion_pending());
  EXPECT_EQ(wb.locomotion.last_request_id(), before);
  EXPECT_TRUE(wb.drawn.locomotion_shown_stale);
  EXPECT_EQ(wb.drawn.locomotion_shown_id, before);
  const auto start = std::chrono::steady_clock::now();
  imgui.frame(wb, t += gui::Workbench::kLocomotionSettle_s);
  const double frame_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // The frame that started the run did not wait for it (a run takes some 150 ms of stepping, the
  // frame a few ms).
  EXPECT_EQ(wb.locomotion.last_request_id(), before + 1);
  EXPECT_FALSE(wb.locomotion_pending());
  EXPECT_TRUE(wb.locomotion.running());
  EXPECT_TRUE(wb.drawn.locomotion_shown_stale);
  EXPECT_EQ(wb.drawn.locomotion_shown_id, before);
  std::printf("frame with a run started: %.1f ms\n", frame_ms);
  // A frame without an edit starts none.
  imgui.frame(wb, t += 0.01);
  EXPECT_EQ(wb.locomotion.last_request_id(), before + 1);

  loco_frames_until_done(imgui, wb, t);
  const auto& r = wb.locomotion.result();
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->error, "");
  EXPECT_EQ(r->id, before + 1);
  EXPECT_EQ(r->gait.lateral.amplitude_rad, 0.5);
  EXPECT_FALSE(wb.drawn.locomotion_shown_stale);
  EXPECT_EQ(wb.drawn.locomotion_shown_id, r->id);
  std::printf("locomotion run: %.0f ms, %.4f m per cycle, direction %.1f deg\n", r->compute_ms,
              r->distance_m_per_cycle, r->direction_deg);
  EXPECT_GT(r->distance_m_per_cycle, 0.05);  // sidewinding moves

  const auto dir = test_support::fresh_temp_dir("gaittrust_locomotion_readout");
  expect_report_numbers(loco_cli_report(wb.doc.gait(), dir), *r);

  // The travel arrow lies in the gait pose's chassis x-y plane at direction_deg from its long
  // axis, counter-clockwise about the run's up.
  const Eigen::Vector3d& a = wb.drawn.travel_in_chassis;
  EXPECT_NEAR(a.norm(), 1.0, 1e-12);
  EXPECT_NEAR(a.z(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(r->chassis_z_up * a.y(), a.x()) * test_support::kDegPerRad,
              r->direction_deg, 1e-9);
}

TEST(LocomotionReadout, ANewerEditCancelsTheOlderRunWhoseResultIsNeverShown) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  imgui.frame(wb, t);
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.4, t, ""});
  imgui.frame(wb, t += 0.01);
  imgui.frame(wb, t += gui::Workbench::kLocomotionSettle_s);
  ASSERT_TRUE(wb.locomotion.running());
  const long long older = wb.locomotion.last_request_id();
  wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.7, t, ""});
  imgui.frame(wb, t += 0.01);
  // The 0.4 run is cancelled by the edit itself, before the 0.7 one starts.
  EXPECT_FALSE(wb.locomotion.running());
  EXPECT_TRUE(wb.locomotion_pending());
  EXPECT_TRUE(wb.drawn.locomotion_shown_stale);
  std::vector<long long> seen;
  loco_frames_until_done(imgui, wb, t, &seen);
  const long long newer = wb.locomotion.last_request_id();
  ASSERT_EQ(newer, older + 1);
  EXPECT_EQ(wb.locomotion.cancelled_runs(), 1);
  EXPECT_EQ(wb.locomotion.winding_down(), 0u);
  for (long long id : seen) {
    EXPECT_TRUE(id == -1 || id == newer) << id;  // never the cancelled 0.4 run
  }
  ASSERT_TRUE(wb.locomotion.result().has_value());
  EXPECT_EQ(wb.locomotion.result()->id, newer);
  EXPECT_EQ(wb.locomotion.result()->gait, wb.doc.gait());
  EXPECT_EQ(wb.locomotion.result()->gait.lateral.amplitude_rad, 0.7);
}

TEST(LocomotionReadout, ASliderDragStartsOneRunWhenItStops) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  loco_frames_until_done(imgui, wb, t);
  const long long before = wb.locomotion.last_request_id();
  // A drag at 60 frames a second for half a second: an edit every frame, no run started.
  for (int i = 1; i <= 30; ++i) {
    wb.actions.push(gui::action::SetValue{"lateral.amplitude_rad", 0.6 + 0.01 * i, t, ""});
    imgui.frame(wb, t += 1.0 / 60.0);
    EXPECT_EQ(wb.locomotion.last_request_id(), before) << i;
    EXPECT_TRUE(wb.drawn.locomotion_shown_stale) << i;
  }
  loco_frames_until_done(imgui, wb, t);
  EXPECT_EQ(wb.locomotion.last_request_id(), before + 1);
  EXPECT_EQ(wb.locomotion.cancelled_runs(), 0);
  EXPECT_EQ(wb.locomotion.result()->gait, wb.doc.gait());
}

TEST(LocomotionReadout, WithTheGaitTimingItIsLocomoteWithThatTable) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  wb.view.locomotion_timed = true;
  loco_frames_until_done(imgui, wb, t);
  ASSERT_TRUE(wb.timing.table().has_value()) << wb.timing.message();
  const auto& r = wb.locomotion.result();
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->error, "");
  EXPECT_TRUE(r->timed);
  const auto dir = test_support::fresh_temp_dir("gaittrust_locomotion_timed");
  const std::string table = (dir / "t.timing.json").string();
  io::write_timing_file(table, *wb.timing.table(), io::TimingFileFormat::json);
  ASSERT_EQ(io::read_timing_file(table), *wb.timing.table());  // the file is the table
  expect_report_numbers(loco_cli_report(wb.doc.gait(), dir, " --timing " + table), *r);
  // Off again: the gait's own rate, a run of its own.
  const long long timed_id = r->id;
  wb.view.locomotion_timed = false;
  imgui.frame(wb, t += 0.01);
  EXPECT_TRUE(wb.locomotion_pending());
  loco_frames_until_done(imgui, wb, t);
  EXPECT_EQ(wb.locomotion.last_request_id(), timed_id + 1);
  EXPECT_FALSE(wb.locomotion.result()->timed);
}

TEST(PlayPhysics, TheViewDrawsTheSimulatedBodyAtTheRunsTime) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  loco_frames_until_done(imgui, wb, t);
  const auto& r = wb.locomotion.result();
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->poses.size(), r->time_s.size());
  EXPECT_EQ(wb.drawn.physics_sample_drawn, -1);  // the gait's pose
  wb.view.play_physics = true;
  wb.view.physics_time_s = 2.5;
  imgui.frame(wb, t += 0.01);
  ASSERT_EQ(wb.drawn.physics_sample_drawn, 250);  // 100 samples a second
  EXPECT_NEAR(r->time_s[250], 2.5, 1e-9);
  const GaitPose& body = r->poses[250];
  EXPECT_EQ(wb.drawn.view_deviation_deg, body.deviation_deg);
  EXPECT_NE(wb.drawn.view_deviation_deg, wb.pose.deviation_deg);
  // The plot's cursor is the gait's own phase at the run's time there (omega t / 2 pi, wrapped).
  const double own = wb.doc.gait().temporal_freq_rad_s * r->time_s[250] / (2.0 * std::acos(-1.0));
  EXPECT_NEAR(std::remainder(wb.view.phase - own, 1.0), 0.0, 1e-12);
  // The body is where the run's chassis is: its points' mean is the chassis origin (the virtual
  // chassis' origin is the points' centroid), and it has moved from the start.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : body.chain.positions) {
    mean += p / static_cast<double>(body.chain.positions.size());
  }
  EXPECT_LT((mean - body.chassis.origin).norm(), 1e-9);
  EXPECT_EQ(body.chassis.origin, r->path[250]);
  EXPECT_GT((r->path[250] - r->path[0]).head<2>().norm(), 0.5);
  // The arrow is the run's travel on the floor, seen from the body's chassis.
  EXPECT_LT((body.chassis.axes * wb.drawn.travel_in_chassis - r->travel).norm(), 1e-12);
  EXPECT_NEAR(r->travel.z(), 0.0, 1e-15);
  // Playback runs the simulation's clock at the play speed, looping over the run.
  wb.view.playing = true;
  const double before = wb.view.physics_time_s;
  loco_frame_dt(wb, t += 0.01, 0.1);
  EXPECT_NEAR(wb.view.physics_time_s, before + wb.view.play_speed * 0.1, 1e-12);
  wb.view.physics_time_s = r->time_s.back() - 0.001;
  loco_frame_dt(wb, t += 0.01, 0.1);
  EXPECT_LT(wb.view.physics_time_s, 0.1);
}

TEST(LocomotionReadout, ARobotChangeRunsAgainOnItAsLocomoteRobotDoes) {
  const std::string urdf = test_support::kTestData + "robots/lab_snake.urdf";
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  wb.actions.push(gui::action::SetValue{"robot.joints", 12, 0.0, ""});
  loco_frames_until_done(imgui, wb, t);
  const long long builtin = wb.locomotion.last_request_id();
  ASSERT_TRUE(wb.locomotion.result().has_value());
  wb.actions.push(gui::action::LoadRobot{urdf});
  imgui.frame(wb, t += 0.01);
  ASSERT_TRUE(wb.robot_active()) << wb.status;
  EXPECT_TRUE(wb.locomotion_pending());  // the same gait, another robot
  loco_frames_until_done(imgui, wb, t);
  const auto& r = wb.locomotion.result();
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->error, "");
  EXPECT_EQ(r->id, builtin + 1);
  const auto dir = test_support::fresh_temp_dir("gaittrust_locomotion_robot");
  expect_report_numbers(loco_cli_report(wb.doc.gait(), dir, " --robot " + urdf), *r);
  // Back to the built-in chain: a run of its own again.
  wb.actions.push(gui::action::ClearRobot{});
  imgui.frame(wb, t += 0.01);
  EXPECT_TRUE(wb.locomotion_pending());
}
