// File > Open robot... headless (conventions.md 18): a URDF robot loaded through the action (as
// the menu and a drop queue it) moves the curve, the plot and the 3D view onto the robot, and the
// built-in chain comes back when it is cleared or when the gait's joint count differs.
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <memory>
#include <string>

#include "gui/dropped_file.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

namespace {

const std::string kLabSnake =
    std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/robots/lab_snake.urdf";

}  // namespace

TEST(RobotView, OpenRobotMovesCurveAndViewOntoItAndClearGoesBack) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.actions.push(gui::action::SetValue{"robot.joints", 12, 0.0, ""});
  imgui.frame(wb, 0);
  const double builtin_max = wb.curve.max_deviation_deg();
  ASSERT_EQ(wb.doc.gait().robot.joints, 12);
  EXPECT_FALSE(wb.robot_active());
  wb.actions.push(gui::action::LoadRobot{kLabSnake});
  imgui.frame(wb, 1);
  EXPECT_EQ(wb.message, "");
  ASSERT_TRUE(wb.robot_active());
  EXPECT_EQ(wb.robot_path, kLabSnake);
  const auto robot = std::make_shared<const RobotChain>(io::read_urdf_robot(kLabSnake, {}));
  const DeviationCurve expected = compute_curve(wb.doc.gait(), robot, wb.doc.rule().samples);
  EXPECT_EQ(wb.curve.deviation_deg, expected.deviation_deg);
  EXPECT_NE(wb.curve.max_deviation_deg(), builtin_max);
  EXPECT_EQ(wb.drawn.plot_max_deviation_deg, expected.max_deviation_deg());
  EXPECT_EQ(wb.pose.chain.positions.size(), 13u);  // the head and 12 joints' child links
  EXPECT_EQ(wb.drawn.view_deviation_deg,
            evaluate_pose(wb.doc.gait(), *robot, wb.view.phase).deviation_deg);
  // The timing panel follows the robot's curve (the same document revision).
  EXPECT_EQ(wb.timing.revision(), wb.doc.revision());
  wb.actions.push(gui::action::ClearRobot{});
  imgui.frame(wb, 2);
  EXPECT_FALSE(wb.robot);
  EXPECT_EQ(wb.curve.max_deviation_deg(), builtin_max);
}

TEST(RobotView, WrongJointCountIsAMessageNamingBothAndDropsAreToldByContent) {
  HeadlessImGui imgui;
  gui::Workbench wb;  // the default gait: 16 joints
  imgui.frame(wb, 0);
  wb.actions.push(gui::action::LoadRobot{kLabSnake});
  imgui.frame(wb, 1);
  EXPECT_FALSE(wb.robot);
  EXPECT_NE(wb.message.find("12"), std::string::npos) << wb.message;
  EXPECT_NE(wb.message.find("16"), std::string::npos) << wb.message;
  EXPECT_EQ(gui::classify_dropped_file(kLabSnake), gui::DroppedKind::robot);
  wb.actions.push(gui::action::DismissMessage{});
  wb.actions.push(gui::action::SetValue{"robot.joints", 12, 2.0, ""});
  imgui.frame(wb, 2);
  wb.actions.push(gui::action::DropFiles{{kLabSnake}});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, 3 + i);
  EXPECT_EQ(wb.message, "");
  EXPECT_TRUE(wb.robot_active());
}

TEST(RobotView, AGaitFileNamingItsRobotOpensOnIt) {
  Gait g = *find_preset("sidewind");
  g.robot.joints = 12;
  g.robot.source.urdf = kLabSnake;
  const std::string path =
      (std::filesystem::temp_directory_path() / "gaittrust_robot_view.gait.json").string();
  io::write_gait_file(path, g);
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.actions.push(gui::action::Open{path});
  for (int i = 0; i < 2; ++i) imgui.frame(wb, i);
  EXPECT_EQ(wb.message, "");
  EXPECT_TRUE(wb.robot_active());
  EXPECT_EQ(wb.pose.chain.positions.size(), 13u);
}
