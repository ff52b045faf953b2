// conventions.md section 7: the checks every implementation must pass, and the golden values.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/kinematics.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/model/virtual_chassis.hpp>
#include <gaittrust/trust/trust.hpp>

#include "reference_model.hpp"
#include "test_support.hpp"

using namespace gaittrust;

namespace {

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

std::vector<double> shifted(const std::vector<double>& v, int by) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[(i + by) % v.size()];
  return out;
}

}  // namespace

TEST(Conventions, StraightSnakeHasZeroDeviationAtEveryPhase) {
  for (int joints : {2, 3, 16, 255}) {
    const auto curve = compute_curve(test_support::straight_gait(joints), 200);
    for (double d : curve.deviation_deg) EXPECT_NEAR(d, 0.0, 1e-9) << joints;
    for (double s : curve.angular_speed_rad_cycle) EXPECT_NEAR(s, 0.0, 1e-9) << joints;
  }
}

TEST(Conventions, StraightSnakeWithPitchedCameraDeviatesByThePitch) {
  // Hand-derived: the chassis x is +z (toward the head); d = Rot(z, yaw) Rot(x, -p) z, so
  // x . d = cos p whatever the yaw.
  Gait g = test_support::straight_gait();
  g.robot.camera_mount.pitch_deg = 30.0;
  g.robot.camera_mount.yaw_deg = 70.0;
  const auto curve = compute_curve(g, 50);
  for (double d : curve.deviation_deg) EXPECT_NEAR(d, 30.0, 1e-9);
  EXPECT_NEAR(evaluate_pose(g, 0.3).deviation_deg, 30.0, 1e-9);
}

TEST(Conventions, ThreeBodyChainMatchesClosedForm) {
  // Hand-derived: joint 0 bends by a about x, joint 1 is straight. With h = L / 2 the bodies are
  // p0 = 0, p1 = (0, -h sin a, -h - h cos a), p2 = (0, -3h sin a, -h - 3h cos a), all in the y-z
  // plane; the long axis is the 2x2 principal direction 0.5 atan2(2 Cyz, Cyy - Czz).
  for (double a : {0.1, 0.5, 1.0, -0.7}) {
    Gait g = test_support::straight_gait(2);
    g.lateral.offset_rad = a;
    const double h = 0.5;
    g.robot.module_length_m = 2 * h;
    const double ys[3] = {0.0, -h * std::sin(a), -3 * h * std::sin(a)};
    const double zs[3] = {0.0, -h - h * std::cos(a), -h - 3 * h * std::cos(a)};
    const double my = (ys[0] + ys[1] + ys[2]) / 3, mz = (zs[0] + zs[1] + zs[2]) / 3;
    double cyy = 0, czz = 0, cyz = 0;
    for (int i = 0; i < 3; ++i) {
      cyy += (ys[i] - my) * (ys[i] - my);
      czz += (zs[i] - mz) * (zs[i] - mz);
      cyz += (ys[i] - my) * (zs[i] - mz);
    }
    const double t = 0.5 * std::atan2(2 * cyz, cyy - czz);
    Eigen::Vector2d x(std::cos(t), std::sin(t));
    if (x.dot(Eigen::Vector2d(-my, -mz)) < 0) x = -x;         // toward the head at the origin
    const double expected = reference::deg(std::acos(x(1)));  // camera along +z
    EXPECT_NEAR(compute_curve(g, 10).deviation_deg[3], expected, 1e-9) << a;
    EXPECT_NEAR(evaluate_pose(g, 0.0).deviation_deg, expected, 1e-9) << a;
  }
}

TEST(Conventions, HalfPeriodSymmetryWithZeroOffsets) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Gait g = test_support::random_gait(rng);
    g.lateral.offset_rad = g.dorsal.offset_rad = 0.0;
    // The mirror keeps the camera axis +z only for an unmounted camera.
    g.robot.camera_mount = {};
    const auto curve = compute_curve(g, 1000);
    EXPECT_LT(max_abs_diff(curve.deviation_deg, shifted(curve.deviation_deg, 500)), 1e-7) << trial;
  }
}

TEST(Conventions, HalfPeriodSymmetryFailsWithOffsets) {
  // The property depends on beta = 0: with an offset on a wave that half a cycle negates (k odd)
  // it must not hold (guards the test above).
  Gait g = *find_preset("sidewind");
  g.dorsal.offset_rad = 0.3;
  const auto curve = compute_curve(g, 1000);
  EXPECT_GT(max_abs_diff(curve.deviation_deg, shifted(curve.deviation_deg, 500)), 0.1);
}

