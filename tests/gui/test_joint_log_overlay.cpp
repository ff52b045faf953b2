// A joint log opened in the workbench, headless: the lab snake's measured sidewinding (tests/data/
// robots, 12 joints) on its URDF under a 12-joint sidewind gait. The measured curve is the one
// `curve --joint-log` computes and is drawn over the model curve; the readout's amplitude ratio
// and lag per joint equal `gait fit --against --report` on the same log and the gait's command;
// "Use fitted gait" is one undo step; the robot and the log come back with the session.
#include <gtest/gtest.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/session_file.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../support/shared_helpers.hpp"
#include "gui/dropped_file.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

namespace {

const std::string kData = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/robots/";
const std::string kUrdf = kData + "lab_snake.urdf";
const std::string kStates = kData + "lab_snake_states_sidewinding.csv";
const std::string kCommands = kData + "lab_snake_commands_sidewinding.csv";

// Frames until the readout's job is done (it runs off the UI thread).
void frames_until_read(HeadlessImGui& imgui, gui::Workbench& wb, double& t) {
  for (int i = 0; i < 3000 && (wb.joint_log_computing() || !wb.actions.empty() || i < 2); ++i) {
    imgui.frame(wb, t += 0.01);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // at most 30 s
  }
}

// The lab snake (a 12-joint sidewind gait on its URDF) told the gait of its command log (the
// command log opened and its fitted gait used), with its measured log open.
void open_lab_log(HeadlessImGui& imgui, gui::Workbench& wb, double& t) {
  wb.actions.push(gui::action::SetValue{"robot.joints", 12, 0.0, ""});
  imgui.frame(wb, t);
  wb.actions.push(gui::action::LoadRobot{kUrdf});
  wb.actions.push(gui::action::LoadJointLog{kCommands});
  frames_until_read(imgui, wb, t);
  ASSERT_TRUE(wb.joint_log.has_value()) << wb.status;
  wb.actions.push(gui::action::UseFittedGait{});
  wb.actions.push(gui::action::LoadJointLog{kStates});
  frames_until_read(imgui, wb, t);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(JointLogOverlay, MeasuredCurveDrawnAndReadoutEqualsTheCli) {
  const auto dir = test_support::fresh_temp_dir("gaittrust_joint_log_overlay");
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  open_lab_log(imgui, wb, t);
  ASSERT_EQ(wb.message, "");
  ASSERT_TRUE(wb.robot_active());
  ASSERT_TRUE(wb.joint_log.has_value()) << wb.status;
  ASSERT_TRUE(wb.recorded_curve.has_value());
  EXPECT_TRUE(wb.recorded_curve->recorded);  // with its band
  EXPECT_EQ(wb.recorded_curve_path, kStates);
  EXPECT_EQ(wb.drawn.plot_recorded_bins, wb.recorded_curve->curve.samples);
  EXPECT_GT(wb.drawn.plot_recorded_bins, 0);
  ASSERT_TRUE(wb.gait_t0_s().has_value());  // the command log's clock
  EXPECT_TRUE(wb.joint_log->command_timed);
  std::printf("joint log readout computed in %.1f ms\n", wb.joint_log->compute_ms);

  // The CLI on the same log, against the gait's command written as a command log.
  const std::string gait = (dir / "g.gait.json").string();
  const std::string cmd = (dir / "cmd.csv").string();
  const std::string report = (dir / "r.json").string();
  const std::string curve = (dir / "c.csv").string();
  std::ofstream(gait, std::ios::binary) << io::format_gait(wb.doc.gait());
  {
    const JointLog c =
        gui::command_log_of(wb.doc.gait(), wb.current_chain(), wb.joint_log->log, *wb.gait_t0_s());
    std::ofstream out(cmd, std::ios::binary);
    char cell[40];
    for (std::size_t r = 0; r < c.rows(); ++r) {
      for (double q : c.row(r)) {
        std::snprintf(cell, sizeof cell, "%.17g,", q);
        out << cell;
      }
      std::snprintf(cell, sizeof cell, "%.17g\n", c.time_s[r]);
      out << cell;
    }
  }
  const std::string cli = std::string(GAITTRUST_CLI);
  ASSERT_EQ(
      std::system((cli + " gait fit --joint-log " + kStates + " --robot " + kUrdf + " --like " +
                   gait + " --against " + cmd + " --report " + report + " > /dev/null 2>&1")
                      .c_str()),
      0);
  ASSERT_EQ(std::system((cli + " curve --joint-log " + kStates + " --robot " + kUrdf + " --gait " +
                         gait + " --out " + curve + " 2> /dev/null")
                            .c_str()),
            0);
  const auto rep = nlohmann::json::parse(read_all(report));
  const auto& joints = rep.at("joints");
  ASSERT_EQ(joints.size(), wb.joint_log->fit.joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointFit& f = wb.joint_log->fit.joints[j];
    ASSERT_TRUE(f.amplitude_ratio && f.lag_s);
    EXPECT_NEAR(joints[j].at("amplitude_ratio").get<double>(), *f.amplitude_ratio, 1e-9) << j;
    EXPECT_NEAR(joints[j].at("lag_s").get<double>(), *f.lag_s, 1e-9) << j;
  }
  // The log's servo (time constant 0.25 s, 2.5 rad/s, tests/data/robots/README.md) at 4 rad/s:
  // a first-order lag alone gives 1 / sqrt(2) = 0.707 and atan(1) / 4 = 0.196 s.
  EXPECT_GT(wb.joint_log->ratio_min, 0.6);
  EXPECT_LT(wb.joint_log->ratio_max, 0.8);
  EXPECT_GT(wb.joint_log->lag_min_s, 0.15);
  EXPECT_LT(wb.joint_log->lag_max_s, 0.3);
  // And the CLI against the real command log agrees with the readout against its fitted gait.
  ASSERT_EQ(
      std::system((cli + " gait fit --joint-log " + kStates + " --robot " + kUrdf + " --like " +
                   gait + " --against " + kCommands + " --report " + report + " > /dev/null 2>&1")
                      .c_str()),
      0);
  const auto real = nlohmann::json::parse(read_all(report)).at("joints");
  for (std::size_t j = 0; j < real.size(); ++j) {
    const JointFit& f = wb.joint_log->fit.joints[j];
    EXPECT_NEAR(real[j].at("amplitude_ratio").get<double>(), *f.amplitude_ratio, 0.01) << j;
    EXPECT_NEAR(real[j].at("lag_s").get<double>(), *f.lag_s, 0.005) << j;
  }
  const io::CurveCsv from_cli = io::read_curve_csv(curve);
  EXPECT_EQ(from_cli.curve.deviation_deg, wb.recorded_curve->curve.deviation_deg);
  EXPECT_EQ(from_cli.deviation_max_deg, wb.recorded_curve->deviation_max_deg);
}

TEST(JointLogOverlay, UseFittedGaitIsOneUndoStep) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  open_lab_log(imgui, wb, t);
  ASSERT_TRUE(wb.joint_log.has_value()) << wb.status;
  const Gait before = wb.doc.gait();
  wb.actions.push(gui::action::UseFittedGait{});
  imgui.frame(wb, t += 1);
  EXPECT_EQ(wb.message, "");
  EXPECT_FALSE(wb.doc.gait() == before);
  EXPECT_NEAR(wb.doc.gait().temporal_freq_rad_s, wb.joint_log->fit.gait.temporal_freq_rad_s, 1e-12);
  // Against the fitted gait the robot does what it is told.
  EXPECT_NEAR(wb.joint_log->ratio_min, 1.0, 0.05);
  EXPECT_NEAR(wb.joint_log->ratio_max, 1.0, 0.05);
  wb.actions.push(gui::action::Undo{});
  imgui.frame(wb, t += 1);
  EXPECT_TRUE(wb.doc.gait() == before);  // exactly, in one step
  EXPECT_LT(wb.joint_log->ratio_max, 0.8);
  wb.actions.push(gui::action::Undo{});  // and the step before: the command's fit, then preset
  imgui.frame(wb, t += 1);
  EXPECT_FALSE(wb.doc.gait() == before);
}

TEST(JointLogOverlay, DroppedTellsTheLogAndTheUrdfAndTheSessionKeepsThem) {
  const auto dir = test_support::fresh_temp_dir("gaittrust_joint_log_session");
  EXPECT_EQ(gui::classify_dropped_file(kStates), gui::DroppedKind::joint_log);
  EXPECT_EQ(gui::classify_dropped_file(kUrdf), gui::DroppedKind::robot);
  EXPECT_EQ(gui::classify_dropped_file(std::string(GAITTRUST_SOURCE_DIR) +
                                       "/tests/data/freiburg1_xyz-groundtruth.txt"),
            gui::DroppedKind::replay_input);  // TUM: space-separated, not a joint log
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  wb.actions.push(gui::action::SetValue{"robot.joints", 12, 0.0, ""});
  imgui.frame(wb, t);
  wb.actions.push(gui::action::DropFiles{{kStates, kUrdf}});  // the robot applies first
  frames_until_read(imgui, wb, t);
  ASSERT_EQ(wb.message, "");
  ASSERT_TRUE(wb.robot_active());
  ASSERT_TRUE(wb.joint_log.has_value()) << wb.status;

  const std::string session = (dir / "s.session.json").string();
  io::write_session_file(session, gui::session_of(wb, dir.string()));
  gui::Workbench back;
  gui::apply_session(io::read_session_file(session), session, back);
  frames_until_read(imgui, back, t);
  EXPECT_EQ(back.message, "");
  EXPECT_EQ(back.robot_path, kUrdf);
  EXPECT_EQ(back.joint_log_path, kStates);
  ASSERT_TRUE(back.joint_log.has_value());
  EXPECT_EQ(back.recorded_curve->curve.deviation_deg, wb.recorded_curve->curve.deviation_deg);
}
