// The physics run's camera path as the simulator reads it between samples.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/sampled_camera_path.hpp"

using gaittrust::sim::SampledCameraPath;

namespace {

Eigen::Isometry3d sampled_pose(double x, double yaw_rad) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, 2.0 * x, -x);
  p.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return p;
}

SampledCameraPath three_samples() {
  return SampledCameraPath({0.0, 0.5, 2.0},
                           {sampled_pose(0.0, 0.0), sampled_pose(1.0, 0.4), sampled_pose(4.0, 1.0)},
                           [](double t) { return t - std::floor(t); });
}

}  // namespace

TEST(SampledCameraPath, AtASampleItsPoseExactly) {
  const SampledCameraPath path = three_samples();
  EXPECT_TRUE(path.world_from_camera(0.5).isApprox(sampled_pose(1.0, 0.4), 0.0));
  EXPECT_TRUE(path.world_from_camera(2.0).isApprox(sampled_pose(4.0, 1.0), 0.0));
  EXPECT_TRUE(path.world_from_camera(0.0).isApprox(sampled_pose(0.0, 0.0), 0.0));
}

TEST(SampledCameraPath, BetweenSamplesLinearPositionAndSlerpedOrientation) {
  const SampledCameraPath path = three_samples();
  // A quarter of the way from 0.5 s to 2 s: position 1 + 0.25 * 3, angle 0.4 + 0.25 * 0.6 about
  // the common axis (slerp of two turns about one axis turns about it uniformly).
  const Eigen::Isometry3d p = path.world_from_camera(0.875);
  const Eigen::Isometry3d want = sampled_pose(1.75, 0.55);
  EXPECT_LT((p.translation() - want.translation()).norm(), 1e-12);
  EXPECT_LT(Eigen::AngleAxisd(p.linear().transpose() * want.linear()).angle(), 1e-12);
}

TEST(SampledCameraPath, HeldBeforeTheFirstAndAfterTheLastSample) {
  const SampledCameraPath path = three_samples();
  EXPECT_TRUE(path.world_from_camera(-0.01).isApprox(sampled_pose(0.0, 0.0), 0.0));
  EXPECT_TRUE(path.world_from_camera(7.0).isApprox(sampled_pose(4.0, 1.0), 0.0));
  EXPECT_EQ(path.end_s(), 2.0);
  EXPECT_DOUBLE_EQ(path.phase_at(1.25), 0.25);  // the drive's phase, not the body's
}

TEST(SampledCameraPath, RefusesPathsItCannotRead) {
  const auto phase = [](double) { return 0.0; };
  EXPECT_THROW(SampledCameraPath({}, {}, phase), std::invalid_argument);
  EXPECT_THROW(SampledCameraPath({0.0, 1.0}, {sampled_pose(0, 0)}, phase), std::invalid_argument);
  EXPECT_THROW(SampledCameraPath({0.0, 0.0}, {sampled_pose(0, 0), sampled_pose(1, 0)}, phase),
               std::invalid_argument);
  EXPECT_THROW(SampledCameraPath({0.0}, {sampled_pose(0, 0)}, nullptr), std::invalid_argument);
}
