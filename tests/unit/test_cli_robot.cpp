// `--robot FILE.urdf` on the commands that evaluate a gait (conventions.md 18, cli.md): a URDF
// robot gives its own curve, and a wrong joint count or a bad option exits 2 naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <string>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"
#include "urdf_samples.hpp"

using namespace gaittrust;
using test_support::run;
using test_support::scratch;

using test_support::contains;

namespace {

const std::string kLabSnakeArg =
    "'" + std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/robots/lab_snake.urdf'";

// sidewind with 12 joints (lab_snake's count), written to the scratch folder.
std::string sidewind_12() {
  Gait g = *find_preset("sidewind");
  g.name = "sidewind-like-12-joint";
  g.robot.joints = 12;
  const std::string path = (scratch() / "sidewind-like-12-joint.gait.json").string();
  io::write_gait_file(path, g);
  return "'" + path + "'";
}

}  // namespace

TEST(CliRobot, CurveOnTheLabSnakeDiffersFromTheBuiltinChain) {
  const std::string gait = sidewind_12();
  const auto builtin = run("curve --gait " + gait + " --samples 100");
  const auto urdf = run("curve --gait " + gait + " --robot " + kLabSnakeArg + " --samples 100");
  ASSERT_EQ(builtin.code, 0) << builtin.err;
  ASSERT_EQ(urdf.code, 0) << urdf.err;
  EXPECT_NE(builtin.out, urdf.out);
  EXPECT_TRUE(contains(urdf.out, "phase,deviation_deg,angular_speed_deg_s\n"));
}

TEST(CliRobot, TrustSummarySweepTimingAndRenderTakeTheRobot) {
  const std::string gait = sidewind_12();
  const auto trust =
      run("trust --gait " + gait + " --robot " + kLabSnakeArg + " --threshold-deg 20");
  ASSERT_EQ(trust.code, 0) << trust.err;
  EXPECT_TRUE(contains(trust.out, "\"format\": \"gaittrust.trust/1\"")) << trust.out;
  EXPECT_NE(trust.out, run("trust --gait " + gait + " --threshold-deg 20").out);
  const auto summary = run("summary --gait " + gait + " --robot " + kLabSnakeArg);
  ASSERT_EQ(summary.code, 0) << summary.err;
  EXPECT_TRUE(contains(summary.out, "robot: URDF robot 'lab_snake'")) << summary.out;
  const auto sweep =
      run("sweep --gait " + gait + " --robot " + kLabSnakeArg +
          " --vary lateral.amplitude_rad=0.2:0.6:3 --threshold-deg 20 --samples 100");
  ASSERT_EQ(sweep.code, 0) << sweep.err;
  EXPECT_NE(sweep.out,
            run("sweep --gait " + gait +
                " --vary lateral.amplitude_rad=0.2:0.6:3 --threshold-deg 20 --samples 100")
                .out);
  const auto vary_joints = run("sweep --gait " + gait + " --robot " + kLabSnakeArg +
                               " --vary robot.joints=10:12:3 --threshold-deg 20 --samples 100");
  EXPECT_EQ(vary_joints.code, 2);
  const std::string timing_args =
      " --threshold-deg 30 --max-speed-deg-s 200 --cycles-per-s 0.5 --samples 200";
  const auto timing = run("timing --gait " + gait + " --robot " + kLabSnakeArg + timing_args);
  ASSERT_EQ(timing.code, 0) << timing.err;
  EXPECT_NE(timing.out, run("timing --gait " + gait + timing_args).out);
  const std::string png = (scratch() / "robot.png").string();
  const auto render = run("render --gait " + gait + " --robot " + kLabSnakeArg + " --out '" + png +
                          "' --size 320x240");
  ASSERT_EQ(render.code, 0) << render.err;
  EXPECT_TRUE(std::filesystem::exists(png));
}

TEST(CliRobot, WrongJointCountExits2NamingBothNumbers) {
  const auto r = run("curve --preset sidewind --robot " + kLabSnakeArg);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "12")) << r.err;
  EXPECT_TRUE(contains(r.err, "16")) << r.err;
  EXPECT_TRUE(contains(r.err, "lab_snake.urdf")) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliRobot, BadRobotOptionsExit2) {
  const std::string gait = sidewind_12();
  const auto axis = run("curve --gait " + gait + " --robot " + kLabSnakeArg + " --camera-axis up");
  EXPECT_EQ(axis.code, 2);
  EXPECT_TRUE(contains(axis.err, "--camera-axis")) << axis.err;
  const auto link = run("curve --gait " + gait + " --head-link module_0_in");
  EXPECT_EQ(link.code, 2);
  EXPECT_TRUE(contains(link.err, "--robot")) << link.err;
  const auto missing =
      run("curve --gait " + gait + " --robot " + kLabSnakeArg + " --tip-link nope");
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.err, "tip link nope")) << missing.err;
  // A curve CSV or a recording has no robot: the flag is an error, not ignored.
  const std::string csv = (scratch() / "robot-curve.csv").string();
  ASSERT_EQ(run("curve --gait " + gait + " --samples 50 --out '" + csv + "'").code, 0);
  EXPECT_EQ(run("trust --curve '" + csv + "' --robot " + kLabSnakeArg + " --threshold-deg 20").code,
            2);
  EXPECT_EQ(run("curve --recording x.tum --phase-log p.csv --robot " + kLabSnakeArg).code, 2);
  const std::string bad = (scratch() / "bad.urdf").string();
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("<robot name=\"r\"><link name=\"a\"/><link", f);
    std::fclose(f);
  }
  const auto broken = run("curve --gait " + gait + " --robot '" + bad + "'");
  EXPECT_EQ(broken.code, 2);
  EXPECT_TRUE(contains(broken.err, "bad.urdf")) << broken.err;
  // One line: urdfdom's console output is captured into our message.
  EXPECT_EQ(std::count(broken.err.begin(), broken.err.end(), '\n'), 1) << broken.err;
}

TEST(CliRobot, GaitFileNamingAUrdfIsUsed) {
  Gait g = *find_preset("sidewind");
  g.robot.joints = 12;
  g.robot.source.urdf = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/robots/lab_snake.urdf";
  const std::string path = (scratch() / "named-robot.gait.json").string();
  io::write_gait_file(path, g);
  const auto named = run("curve --gait '" + path + "' --samples 50");
  const auto flag =
      run("curve --gait " + sidewind_12() + " --robot " + kLabSnakeArg + " --samples 50");
  ASSERT_EQ(named.code, 0) << named.err;
  EXPECT_EQ(named.out, flag.out);
}
