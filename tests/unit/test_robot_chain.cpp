// RobotChain and its curve (conventions.md section 18): the built-in chain expressed as a
// RobotChain gives the vectorised kernel's curve; rigid motions and scale change nothing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <memory>
#include <random>

#include "test_support.hpp"

using namespace gaittrust;

namespace {

std::shared_ptr<const RobotChain> shared(RobotChain chain) {
  return std::make_shared<const RobotChain>(std::move(chain));
}

double max_speed(const DeviationCurve& c) {
  double m = 0.0;
  for (double v : c.angular_speed_rad_cycle) {
    m = std::max(m, v);
  }
  return m;
}

// Deviation within tol_deg, angular speed within tol_deg of the peak's scale (in degrees).
void expect_same_curve(const DeviationCurve& a, const DeviationCurve& b, double tol_deg,
                       const std::string& what) {
  ASSERT_EQ(a.samples, b.samples) << what;
  ASSERT_EQ(a.angular_speed_rad_cycle.size(), b.angular_speed_rad_cycle.size()) << what;
  double dev = 0.0, speed = 0.0;
  for (int i = 0; i < a.samples; ++i) {
    dev = std::max(dev, std::fabs(a.deviation_deg[i] - b.deviation_deg[i]));
    speed = std::max(speed, std::fabs(a.angular_speed_rad_cycle[i] - b.angular_speed_rad_cycle[i]));
  }
  EXPECT_LE(dev, tol_deg) << what;
  // Speeds in deg per cycle: the same absolute tolerance relative to a 1 deg/cycle scale, and
  // never looser than 1e-9 of the peak.
  EXPECT_LE(speed * 180.0 / std::numbers::pi, std::max(tol_deg, 1e-9 * max_speed(a) * 57.3))
      << what;
}

}  // namespace

TEST(RobotChain, BuiltinChainGivesTheKernelsCurveOnPresetsAndMounts) {
  for (const char* name : {"sidewind", "slither", "rolling", "lateral_undulation",
                           "linear_progression", "rolling_helix"}) {
    Gait g = *find_preset(name);
    for (auto [pitch, yaw] : {std::pair{0.0, 0.0}, {30.0, 0.0}, {-20.0, 45.0}}) {
      g.robot.camera_mount.pitch_deg = pitch;
      g.robot.camera_mount.yaw_deg = yaw;
      const DeviationCurve kernel = compute_curve(g, 1000);
      const DeviationCurve chain = compute_curve(g, shared(builtin_chain(g.robot)), 1000);
      expect_same_curve(kernel, chain, 1e-9, std::string(name) + " pitch " + std::to_string(pitch));
    }
  }
}

TEST(RobotChain, BuiltinChainGivesTheKernelsCurveOnRandomGaits) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 20; ++trial) {
    const Gait g = test_support::random_gait(rng, 2 + trial * 3);
    const DeviationCurve kernel = compute_curve(g, 400);
    const DeviationCurve chain = compute_curve(g, shared(builtin_chain(g.robot)), 400);
    expect_same_curve(kernel, chain, 1e-9, "random gait " + std::to_string(trial));
  }
}

TEST(RobotChain, RigidMotionOfTheRootChangesNothing) {
  const Gait g = *find_preset("sidewind");
  RobotChain moved = builtin_chain(g.robot);
  moved.root_pose = Eigen::Translation3d(1.5, -2.0, 0.3) *
                    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  expect_same_curve(compute_curve(g, shared(builtin_chain(g.robot)), 500),
                    compute_curve(g, shared(moved), 500), 1e-9, "moved root");
}

TEST(RobotChain, StraightSnakeHasZeroDeviation) {
  const Gait g = test_support::straight_gait(12);
  const DeviationCurve c = compute_curve(g, shared(builtin_chain(g.robot)), 100);
  for (int i = 0; i < c.samples; ++i) {
    EXPECT_NEAR(c.deviation_deg[i], 0.0, 1e-9);
    EXPECT_NEAR(c.angular_speed_rad_cycle[i], 0.0, 1e-9);
  }
}

TEST(RobotChain, ScaleChangesNothing) {
  Gait g = *find_preset("slither");
  const DeviationCurve a = compute_curve(g, shared(builtin_chain(g.robot)), 300);
  g.robot.module_length_m *= 37.0;
  expect_same_curve(a, compute_curve(g, shared(builtin_chain(g.robot)), 300), 1e-9, "scaled");
}

TEST(RobotChain, SignsAndOffsetsMapTheGaitOntoTheJoints) {
  // Negating every joint's axis and its sign is the same robot.
  const Gait g = *find_preset("sidewind");
  RobotChain flipped = builtin_chain(g.robot);
  for (ChainJoint& j : flipped.joints) {
    j.axis = -j.axis;
    j.sign = -1.0;
  }
  expect_same_curve(compute_curve(g, shared(builtin_chain(g.robot)), 300),
                    compute_curve(g, shared(flipped), 300), 1e-9, "flipped signs");
  // An offset moves the curve away from the built-in one.
  RobotChain offset = builtin_chain(g.robot);
  offset.joints[3].offset_rad = 0.5;
  const DeviationCurve o = compute_curve(g, shared(offset), 300);
  EXPECT_GT(std::fabs(o.deviation_deg[0] - compute_curve(g, 300).deviation_deg[0]), 0.01);
}

TEST(RobotChain, CameraAxisRotationsMapZOntoTheAxis) {
  const std::pair<const char*, Eigen::Vector3d> axes[] = {
      {"+x", Eigen::Vector3d::UnitX()}, {"-x", -Eigen::Vector3d::UnitX()},
      {"+y", Eigen::Vector3d::UnitY()}, {"-y", -Eigen::Vector3d::UnitY()},
      {"+z", Eigen::Vector3d::UnitZ()}, {"-z", -Eigen::Vector3d::UnitZ()}};
  for (const auto& [name, v] : axes) {
    CameraAxis a;
    ASSERT_TRUE(parse_camera_axis(name, &a));
    EXPECT_STREQ(camera_axis_name(a), name);
    const Eigen::Matrix3d r = camera_axis_rotation(a);
    EXPECT_LT((r * Eigen::Vector3d::UnitZ() - v).norm(), 1e-15) << name;
    EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  }
  CameraAxis a;
  EXPECT_FALSE(parse_camera_axis("x", &a));
}

TEST(RobotChain, JointCountMustMatch) {
  const Gait g = *find_preset("sidewind");
  Robot r = g.robot;
  r.joints = 12;
  try {
    check_joint_count(g, builtin_chain(r), "robot.urdf");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("12"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("16"), std::string::npos) << e.what();
  }
}

TEST(RobotChain, LimitsAreTheSmallestJoints) {
  RobotChain c = builtin_chain(Robot{});
  EXPECT_TRUE(std::isinf(c.max_joint_speed_rad_s()));
  c.joints[2].velocity_rad_s = 3.0;
  c.joints[5].velocity_rad_s = 2.5;
  c.joints[7].effort_nm = 1.5;
  EXPECT_EQ(c.max_joint_speed_rad_s(), 2.5);
  EXPECT_EQ(c.max_joint_torque_nm(), 1.5);
}
