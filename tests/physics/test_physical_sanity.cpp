// Physical sanity of the locomotion model (issue 23 section 3): each test names a behaviour that a
// real snake on a floor has and fails without it. Numbers measured are in docs/physics.md.
#include <gtest/gtest.h>

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <numbers>

namespace gaittrust::physics {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The gait at `cycles_per_s` (keeping the sign of its temporal frequency) for `cycles` cycles.
LocomotionRun run_gait(const Gait& gait, double cycles, LocomotionSettings s = {},
                       double cycles_per_s = 1.0) {
  const double omega = (gait.temporal_freq_rad_s < 0.0 ? -kTwoPi : kTwoPi) * cycles_per_s;
  JointDrive drive;
  drive.command = [gait, omega](double t, std::span<double> a) {
    gait.joint_angles_rad(omega * t / kTwoPi, a);
  };
  drive.cycles = [omega](double t) { return std::abs(omega) * t / kTwoPi; };
  s.duration_s = cycles / cycles_per_s;
  s.max_joint_speed_rad_s = kDefaultMaxJointSpeedRadS;
  s.max_joint_torque_nm = kDefaultMaxJointTorqueNm;
  return run_locomotion(builtin_chain(gait.robot), drive, s);
}

// The chassis' displacement on the floor over the report's window.
Eigen::Vector2d travel(const LocomotionRun& run) {
  std::size_t first = 0;
  while (run.time_s[first] < run.metrics.window_begin_s - 1e-9) {
    ++first;
  }
  return (run.chassis.back().translation() - run.chassis[first].translation()).head<2>();
}

Gait sidewind() {
  return *find_preset("sidewind");
}

TEST(PhysicalSanity, NoWaveNoDrift) {
  Gait still = sidewind();
  still.lateral.amplitude_rad = 0.0;
  still.dorsal.amplitude_rad = 0.0;
  LocomotionSettings anisotropic;
  anisotropic.friction_ratio = 5.0;  // the lateral force of our own must not push either
  for (const LocomotionSettings& s : {LocomotionSettings{}, anisotropic}) {
    const LocomotionRun run = run_gait(still, 3.0, s);
    EXPECT_LT(run.metrics.distance_m_per_cycle, 1e-3);
    EXPECT_LT(std::abs(run.metrics.heading_change_deg_per_cycle), 0.1);
  }
  // The same run with the wave moves, so the bound above says something.
  EXPECT_GT(run_gait(sidewind(), 3.0).metrics.distance_m_per_cycle, 0.1);
}

TEST(PhysicalSanity, AStillBodyHoldsOnASlopeBelowItsFrictionAngleAndSlidesDownAbove) {
  // mu 0.5: the friction angle is atan 0.5 = 26.6 deg. The floor rises along +x.
  Gait still = sidewind();
  still.lateral.amplitude_rad = 0.0;
  still.dorsal.amplitude_rad = 0.0;
  LocomotionSettings s;
  s.ground.kind = GroundKind::slope;
  s.ground.slope_deg = 10.0;
  EXPECT_LT(run_gait(still, 3.0, s).metrics.distance_m_per_cycle, 1e-3);
  s.ground.slope_deg = 35.0;
  const LocomotionRun sliding = run_gait(still, 3.0, s);
  const Eigen::Vector2d down = travel(sliding);
  EXPECT_GT(down.norm(), 0.5);  // g (sin 35 - 0.5 cos 35) = 1.6 m/s^2 for 2 s: about 3 m
  EXPECT_LT(down.normalized().x(), -0.99) << down.transpose();
}

TEST(PhysicalSanity, ReversingTheTemporalFrequencyReversesTheTravel) {
  Gait backward = sidewind();
  backward.temporal_freq_rad_s = -backward.temporal_freq_rad_s;
  const LocomotionRun forward_run = run_gait(sidewind(), 3.0);
  const LocomotionRun backward_run = run_gait(backward, 3.0);
  const Eigen::Vector2d a = travel(forward_run), b = travel(backward_run);
  ASSERT_GT(a.norm(), 0.2);
  ASSERT_GT(b.norm(), 0.2);
  // Against the body: the direction turns by half a turn (within 30 deg).
  const double turn =
      std::remainder(forward_run.metrics.direction_deg - backward_run.metrics.direction_deg, 360.0);
  EXPECT_GT(std::abs(turn), 150.0)
      << forward_run.metrics.direction_deg << " " << backward_run.metrics.direction_deg;
  // In the world: the two travels point apart.
  EXPECT_LT(a.normalized().dot(b.normalized()), -0.5) << a.transpose() << " / " << b.transpose();
}

TEST(PhysicalSanity, SidewindingTravelsAcrossTheBody) {
  const LocomotionRun run = run_gait(sidewind(), 3.0);
  EXPECT_GT(run.metrics.distance_m_per_cycle, 0.2);
  EXPECT_LT(std::abs(std::abs(run.metrics.direction_deg) - 90.0), 30.0)
      << run.metrics.direction_deg;
}

TEST(PhysicalSanity, AMirroredGaitTravelsOnTheMirroredPath) {
  // Negated lateral angles mirror the body through the vertical plane of its start (world y -> -y).
  Gait mirrored = sidewind();
  mirrored.lateral.amplitude_rad = -mirrored.lateral.amplitude_rad;
  mirrored.lateral.offset_rad = -mirrored.lateral.offset_rad;
  const LocomotionRun a = run_gait(sidewind(), 2.0);
  const LocomotionRun b = run_gait(mirrored, 2.0);
  ASSERT_EQ(a.chassis.size(), b.chassis.size());
  const double scale = travel(a).norm();
  ASSERT_GT(scale, 0.1);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.chassis.size(); ++i) {
    const Eigen::Vector3d p = a.chassis[i].translation(), q = b.chassis[i].translation();
    worst = std::max(worst, (Eigen::Vector3d(p.x(), -p.y(), p.z()) - q).norm());
  }
  EXPECT_LT(worst, 0.02 * scale);
  EXPECT_NEAR(a.metrics.direction_deg, -b.metrics.direction_deg, 2.0);
}