TEST(Conventions, ModuleLengthChangesNothing) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    Gait g = test_support::random_gait(rng);
    const auto a = compute_curve(g, 500);
    g.robot.module_length_m = 7.3;
    const auto b = compute_curve(g, 500);
    EXPECT_LT(max_abs_diff(a.deviation_deg, b.deviation_deg), 1e-7);
    EXPECT_LT(max_abs_diff(a.angular_speed_rad_cycle, b.angular_speed_rad_cycle), 1e-5);
  }
}

TEST(Conventions, MirrorNegatingEveryJointAngleChangesNoDeviation) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    Gait g = test_support::random_gait(rng);
    g.robot.camera_mount = {};  // the mirror maps the camera axis +z to itself only unmounted
    const auto a = compute_curve(g, 500);
    for (Wave* w : {&g.lateral, &g.dorsal}) {
      w->offset_rad = -w->offset_rad;
      w->amplitude_rad = -w->amplitude_rad;
      w->amplitude_slope_rad = -w->amplitude_slope_rad;
    }
    const auto b = compute_curve(g, 500);
    EXPECT_LT(max_abs_diff(a.deviation_deg, b.deviation_deg), 1e-7);
  }
}

TEST(Conventions, RigidMotionOfAllBodiesChangesNoDeviation) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Gait g = test_support::random_gait(rng);
    const GaitPose pose = evaluate_pose(g, u(rng) * 0.5 + 0.5);
    const Eigen::Isometry3d t =
        Eigen::Translation3d(u(rng), u(rng), u(rng)) *
        Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
    std::vector<Eigen::Vector3d> moved;
    for (const auto& p : pose.chain.positions) moved.push_back(t * p);
    const Eigen::Matrix3d head = t.linear() * pose.chain.rotations[0];
    const ChassisFrame c = virtual_chassis(moved, head.col(0));
    const Eigen::Vector3d d = head * g.robot.camera_mount.rotation().col(2);
    EXPECT_NEAR(angle_between_deg(c.axes.col(0), d), pose.deviation_deg, 1e-9);
    // The chassis moves with the bodies.
    EXPECT_LT((c.axes - t.linear() * pose.chassis.axes).norm(), 1e-9);
    EXPECT_LT((c.origin - t * pose.chassis.origin).norm(), 1e-9);
  }
}

