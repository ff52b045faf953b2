// The simulation's ground truth: the pseudo motion model of the paper (issue 5, point 1).
#include <gtest/gtest.h>

#include <gaittrust/curve.hpp>
#include <gaittrust/motion_model.hpp>
#include <gaittrust/pose.hpp>
#include <gaittrust/presets.hpp>
#include <gaittrust/timing.hpp>
#include <gaittrust/trust.hpp>

#include "reference_model.hpp"

using namespace gaittrust;

TEST(MotionModel, OpticalAxisAgainstWorldXIsTheHeadDeviation) {
  // Every frame of 20 s at 30 fps, both presets, both directions: the angle between the camera's
  // optical axis (z) and world +x equals the curve kernel's deviation at that frame's phase.
  for (const char* name : {"slither", "sidewind"}) {
    const Gait g = *find_preset(name);
    for (auto dir : {MotionDirection::forward, MotionDirection::sideways}) {
      const MotionModel m(g, dir, 0.05, 0.05);
      for (int k = 0; k < 600; ++k) {
        const double t = k / 30.0;
        const double phase = m.phase_at(t);
        const Eigen::Vector3d z = m.world_from_camera(t).linear().col(2);
        // The independent reference model (tests/unit/reference_model.hpp) at this phase.
        const auto c = reference::chain(reference::angles(g, phase), g.robot.module_length_m);
        const Eigen::Matrix3d v = reference::chassis(c.p, c.p[0], c.r[0].col(0));
        const Eigen::Vector3d d = (c.r[0] * reference::mount(g)).col(2);
        const double expected = reference::deg(std::acos(std::clamp(v.col(0).dot(d), -1.0, 1.0)));
        EXPECT_NEAR(angle_between_deg(z, Eigen::Vector3d::UnitX()), expected, 1e-5)
            << name << " t=" << t;
        EXPECT_NEAR(evaluate_pose(g, phase).deviation_deg, expected, 1e-5);
      }
    }
  }
}

TEST(MotionModel, ChassisMovesAtConstantSpeedWithAxesFixed) {
  const MotionModel fwd(*find_preset("slither"), MotionDirection::forward, 0.1, 0.04);
  const MotionModel side(*find_preset("sidewind"), MotionDirection::sideways, 0.1, 0.04);
  for (double t : {0.0, 1.3, 7.0}) {
    EXPECT_TRUE(
        fwd.world_from_chassis(t).translation().isApprox(Eigen::Vector3d(0.1 * t, 0, 0.04)));
    EXPECT_TRUE(
        side.world_from_chassis(t).translation().isApprox(Eigen::Vector3d(0, 0.1 * t, 0.04)));
    EXPECT_TRUE(fwd.world_from_chassis(t).linear().isIdentity());
  }
  // Phase from the gait's temporal frequency: one cycle per 2 pi / omega seconds.
  const double period_s = 2 * std::numbers::pi / find_preset("slither")->temporal_freq_rad_s;
  EXPECT_NEAR(fwd.phase_at(0.25 * period_s), 0.25, 1e-12);
  EXPECT_NEAR(fwd.phase_at(3.6 * period_s), 0.6, 1e-9);
}

TEST(MotionModel, DwellSlowsThePhaseInsideTrustedRegions) {
  // Trusted [0.2, 0.3): with a dwell factor 4 the cycle lasts 0.9 + 0.4 = 1.3 nominal cycles and
  // the share of time with G > 0 is 0.4 / 1.3, as dwell_timing says.
  Gait g = *find_preset("sidewind");
  TrustTable t;
  t.intervals = {{0.2, 0.3, 1.0}};
  const MotionModel m(g, MotionDirection::sideways, 0.05, 0.05, t, 4.0);
  const double nominal_s = 2 * std::numbers::pi / g.temporal_freq_rad_s;
  const double cycle_s = 1.3 * nominal_s;
  const double end = m.phase_at(cycle_s);
  EXPECT_NEAR(std::min(end, 1.0 - end), 0.0, 1e-9);
  EXPECT_NEAR(m.phase_at(0.2 * nominal_s), 0.2, 1e-9);
  EXPECT_NEAR(m.phase_at(0.2 * nominal_s + 0.4 * nominal_s), 0.3, 1e-9);
  int trusted = 0, n = 13000;
  for (int k = 0; k < n; ++k) trusted += t.evaluate(m.phase_at(cycle_s * (k + 0.5) / n)) > 0;
  const DwellTiming d = dwell_timing(t, g.temporal_freq_rad_s, 4.0, 30.0);
  EXPECT_NEAR(static_cast<double>(trusted) / n, d.trusted_time_share, 1e-3);
  EXPECT_NEAR(d.cycle_time_s, cycle_s, 1e-3);
}
