// locomote --render (docs/cli.md): the body's points a figure draws are the simulated body's (the
// chassis computed from them is the run's), and the figure shows the bodies it is given.
#include <gtest/gtest.h>

#include <gaittrust/model/presets.hpp>
#include <gaittrust/model/virtual_chassis.hpp>
#include <gaittrust/physics/body_points.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/render/locomotion_figure.hpp>
#include <numbers>

namespace gaittrust::physics {
namespace {

LocomotionRun sidewind_run(double seconds) {
  const Gait gait = *find_preset("sidewind");
  JointDrive drive;
  drive.command = [gait](double t, std::span<double> a) { gait.joint_angles_rad(t, a); };
  drive.cycles = [](double t) { return t; };
  LocomotionSettings s;
  s.duration_s = seconds;
  s.max_joint_speed_rad_s = kDefaultMaxJointSpeedRadS;
  s.max_joint_torque_nm = kDefaultMaxJointTorqueNm;
  return run_locomotion(builtin_chain(gait.robot), drive, s);
}

// The run's chassis is the virtual chassis of MuJoCo's link points; the same from body_points
// (the head's pose and the measured angles through the chain) to rounding, at every sample.
TEST(LocomotionFigure, BodyPointsAreTheSimulatedBodys) {
  const LocomotionRun run = sidewind_run(1.5);
  const RobotChain chain = builtin_chain(find_preset("sidewind")->robot);
  ASSERT_EQ(run.head.size(), run.time_s.size());
  double worst_origin = 0.0, worst_axis = 0.0;
  for (std::size_t i = 0; i < run.time_s.size(); i += 7) {
    const std::vector<Eigen::Vector3d> points = body_points(chain, run, i);
    ASSERT_EQ(points.size(), chain.points.size());
    const ChassisFrame frame = virtual_chassis(points, run.head[i].linear().col(0));
    worst_origin = std::max(worst_origin, (frame.origin - run.chassis[i].translation()).norm());
    // x toward the head in both: the long axis agrees in sign too.
    worst_axis = std::max(worst_axis, (frame.axes.col(0) - run.chassis[i].linear().col(0)).norm());
  }
  EXPECT_LT(worst_origin, 1e-9);
  EXPECT_LT(worst_axis, 1e-6);
  // The body moved: points taken at another sample would not match.
  EXPECT_GT((run.chassis.back().translation() - run.chassis.front().translation()).norm(), 0.3);
}

std::size_t pixels_of(const render::RgbaImage& image, ImU32 colour) {
  const std::uint8_t r = colour & 0xff, g = (colour >> 8) & 0xff, b = (colour >> 16) & 0xff;
  std::size_t n = 0;
  for (std::size_t p = 0; p + 3 < image.pixels.size(); p += 4) {
    n += image.pixels[p] == r && image.pixels[p + 1] == g && image.pixels[p + 2] == b;
  }
  return n;
}

// A body of 0.5 m at 0.025 m radius fills its colour over about its length x width in pixels;
// without it the colour is absent but for the legend's swatch.
TEST(LocomotionFigure, DrawsTheBodiesItIsGiven) {
  render::LocomotionFigureInput in;
  in.title = "test";
  in.path = {{0.0, 0.0}, {0.5, 0.2}, {1.0, 0.4}};
  in.last_cycle_begin = 1;
  render::LocomotionFigureBody body;
  body.label = "phase 0";
  body.points = {{0.0, 0.0}, {0.25, 0.0}, {0.5, 0.0}};
  const render::RgbaImage without = render::render_locomotion_figure(in);
  in.bodies.push_back(body);
  const render::RgbaImage with = render::render_locomotion_figure(in);
  ASSERT_EQ(with.width, 1200);
  ASSERT_EQ(with.height, 900);
  const ImU32 colour = render::locomotion_body_colour(0);
  EXPECT_EQ(pixels_of(without, colour), 0u);
  // The scale: the path's 1 m (x) over about 1100 px, so the body is about 550 x 27 px.
  const std::size_t filled = pixels_of(with, colour);
  EXPECT_GT(filled, 5000u);
  EXPECT_LT(filled, 40000u);
}

}  // namespace
}  // namespace gaittrust::physics