TEST(PhysicalSanity, DisplacementPerCycleDoesNotDependOnTheRateOfAQuasiStaticGait) {
  // Sidewinding at 0.4 rad: its links accelerate at most about 0.1 g at 1 cycle/s, so friction,
  // not inertia, sets the motion (the preset's 0.6 rad is not quasi-static at 1 cycle/s: 0.69
  // against 0.84 m per cycle, measured).
  Gait gentle = sidewind();
  gentle.lateral.amplitude_rad = 0.4;
  gentle.dorsal.amplitude_rad = 0.4;
  const double slow = run_gait(gentle, 3.0, {}, 0.25).metrics.distance_m_per_cycle;
  const double fast = run_gait(gentle, 3.0, {}, 1.0).metrics.distance_m_per_cycle;
  ASSERT_GT(slow, 0.2);
  EXPECT_LT(std::abs(fast - slow) / slow, 0.15) << slow << " m at 0.25/s, " << fast << " m at 1/s";
}

TEST(PhysicalSanity, ASpeedLimitBelowTheGaitsPeakLowersTheAmplitude) {
  const LocomotionRun free = run_gait(sidewind(), 2.0);
  LocomotionSettings limited_settings;
  const LocomotionRun limited = [&] {
    Gait g = sidewind();
    JointDrive drive;
    drive.command = [g](double t, std::span<double> a) { g.joint_angles_rad(t, a); };
    drive.cycles = [](double t) { return t; };
    limited_settings.duration_s = 2.0;
    limited_settings.max_joint_speed_rad_s = 1.5;  // the gait asks for 3.77 rad/s at its peak
    limited_settings.max_joint_torque_nm = kDefaultMaxJointTorqueNm;
    return run_locomotion(builtin_chain(g.robot), drive, limited_settings);
  }();
  EXPECT_GT(limited.metrics.commanded_peak_joint_speed_rad_s, 3.0);
  EXPECT_GT(free.metrics.amplitude_ratio, 0.9);
  EXPECT_LT(limited.metrics.amplitude_ratio, 0.75);
  // The tracking error says so: several times the free servo's, and the limit is hit.
  EXPECT_GT(limited.metrics.joint_tracking_rms_rad, 3.0 * free.metrics.joint_tracking_rms_rad);
  EXPECT_GT(limited.metrics.speed_limited_share, 0.5);
  EXPECT_EQ(free.metrics.speed_limited_share, 0.0);
}

TEST(PhysicalSanity, LateralFrictionDrivesAnUndulationAgainstItsWave) {
  // The preset's wave runs toward the head (sin(Omega n + 2 pi phi)): with lateral friction five
  // times the forward one the body goes tail first, and the other way with the wave reversed.
  // Isotropic friction gives no such push (measured: 0.014 m per cycle toward the head).
  Gait wave = *find_preset("lateral_undulation");
  LocomotionSettings s;
  s.friction_ratio = 5.0;
  const LocomotionRun ahead = run_gait(wave, 6.0, s);
  wave.temporal_freq_rad_s = -wave.temporal_freq_rad_s;
  const LocomotionRun back = run_gait(wave, 6.0, s);
  EXPECT_GT(ahead.metrics.distance_m_per_cycle, 0.01);
  EXPECT_GT(std::abs(ahead.metrics.direction_deg), 160.0) << ahead.metrics.direction_deg;
  EXPECT_LT(std::abs(back.metrics.direction_deg), 20.0) << back.metrics.direction_deg;
}

TEST(PhysicalSanity, TheSameSettingsGiveTheSameRunAndTheSeedDrawsTheBumps) {
  LocomotionSettings s;
  s.ground.kind = GroundKind::bumps;
  s.ground.bump_height_m = 0.01;
  const LocomotionRun a = run_gait(sidewind(), 1.0, s), b = run_gait(sidewind(), 1.0, s);
  s.seed = 7;
  const LocomotionRun c = run_gait(sidewind(), 1.0, s);
  ASSERT_EQ(a.chassis.size(), b.chassis.size());
  for (std::size_t i = 0; i < a.chassis.size(); ++i) {
    ASSERT_EQ(a.chassis[i].matrix(), b.chassis[i].matrix()) << i;
  }
  EXPECT_NE(a.chassis.back().translation(), c.chassis.back().translation());
}

TEST(PhysicalSanity, AStepTooLongForTheGainsIsAnErrorNotAResult) {
  LocomotionSettings s;
  s.dt_s = 0.02;
  s.servo_kp_nm_rad = 1000.0;
  try {
    run_gait(sidewind(), 1.0, s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--dt"), std::string::npos) << e.what();
  }
  // And the same gait at the default step runs.
  EXPECT_NO_THROW(run_gait(sidewind(), 1.0));
}

}  // namespace
}  // namespace gaittrust::physics
