// The simulation's ground truth: the pseudo motion model of the paper.
#include <gtest/gtest.h>

#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <gaittrust/io/scene_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/sim/motion_model.hpp>
#include <gaittrust/timing/timing.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/trust/trust.hpp>
#include <numbers>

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

TEST(MotionModel, StraightSnakeCameraIsUprightLookingAlongX) {
  // A straight snake: optical axis +x, image x to the right (-y world), image y down (-z world).
  Gait g;
  g.robot.joints = 16;
  const Eigen::Matrix3d r =
      MotionModel(g, MotionDirection::forward, 0.1, 0.05).world_from_camera(0.3).linear();
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(r.col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(r.col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(MotionModel, ChassisMovesAtConstantSpeedWithAxesFixed) {
  const MotionModel fwd(*find_preset("slither"), MotionDirection::forward, 0.1, 0.04);
  const MotionModel side(*find_preset("sidewind"), MotionDirection::sideways, 0.1, 0.04);
  const double hf = fwd.chassis_height_m(), hs = side.chassis_height_m();
  for (double t : {0.0, 1.3, 7.0}) {
    EXPECT_TRUE(fwd.world_from_chassis(t).translation().isApprox(Eigen::Vector3d(0.1 * t, 0, hf)));
    EXPECT_TRUE(side.world_from_chassis(t).translation().isApprox(Eigen::Vector3d(0, 0.1 * t, hs)));
    EXPECT_TRUE(fwd.world_from_chassis(t).linear().isIdentity());
  }
  // Phase from the gait's temporal frequency: one cycle per 2 pi / omega seconds.
  const double period_s = 2 * std::numbers::pi / find_preset("slither")->temporal_freq_rad_s;
  EXPECT_NEAR(fwd.phase_at(0.25 * period_s), 0.25, 1e-12);
  EXPECT_NEAR(fwd.phase_at(3.6 * period_s), 0.6, 1e-9);
}

TEST(MotionModel, NoModuleGoesBelowTheClearance) {
  // Sidewinding lifts and lowers the body: the chassis rides high enough that the lowest module
  // centre of the whole cycle is exactly the clearance above the floor, and no camera goes lower.
  const Gait g = *find_preset("sidewind");
  const MotionModel m(g, MotionDirection::sideways, 0.05, 0.03);
  double lowest = 1e9, lowest_camera = 1e9;
  for (int k = 0; k < 720; ++k) {
    const GaitPose p = evaluate_pose(g, k / 720.0);
    for (const auto& q : p.chain.positions)
      lowest = std::min(
          lowest, m.chassis_height_m() + (p.chassis.axes.transpose() * (q - p.chassis.origin)).z());
  }
  for (int f = 0; f < 400; ++f)
    lowest_camera = std::min(lowest_camera, m.world_from_camera(f / 100.0).translation().z());
  EXPECT_NEAR(lowest, 0.03, 1e-12);
  EXPECT_GE(lowest_camera, 0.03 - 1e-12);
  Gait flat;
  flat.robot.joints = 8;
  EXPECT_NEAR(MotionModel(flat, MotionDirection::forward, 0.1, 0.03).chassis_height_m(), 0.03,
              1e-12);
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

TEST(Scene, ShippedLabSceneIsTheBuiltInOne) {
  const Scene s =
      io::read_scene_file(std::string(GAITTRUST_SOURCE_DIR) + "/assets/scenes/lab.scene.json");
  EXPECT_EQ(io::format_scene(s), io::format_scene(default_scene()));
}

TEST(Scene, DistanceToTheSurfacesByHand) {
  const Scene s = default_scene();
  EXPECT_NEAR(s.distance_to_surface_m({1.0, 0.0, 0.25}), 0.25, 1e-12);  // above the floor
  EXPECT_NEAR(s.distance_to_surface_m({2.9, 2.0, 1.5}), 0.1, 1e-12);    // in front of the wall
  const auto& c = s.cylinders.front();
  EXPECT_NEAR(s.distance_to_surface_m({c.x_m - c.radius_m - 0.02, c.y_m, 0.5}), 0.02, 1e-12);
  EXPECT_NEAR(s.distance_to_surface_m({c.x_m, c.y_m, c.height_m + 0.01}), 0.01, 1e-12);
}

TEST(PointCloudFile, ReadsTheSimulationsPlyAndRejectsBadOnes) {
  const std::string header =
      "ply\nformat ascii 1.0\ncomment x\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "end_header\n";
  const auto pts = io::parse_ply_ascii(header + "1 2 3 10 20 30\n-1.5 0 0.25 255 0 7\n", "m.ply");
  ASSERT_EQ(pts.positions.size(), 2u);
  EXPECT_EQ(pts.positions[1], Eigen::Vector3d(-1.5, 0, 0.25));
  EXPECT_EQ(pts.colors[0], (std::array<unsigned char, 3>{10, 20, 30}));
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "line 1"},
      {"ply\nformat binary_little_endian 1.0\n", "line 2"},
      {header + "1 2 3 10 20 30\n", "line 13"},  // the second point is missing
      {header + "1 2 x 10 20 30\n1 2 3 4 5 6\n", "line 12"},
      {header + "1 2 3 10 20 300\n1 2 3 4 5 6\n", "line 12"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n", "line 5"},
  };
  for (const auto& [text, where] : bad) {
    std::string msg = "(no error)";
    try {
      io::parse_ply_ascii(text, "bad.ply");
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_EQ(msg.rfind("bad.ply: " + where, 0), 0u) << text << " -> " << msg;
  }
}

TEST(MotionModel, DwellSlowsTheSampledTrustTableToo) {
  // A sampled (smooth) table trusted on samples 20..30 of 100: with linear interpolation G > 0 on
  // 12 of the 100 pieces, [0.19, 0.31). The dwell must slow exactly those, as for a step table:
  // cycle 0.88 + 4 * 0.12 = 1.36 nominal cycles, trusted share 0.48 / 1.36 (dwell_timing).
  Gait g = *find_preset("slither");
  TrustTable t;
  t.kind = TrustKind::sampled;
  t.samples.assign(100, 0.0);
  for (int i = 20; i <= 30; ++i) t.samples[static_cast<std::size_t>(i)] = 0.5 + 0.05 * (i - 20);
  const MotionModel m(g, MotionDirection::forward, 0.05, 0.05, t, 4.0);
  const double nominal_s = 2 * std::numbers::pi / g.temporal_freq_rad_s;
  const DwellTiming d = dwell_timing(t, g.temporal_freq_rad_s, 4.0, 30.0);
  EXPECT_NEAR(d.cycle_time_s, 1.36 * nominal_s, 1e-9);
  // Phase 0.19 is reached at full speed, then 0.12 of phase takes 4 times as long.
  EXPECT_NEAR(m.phase_at(0.19 * nominal_s), 0.19, 1e-9);
  EXPECT_NEAR(m.phase_at(0.19 * nominal_s + 4 * 0.12 * nominal_s), 0.31, 1e-9);
  const double end = m.phase_at(d.cycle_time_s);
  EXPECT_NEAR(std::min(end, 1.0 - end), 0.0, 1e-9);
  int trusted = 0;
  const int n = 13600;
  for (int k = 0; k < n; ++k) trusted += t.evaluate(m.phase_at(d.cycle_time_s * (k + 0.5) / n)) > 0;
  EXPECT_NEAR(static_cast<double>(trusted) / n, d.trusted_time_share, 1e-3);
}

TEST(DwellWarp, TimeAndPhaseAreInversesWithTheDwellInsideTrustedPieces) {
  // Step table trusted on [0.9, 0.1) (wrapping) and [0.4, 0.5) at G 0.5: factor 3 on 0.3 of the
  // cycle, so a cycle lasts 0.7 + 0.9 = 1.6 nominal cycles.
  TrustTable t;
  t.intervals = {{0.4, 0.5, 0.5}, {0.9, 0.1, 1.0}};
  const DwellWarp w(t, 3.0);
  EXPECT_NEAR(w.cycle(), 1.6, 1e-12);
  EXPECT_NEAR(w.trusted_time(), 0.9, 1e-12);
  EXPECT_NEAR(w.time_at(0.1), 0.3, 1e-12);    // [0, 0.1) trusted
  EXPECT_NEAR(w.time_at(0.4), 0.6, 1e-12);    // then 0.3 at full speed
  EXPECT_NEAR(w.time_at(0.45), 0.75, 1e-12);  // inside [0.4, 0.5), three times slower
  for (int k = 0; k < 1000; ++k) {
    const double p = k / 1000.0;
    EXPECT_NEAR(w.phase_at(w.time_at(p)), p, 1e-12) << p;
    EXPECT_NEAR(w.phase_at(w.time_at(p) + 2 * w.cycle()), p, 1e-9) << p;  // periodic
    // The local rate: dwell times slower exactly where G > 0.
    const double dt = 1e-7, rate = (w.time_at(p + dt) - w.time_at(p)) / dt;
    if (std::fmod(p, 0.1) > 1e-6 && std::fmod(p, 0.1) < 0.1 - 1e-6) {
      EXPECT_NEAR(rate, t.evaluate(p) > 0 ? 3.0 : 1.0, 1e-6) << p;
    }
  }
  // Playback across a boundary: from 0.35, 0.15 nominal cycles reach 0.4 after 0.05 and then
  // 0.1 / 3 of phase inside the slow piece.
  EXPECT_NEAR(w.advance(0.35, 0.15), 0.4 + 0.1 / 3.0, 1e-12);
  // No dwell: the identity.
  const DwellWarp id(t, 1.0);
  EXPECT_NEAR(id.cycle(), 1.0, 1e-15);
  EXPECT_NEAR(id.phase_at(2.25), 0.25, 1e-12);
}

namespace {

// FNV-1a of a text: a compact fingerprint of a whole trajectory file.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h = (h ^ c) * 1099511628211ull;
  }
  return h;
}

// Ground truth as the simulator writes it: the camera at 30 fps for 10 s, as TUM text.
std::string camera_track(const MotionModel& m) {
  Trajectory t;
  for (int k = 0; k < 300; ++k) {
    t.poses.push_back(stamped_pose(k / 30.0, m.world_from_camera(k / 30.0)));
  }
  return io::format_tum(t);
}

// A designed timing table of the sidewind preset: slowed where trusted (threshold 20 deg) so the
// head turns at most 25 deg/s, at a base rate of 1 cycle/s.
TimingTable sidewind_timing() {
  const Gait g = *find_preset("sidewind");
  const DeviationCurve c = compute_curve(g, 1000);
  TrustRule rule;
  rule.kind = TrustRuleKind::threshold;
  rule.threshold_deg = 20.0;
  const TrustTable trust = make_trust_table(c, rule, g.name);
  return TimingDesigner(c, trust, 25.0).design(1.0, g.name, "head_camera");
}

}  // namespace

TEST(MotionModel, ConstantMotionReproducesTheEarlierModelBitForBit) {
  // The fingerprints of the ground truth the model gave before stride motion and timing tables
  // existed (made with that code, commit cbe3da8): slither forward, sidewind sideways with a
  // dwell, and a gait whose phase runs backwards. Constant motion must give the same bytes.
  const Gait slither = *find_preset("slither"), sidewind = *find_preset("sidewind");
  TrustRule rule;
  rule.kind = TrustRuleKind::threshold;
  rule.threshold_deg = 14.0;
  const TrustTable trust = make_trust_table(compute_curve(sidewind, 1000), rule, "sidewind");
  Gait backwards = slither;
  backwards.temporal_freq_rad_s = -2.0 * std::numbers::pi * 0.7;
  const MotionModel a(slither, MotionDirection::forward, 0.05, 0.03);
  const MotionModel b(sidewind, MotionDirection::sideways, 0.07, 0.03, trust, 3.0);
  const MotionModel c(backwards, MotionDirection::forward, 0.05, 0.03);
  EXPECT_EQ(fnv1a(camera_track(a)), 0xb7682cc7d6ecf892ull);
  EXPECT_EQ(fnv1a(camera_track(b)), 0xebc71fd398a689afull);
  EXPECT_EQ(fnv1a(camera_track(c)), 0x66d987dca262f308ull);
  // The settings form with kind constant is the same model.
  MotionSettings s;
  s.direction = MotionDirection::sideways;
  s.speed_m_s = 0.07;
  s.dwell_table = trust;
  s.dwell_factor = 3.0;
  EXPECT_EQ(camera_track(MotionModel(sidewind, s)), camera_track(b));
}

TEST(MotionModel, StrideMovesOneStridePerCycleOfPhase) {
  // Uniform phase at 0.7 cycles/s: after k cycles the chassis has gone k strides, and in between
  // it moves at stride x rate, as a constant model at that speed would.
  Gait g = *find_preset("slither");
  g.temporal_freq_rad_s = 2.0 * std::numbers::pi * 0.7;
  for (auto dir : {MotionDirection::forward, MotionDirection::sideways}) {
    MotionSettings s;
    s.direction = dir;
    s.kind = MotionKind::stride;
    s.stride_m = 0.08;
    const MotionModel m(g, s);
    const MotionModel constant(g, dir, 0.08 * 0.7, 0.03);
    const int axis = dir == MotionDirection::forward ? 0 : 1;
    for (int k = 0; k <= 12; ++k) {
      EXPECT_NEAR(m.world_from_chassis(k / 0.7).translation()(axis), 0.08 * k, 1e-12) << k;
      EXPECT_NEAR(m.world_from_chassis(k / 0.7).translation()(1 - axis), 0.0, 0.0);
    }
    for (double t : {0.1, 2.37, 9.9}) {
      EXPECT_TRUE(m.world_from_camera(t).isApprox(constant.world_from_camera(t), 1e-12)) << t;
    }
  }
  // The default stride moves a preset at its own rate (1 cycle/s) at the constant default 5 cm/s.
  MotionSettings s;
  s.kind = MotionKind::stride;
  const MotionModel preset(*find_preset("slither"), s);
  EXPECT_NEAR(preset.world_from_chassis(3.0).translation().x(), 0.15, 1e-12);
  // A phase running backwards still counts cycles of progress: the robot goes forward.
  Gait back = g;
  back.temporal_freq_rad_s = -g.temporal_freq_rad_s;
  s.stride_m = 0.08;
  EXPECT_NEAR(MotionModel(back, s).world_from_chassis(5 / 0.7).translation().x(), 0.4, 1e-12);
}

TEST(MotionModel, WithADwellStrideMotionSlowsWhereThePhaseSlows) {
  // Trusted [0.2, 0.3) at dwell 4: one cycle takes 1.3 nominal cycles and still moves one stride;
  // inside the trusted stretch the chassis moves 4 times slower than outside.
  const Gait g = *find_preset("sidewind");
  TrustTable t;
  t.intervals = {{0.2, 0.3, 1.0}};
  MotionSettings s;
  s.direction = MotionDirection::sideways;
  s.kind = MotionKind::stride;
  s.stride_m = 0.1;
  s.dwell_table = t;
  s.dwell_factor = 4.0;
  const MotionModel m(g, s);
  const double cycle_s = 1.3;  // the preset's nominal cycle is 1 s
  for (int k = 0; k <= 5; ++k) {
    EXPECT_NEAR(m.world_from_chassis(k * cycle_s).translation().y(), 0.1 * k, 1e-9) << k;
    EXPECT_NEAR(m.cycles_at(k * cycle_s), k, 1e-9);
  }
  const auto speed = [&](double t_s) {
    const double dt = 1e-4;
    return (m.world_from_chassis(t_s + dt).translation().y() -
            m.world_from_chassis(t_s - dt).translation().y()) /
           (2 * dt);
  };
  EXPECT_NEAR(speed(cycle_s + 0.1), 0.1, 1e-9);              // phase 0.1: full speed
  EXPECT_NEAR(speed(cycle_s + 0.2 + 0.2), 0.1 / 4.0, 1e-9);  // phase 0.25: four times slower
  EXPECT_NEAR(m.phase_at(cycle_s + 0.4), 0.25, 1e-9);
}

TEST(MotionModel, ATimingTableGivesThePhaseAndStrideMotionFollowsIt) {
  const TimingTable table = sidewind_timing();
  ASSERT_GT(table.knot_phase.size(), 4u);
  ASSERT_GT(table.cycle_time_s, 1.05);  // it does slow the gait
  Gait g = *find_preset("sidewind");
  g.temporal_freq_rad_s = 2.0 * std::numbers::pi * 3.0;  // not used with a table
  MotionSettings s;
  s.direction = MotionDirection::sideways;
  s.kind = MotionKind::stride;
  s.stride_m = 0.05;
  s.timing = table;
  const MotionModel m(g, s);
  double previous = -1.0;
  for (int k = 0; k < 4000; ++k) {
    const double t = k * 0.00437;  // about 6 cycles
    EXPECT_EQ(m.phase_at(t), table.phase_at(t)) << t;
    const double cycles = m.cycles_at(t);
    EXPECT_GT(cycles, previous) << t;
    previous = cycles;
    EXPECT_NEAR(cycles - std::floor(cycles), table.phase_at(t), 1e-12) << t;
    EXPECT_NEAR(m.world_from_chassis(t).translation().y(), 0.05 * cycles, 1e-15) << t;
  }
  for (int k = 0; k <= 6; ++k) {
    EXPECT_NEAR(m.world_from_chassis(k * table.cycle_time_s).translation().y(), 0.05 * k, 1e-12);
  }
  // Between knots the chassis moves at stride x the table's phase rate there: slowing the phase
  // slows the robot.
  double slowest = 1e9, fastest = 0.0;
  for (std::size_t j = 0; j + 1 < table.knot_phase.size(); ++j) {
    const double t0 = table.knot_time_s[j], t1 = table.knot_time_s[j + 1];
    if (t1 - t0 < 1e-3) continue;
    const double t = table.cycle_time_s + 0.5 * (t0 + t1), dt = 0.25 * (t1 - t0);
    const double v = (m.world_from_chassis(t + dt).translation().y() -
                      m.world_from_chassis(t - dt).translation().y()) /
                     (2 * dt);
    const double rate = table.rate_cycles_per_s(table.phase_at(t));
    EXPECT_NEAR(v, 0.05 * rate, 1e-9) << j;
    slowest = std::min(slowest, v);
    fastest = std::max(fastest, v);
  }
  EXPECT_NEAR(fastest, 0.05 * table.base_cycles_per_s, 1e-9);
  EXPECT_LT(slowest, 0.8 * fastest);
  // Constant motion with a table: the phase follows the table, the chassis ignores it.
  s.kind = MotionKind::constant;
  s.speed_m_s = 0.04;
  const MotionModel c(g, s);
  for (double t : {0.3, 1.7, 4.4}) {
    EXPECT_EQ(c.phase_at(t), table.phase_at(t));
    EXPECT_NEAR(c.world_from_chassis(t).translation().y(), 0.04 * t, 1e-15);
  }
  // A dwell and a table together are refused.
  s.dwell_table = TrustTable{};
  s.dwell_factor = 2.0;
  EXPECT_THROW(MotionModel(g, s), std::invalid_argument);
}

// Physics motion comes from a physics run's path (simulate --motion physics), never this model.
TEST(MotionModel, RefusesPhysicsMotion) {
  MotionSettings s;
  s.kind = MotionKind::physics;
  EXPECT_THROW(MotionModel(*find_preset("slither"), s), std::invalid_argument);
}