TEST(Conventions, ChassisAxesAreOrthonormalWithDeterminantOne) {
  std::mt19937 rng(19);
  for (int trial = 0; trial < 50; ++trial) {
    const Gait g = test_support::random_gait(rng, 2 + trial % 30);
    const GaitPose pose = evaluate_pose(g, trial / 50.0);
    const Eigen::Matrix3d& v = pose.chassis.axes;
    EXPECT_LT((v.transpose() * v - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(v.determinant(), 1.0, 1e-12);
    EXPECT_GE(pose.chassis.variances(0), pose.chassis.variances(1));
    EXPECT_GE(pose.chassis.variances(1), pose.chassis.variances(2));
    // Sign rules: x toward the head, y with the head's x.
    EXPECT_GE(v.col(0).dot(pose.chain.positions[0] - pose.chassis.origin), 0.0);
    EXPECT_GE(v.col(1).dot(pose.chain.rotations[0].col(0)), 0.0);
  }
}

TEST(Conventions, DegenerateStraightChassis) {
  const GaitPose pose = evaluate_pose(test_support::straight_gait(), 0.2);
  EXPECT_TRUE(pose.chassis.degenerate);
  EXPECT_LT((pose.chassis.axes.col(0) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((pose.chassis.axes.col(1) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((pose.chassis.axes.col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

TEST(Conventions, ChainGeometryBodySpacing) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 10; ++trial) {
    const Gait g = test_support::random_gait(rng);
    const GaitPose pose = evaluate_pose(g, 0.37);
    const double len = g.robot.module_length_m;
    for (int j = 0; j < g.robot.joints; ++j) {
      const double dist = (pose.chain.positions[j + 1] - pose.chain.positions[j]).norm();
      EXPECT_NEAR(dist, len * std::cos(pose.joint_angles_rad[j] / 2), 1e-12);
    }
    EXPECT_LT(pose.chain.positions[0].norm(), 1e-15);
    EXPECT_TRUE(pose.chain.rotations[0].isIdentity());
  }
}

TEST(Conventions, JointAxesAlternateXThenY) {
  // Joint 0 turns about x: a body after it keeps its x axis; joint 1 about y keeps y.
  const Eigen::Matrix3d r0 = joint_rotation(0, 0.4), r1 = joint_rotation(1, 0.4);
  EXPECT_LT((r0.col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LT((r1.col(1) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  // The minus sign: Rot(x, -alpha) sends +y toward -z for alpha > 0.
  EXPECT_LT(r0(2, 1), 0.0);
}

TEST(GoldenValues, Sidewind) {
  const Gait g = *find_preset("sidewind");
  const auto curve = compute_curve(g, 1000);
  EXPECT_NEAR(curve.max_deviation_deg(), 102.24, 0.005);
  const auto minima = local_minima(curve);
  ASSERT_EQ(minima.size(), 2u);
  EXPECT_NEAR(minima[0].phase, 0.3453, 0.00005);
  EXPECT_NEAR(minima[1].phase, 0.8453, 0.00005);
  EXPECT_NEAR(minima[0].deviation_deg, 14.0, 0.05);
  EXPECT_NEAR(minima[1].deviation_deg, 14.0, 0.05);
  TrustRule rule;
  rule.threshold_deg = 14.36;
  const TrustTable t = make_trust_table(curve, rule, g.name);
  ASSERT_EQ(t.intervals.size(), 2u);
  EXPECT_DOUBLE_EQ(t.intervals[0].begin, 0.341);
  EXPECT_DOUBLE_EQ(t.intervals[0].end, 0.351);
  EXPECT_DOUBLE_EQ(t.intervals[1].begin, 0.841);
  EXPECT_DOUBLE_EQ(t.intervals[1].end, 0.851);
}

TEST(GoldenValues, Slither) {
  const auto curve = compute_curve(*find_preset("slither"), 1000);
  EXPECT_NEAR(curve.max_deviation_deg(), 18.42, 0.005);
  const auto minima = local_minima(curve);
  ASSERT_EQ(minima.size(), 2u);
  EXPECT_NEAR(minima[0].phase, 0.1198, 0.00005);
  EXPECT_NEAR(minima[1].phase, 0.6198, 0.00005);
  EXPECT_NEAR(minima[0].deviation_deg, 0.56, 0.005);
  EXPECT_NEAR(minima[1].deviation_deg, 0.56, 0.005);
}

TEST(CrossCheck, KernelAgreesWithIndependentImplementation) {
  // Deviation to 0.01 deg and angular speed to 0.5 % of its peak (the accuracy the docs promise),
  // on random gaits and every preset; the observed agreement is far tighter.
  std::mt19937 rng(29);
  std::vector<Gait> gaits = presets();
  for (int trial = 0; trial < 12; ++trial)
    gaits.push_back(test_support::random_gait(rng, 2 + 5 * trial));
  // Joint angles beyond 1.45 rad take the kernel's vector-cos path instead of sqrt(1 - sin^2).
  for (int trial = 0; trial < 4; ++trial) {
    Gait g = test_support::random_gait(rng, 16);
    g.lateral.amplitude_rad = 1.5 + 0.3 * trial;
    g.name = "large amplitude " + std::to_string(trial);
    gaits.push_back(g);
  }
  for (const Gait& g : gaits) {
    const int s = 400;
    const auto fast = compute_curve(g, s);
    const auto ref = reference::curve(g, s);
    EXPECT_LT(max_abs_diff(fast.deviation_deg, ref.deviation_deg), 0.01) << g.name;
    const double peak = *std::max_element(ref.speed_rad_cycle.begin(), ref.speed_rad_cycle.end());
    EXPECT_LT(max_abs_diff(fast.angular_speed_rad_cycle, ref.speed_rad_cycle), 0.005 * peak + 1e-9)
        << g.name;
  }
}

TEST(CrossCheck, PoseAgreesWithIndependentImplementation) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const Gait g = test_support::random_gait(rng);
    const double phi = trial / 20.0;
    const auto c = reference::chain(reference::angles(g, phi), g.robot.module_length_m);
    const GaitPose pose = evaluate_pose(g, phi);
    for (std::size_t j = 0; j < c.p.size(); ++j) {
      EXPECT_LT((c.p[j] - pose.chain.positions[j]).norm(), 1e-12);
      EXPECT_LT((c.r[j] - pose.chain.rotations[j]).norm(), 1e-12);
    }
    const Eigen::Matrix3d v = reference::chassis(c.p, c.p[0], c.r[0].col(0));
    EXPECT_LT((v - pose.chassis.axes).norm(), 1e-8);
  }
}

TEST(CrossCheck, AngularSpeedOfRollingArcIsOneTurnPerCycle) {
  // Hand-derived: with zero spatial frequency, equal amplitudes and a quarter-cycle shift on a
  // many-joint chain, the shape is (nearly) a fixed arc rolling about its long axis once per
  // cycle, so the head turns about 2 pi rad per cycle relative to the chassis.
  Gait g = *find_preset("rolling");
  g.robot.joints = 64;
  g.lateral.amplitude_rad = g.dorsal.amplitude_rad = 0.05;
  const auto curve = compute_curve(g, 1000);
  double mean = 0.0;
  for (double s : curve.angular_speed_rad_cycle) mean += s / curve.samples;
  EXPECT_NEAR(mean, 2 * std::numbers::pi, 0.02 * 2 * std::numbers::pi);
}

TEST(Curve, AngularSpeedInDegreesPerSecond) {
  Gait g = *find_preset("sidewind");
  g.temporal_freq_rad_s = std::numbers::pi;  // half a cycle per second
  const auto curve = compute_curve(g, 100);
  EXPECT_NEAR(curve.angular_speed_deg_s(5),
              curve.angular_speed_rad_cycle[5] * 0.5 * 180 / std::numbers::pi, 1e-12);
}

TEST(Curve, WorkspaceReuseGivesIdenticalResults) {
  CurveWorkspace ws;
  DeviationCurve a, b;
  compute_curve(*find_preset("slither"), 1000, ws, a);
  compute_curve(*find_preset("sidewind"), 300, ws, b);
  compute_curve(*find_preset("slither"), 1000, ws, b);
  EXPECT_EQ(a.deviation_deg, b.deviation_deg);
  EXPECT_EQ(a.angular_speed_rad_cycle, b.angular_speed_rad_cycle);
}

TEST(Curve, DeviationOnlyGivesTheSameDeviation) {
  std::mt19937 rng(37);
  CurveWorkspace ws;
  for (int trial = 0; trial < 10; ++trial) {
    const Gait g = test_support::random_gait(rng, 3 + 7 * trial);
    DeviationCurve full, dev;
    compute_curve(g, 777, ws, full);
    compute_curve(g, 777, ws, dev, CurveParts::deviation_only);
    // Not bit-identical: the kernel is built with -ffast-math, so the two code paths may contract
    // floating-point operations differently.
    ASSERT_EQ(dev.deviation_deg.size(), full.deviation_deg.size());
    for (std::size_t i = 0; i < dev.deviation_deg.size(); ++i) {
      EXPECT_NEAR(dev.deviation_deg[i], full.deviation_deg[i], 1e-7);
    }
    EXPECT_TRUE(dev.angular_speed_rad_cycle.empty());
  }
}

TEST(Curve, MinimaOnKnownCurve) {
  DeviationCurve c;
  c.samples = 10;
  // Symmetric dip at sample 3 (exact parabola: refinement stays there), a wrapped dip at 9/0.
  c.deviation_deg = {1.0, 5, 4, 3.5, 4, 6, 7, 8, 9, 0.5};
  c.angular_speed_rad_cycle.assign(10, 0.0);
  const auto m = local_minima(c);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].sample, 3);
  EXPECT_NEAR(m[0].phase, 0.3, 1e-12);
  EXPECT_NEAR(m[0].deviation_deg, 3.5, 1e-12);
  EXPECT_EQ(m[1].sample, 9);
  // Parabola through (8, 9), (9, 0.5), (10, 1.0): vertex offset 0.5 (9 - 1) / (9 - 1 + 1 - 0.5) ...
  const double prev = 9, here = 0.5, next = 1.0;
  const double delta = 0.5 * (prev - next) / (prev - 2 * here + next);
  EXPECT_NEAR(m[1].phase, (9 + delta) / 10, 1e-12);
}

TEST(Curve, FlatCurveHasNoMinima) {
  const auto curve = compute_curve(test_support::straight_gait(), 100);
  EXPECT_TRUE(local_minima(curve).empty());
}
