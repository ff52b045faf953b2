// The physics loop's cancel flag (the workbench's newer edit stops the older run): a flag set
// from another thread stops a long run within moments, a flag set before the start stops it
// before the model is built, and an unset flag changes nothing (the run is the same bytes).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/physics/gait_drive.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <thread>

namespace gaittrust::physics {
namespace {

struct SidewindRun {
  Gait gait = *find_preset("sidewind");
  RobotChain chain = builtin_chain(gait.robot);
  GaitDrive drive = gait_drive(gait, gait.temporal_freq_rad_s);
  LocomotionSettings settings = gait_defaults(chain, &gait);
};

TEST(LocomotionCancel, AFlagSetMidRunStopsItAtOnce) {
  SidewindRun r;
  r.settings.duration_s = 1000.0;  // about 30 s of stepping on this machine, uncancelled
  std::atomic<bool> cancel{false};
  const auto start = std::chrono::steady_clock::now();
  std::thread setter([&cancel] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel.store(true);
  });
  EXPECT_THROW(
      run_locomotion(r.chain, r.drive.joints, r.settings, Eigen::Matrix3d::Identity(), &cancel),
      LocomotionCancelled);
  setter.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(s, 5.0);
}

TEST(LocomotionCancel, AFlagSetBeforeTheStartStopsItBeforeAnyStep) {
  SidewindRun r;
  r.settings.duration_s = 1000.0;
  std::atomic<bool> cancel{true};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(
      run_locomotion(r.chain, r.drive.joints, r.settings, Eigen::Matrix3d::Identity(), &cancel),
      LocomotionCancelled);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
}

TEST(LocomotionCancel, AnUnsetFlagGivesTheSameRun) {
  SidewindRun r;
  r.settings.duration_s = 1.0;
  std::atomic<bool> cancel{false};
  const LocomotionRun with =
      run_locomotion(r.chain, r.drive.joints, r.settings, Eigen::Matrix3d::Identity(), &cancel);
  const LocomotionRun without = run_locomotion(r.chain, r.drive.joints, r.settings);
  EXPECT_EQ(with.measured_rad, without.measured_rad);
  EXPECT_EQ(with.metrics.distance_m_per_cycle, without.metrics.distance_m_per_cycle);
}

}  // namespace
}  // namespace gaittrust::physics
