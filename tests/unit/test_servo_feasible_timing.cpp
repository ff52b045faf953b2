// The servo-feasible timing designer (conventions.md 21): every sample of a designed warp keeps
// every joint under W and the phase acceleration under A; the highest average rate is reached and
// 1 % more is refused; with a constant rate (A = 0) the highest is W / max|dalpha/dphase|; the
// head designer's limit still holds where trusted; the CLI's options and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/joint_speed_need.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <gaittrust/timing/timing_servo_check.hpp>
#include <gaittrust/trust/trust.hpp>
#include <numbers>
#include <random>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"
#include "test_support.hpp"

using namespace gaittrust;

namespace {

// Relative tolerance of a limit at a sample: the warp keeps it exactly on its cells up to the
// rounding of sqrt and of summed times (measured under 1e-13); this allows 1e-9.
constexpr double kServoTol = 1e-9;
// The acceleration is measured from differences of the knot times (rounded sums), a rate change
// of about 1e-5 of the rate between cells: the designer keeps a margin of 1e-6, this allows it.
constexpr double kAccelTol = 1e-6;

Gait servo_preset(const char* name) {
  return *find_preset(name);
}

using test_support::contains;

std::string fmt_g6(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The largest |dalpha/dphase| of any joint, by central differences of the gait's own angles at
// 100000 phases (independent of joint_speed_need's closed form).
double sampled_max_joint_rate(const Gait& g) {
  const int n = 100000;
  const double h = 1e-6;
  double peak = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / n;
    for (int j = 0; j < g.robot.joints; ++j) {
      peak = std::max(
          peak, std::fabs(g.joint_angle_rad(j, x + h) - g.joint_angle_rad(j, x - h)) / (2 * h));
    }
  }
  return peak;
}

// Every joint's speed at `n` times spread evenly over the warped cycle, two ways: the chord
// |alpha(phase(t + dt)) - alpha(phase(t))| / dt (never above the peak speed on it), and the
// closed-form dalpha/dphase at phase(t) times the table's rate there. The worst ratio to W.
double worst_joint_ratio(const TimingTable& t, const Gait& g, double w, int n) {
  const double dt = t.cycle_time_s / n;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double p0 = t.phase_at(i * dt);
    const double p1 = t.phase_at((i + 1) * dt);
    const double rate = t.rate_cycles_per_s(p0);
    for (int j = 0; j < g.robot.joints; ++j) {
      const double chord = std::fabs(g.joint_angle_rad(j, p1) - g.joint_angle_rad(j, p0)) / dt;
      const double exact = std::fabs(joint_rate_rad_cycle(g, j, p0)) * rate;
      worst = std::max({worst, chord / w, exact / w});
    }
  }
  return worst;
}

// The largest phase acceleration, from the table's own time_at at `cells` equal cells: the rate
// change between neighbouring cells over the time between their midpoints, cyclic.
double worst_accel(const TimingTable& t, int cells) {
  std::vector<double> r(cells);
  for (int k = 0; k < cells; ++k) {
    const double t0 = t.time_at(static_cast<double>(k) / cells);
    const double t1 =
        k + 1 == cells ? t.cycle_time_s : t.time_at(static_cast<double>(k + 1) / cells);
    r[k] = 1.0 / cells / (t1 - t0);
  }
  double worst = 0.0;
  for (int k = 0; k < cells; ++k) {
    const double a = r[(k + cells - 1) % cells], b = r[k];
    worst = std::max(worst, std::fabs(b - a) / (0.5 / cells / a + 0.5 / cells / b));
  }
  return worst;
}

std::vector<Gait> servo_gaits() {
  std::vector<Gait> gaits{servo_preset("slither"), servo_preset("sidewind")};
  std::mt19937 rng(23);
  for (int i = 0; i < 3; ++i) {
    gaits.push_back(test_support::random_gait(rng));
  }
  return gaits;
}

}  // namespace

TEST(ServoFeasibleTiming, NeedIsExactAndMatchesSampledDerivatives) {
  for (const Gait& g : servo_gaits()) {
    double peak = 0.0;
    for (int j = 0; j < g.robot.joints; ++j) {
      peak = std::max(peak, max_joint_rate_rad_cycle(g, j));
    }
    const JointSpeedNeed need = joint_speed_need(g, kServoTimingCells);
    EXPECT_EQ(*std::max_element(need.rad_cycle.begin(), need.rad_cycle.end()), peak) << g.name;
    EXPECT_NEAR(sampled_max_joint_rate(g), peak, 1e-6 * peak) << g.name;
    // Each cell's need is at least every sampled |dalpha/dphase| inside it.
    for (int k = 0; k < need.cells(); k += 7) {
      const double x = (k + 0.37) / need.cells();
      for (int j = 0; j < g.robot.joints; ++j) {
        EXPECT_LE(std::fabs(joint_rate_rad_cycle(g, j, x)), need.rad_cycle[k] * (1 + 1e-12));
      }
    }
  }
}

TEST(ServoFeasibleTiming, ConstantRateHighestIsLimitOverPeakJointRate) {
  for (const Gait& g : servo_gaits()) {
    double peak = 0.0;
    for (int j = 0; j < g.robot.joints; ++j) {
      peak = std::max(peak, max_joint_rate_rad_cycle(g, j));
    }
    const double w = 2.5;
    const double h = highest_servo_feasible_rate(g, {w, 0.0});  // A = 0: one constant rate
    EXPECT_NEAR(h, w / peak, 1e-12 * h) << g.name;
    EXPECT_NEAR(h, w / sampled_max_joint_rate(g), 1e-6 * h) << g.name;
    // Properties: a bounded acceleration lies between the constant and the free warp; W scales
    // the free warp's highest rate linearly.
    const double bounded = highest_servo_feasible_rate(g, {w, 5.0});
    const double free =
        highest_servo_feasible_rate(g, {w, std::numeric_limits<double>::infinity()});
    EXPECT_GE(bounded, h * (1 - 1e-12));
    EXPECT_LE(bounded, free * (1 + 1e-12));
    EXPECT_NEAR(highest_servo_feasible_rate(g, {2 * w, std::numeric_limits<double>::infinity()}),
                2 * free, 1e-9 * free);
  }
}

TEST(ServoFeasibleTiming, EverySampleUnderLimitsAndHighestReachedNotExceeded) {
  for (const Gait& g : servo_gaits()) {
    const ServoLimits limits{2.0, 0.02};  // A low enough to bind on every gait here
    const ServoFeasibleDesigner d(g, limits);
    const double h = d.highest_average_rate();
    ASSERT_TRUE(std::isfinite(h) && h > 0.0);
    for (double share : {0.3, 0.9, 1.0}) {
      const auto t = d.design_average(share * h, g.name, "head_camera");
      ASSERT_TRUE(t) << g.name << " at " << share;
      EXPECT_NEAR(t->cycle_time_s, 1.0 / (share * h), 1e-9 / (share * h));
      EXPECT_LE(worst_joint_ratio(*t, g, limits.max_joint_speed_rad_s, 40000), 1 + kServoTol)
          << g.name << " at " << share;
      EXPECT_LE(worst_accel(*t, kServoTimingCells),
                limits.max_phase_accel_cycles_per_s2 * (1 + kAccelTol));
      const TimingServoDemand demand = timing_servo_demand(*t, g, kServoTimingCells);
      EXPECT_LE(demand.peak_joint_speed_rad_s, limits.max_joint_speed_rad_s * (1 + kServoTol));
      EXPECT_LE(demand.peak_phase_accel_cycles_per_s2,
                limits.max_phase_accel_cycles_per_s2 * (1 + kAccelTol));
    }
    // At the highest rate the limit is reached somewhere (the bound is tight, not loose).
    const auto top = d.design_average(h, g.name, "head_camera");
    EXPECT_GT(timing_servo_demand(*top, g, kServoTimingCells).peak_joint_speed_rad_s,
              0.999 * limits.max_joint_speed_rad_s);
    // And the acceleration bound binds too (without it the caps alone would break it).
    EXPECT_GT(timing_servo_demand(*top, g, kServoTimingCells).peak_phase_accel_cycles_per_s2,
              0.999 * limits.max_phase_accel_cycles_per_s2);
    const double unbounded = ServoFeasibleDesigner(g, {limits.max_joint_speed_rad_s,
                                                       std::numeric_limits<double>::infinity()})
                                 .highest_average_rate();
    EXPECT_GT(unbounded, h * 1.001) << g.name;
    EXPECT_FALSE(d.design_average(1.01 * h, g.name, "head_camera")) << g.name;
    // The uniform timing at the same rate breaks the joint limit (the design is what keeps it).
    const TimingServoDemand uniform =
        timing_servo_demand(uniform_timing(h, g.name), g, kServoTimingCells);
    EXPECT_GT(uniform.peak_joint_speed_rad_s, limits.max_joint_speed_rad_s * (1 + 1e-6));
    EXPECT_LT(uniform.peak_phase_accel_cycles_per_s2, 1e-6);  // time_at rounding only
  }
}

TEST(ServoFeasibleTiming, HeadLimitStillHoldsWhereTrusted) {
  const Gait g = servo_preset("slither");
  const DeviationCurve c = compute_curve(g, nullptr, 1000);
  TrustRule rule;
  rule.threshold_deg = 10.0;
  rule.samples = c.samples;
  const TrustTable trust = make_trust_table(c, rule, g.name);
  const TimingDesigner head(c, trust, 120.0);
  const ServoFeasibleDesigner d(g, {3.0, 6.0}, &head);
  EXPECT_LE(d.highest_average_rate(), 1.0 / head.min_cycle_time_s() * (1 + 1e-12));
  const auto t = d.design_average(0.8 * d.highest_average_rate(), g.name, "head_camera");
  ASSERT_TRUE(t);
  int limited = 0;
  for (const TimingPiece& p : head.pieces()) {
    if (std::isfinite(p.max_rate_cycles_per_s) && p.end > p.begin) {
      ++limited;
      const double mid = 0.5 * (p.begin + p.end);
      EXPECT_LE(t->rate_cycles_per_s(mid), p.max_rate_cycles_per_s * (1 + kServoTol)) << mid;
    }
  }
  EXPECT_GT(limited, 0);
  EXPECT_GT(t->trusted_time_share, 0.0);
  EXPECT_LE(worst_joint_ratio(*t, g, 3.0, 100000), 1 + kServoTol);
}

TEST(ServoFeasibleTiming, RejectsBadLimits) {
  const Gait g = servo_preset("slither");
  EXPECT_THROW(ServoFeasibleDesigner(g, {0.0, 1.0}), InputError);
  EXPECT_THROW(ServoFeasibleDesigner(g, {1.0, -1.0}), InputError);
  EXPECT_THROW(ServoFeasibleDesigner(g, {std::nan(""), 1.0}), InputError);
}

namespace {

// The CLI's inputs in process: slither's 1000-sample curve, trusted at 10 deg, head at 120 deg/s.
struct ServoCliCase {
  Gait gait = servo_preset("slither");
  DeviationCurve curve = compute_curve(gait, nullptr, 1000);
  TrustTable trust;
  ServoCliCase() {
    TrustRule rule;
    rule.threshold_deg = 10.0;
    rule.samples = curve.samples;
    trust = make_trust_table(curve, rule, gait.name);
  }
};

const std::string kServoCliArgs =
    "timing --preset slither --threshold-deg 10 --max-speed-deg-s 120 --max-joint-speed 3 "
    "--max-phase-accel 2 ";

}  // namespace

TEST(ServoFeasibleTimingCli, WritesTheDesignersTableAndRefusesAboveTheHighest) {
  const ServoCliCase c;
  const TimingDesigner head(c.curve, c.trust, 120.0);
  const ServoFeasibleDesigner d(c.gait, {3.0, 2.0}, &head);
  const double h = d.highest_average_rate();
  const auto dir = test_support::fresh_temp_dir("servo_timing_cli");
  const std::string out = (dir / "t.json").string();
  const auto ok =
      test_support::run(kServoCliArgs + "--average-cycles-per-s " + io::format_number(0.9 * h) +
                        " --out " + test_support::quoted(out));
  ASSERT_EQ(ok.code, 0) << ok.err;
  const TimingTable t = io::read_timing_file(out);
  EXPECT_EQ(t, *d.design_average(0.9 * h, c.gait.name, "head_camera"));
  EXPECT_LE(timing_servo_demand(t, c.gait, kServoTimingCells).peak_joint_speed_rad_s,
            3.0 * (1 + kServoTol));
  EXPECT_TRUE(contains(ok.err, "highest feasible average rate " + fmt_g6(h))) << ok.err;
  // The highest as printed (shortest round trip) is feasible; 1 % above is exit 2, nothing written.
  const auto top = test_support::run(kServoCliArgs + "--average-cycles-per-s " +
                                     io::format_number(h) + " --out " + test_support::quoted(out));
  EXPECT_EQ(top.code, 0) << top.err;
  const std::string refused = (dir / "refused.json").string();
  const auto no =
      test_support::run(kServoCliArgs + "--average-cycles-per-s " + io::format_number(1.01 * h) +
                        " --out " + test_support::quoted(refused));
  EXPECT_EQ(no.code, 2);
  for (const char* part : {"--average-cycles-per-s", "at most", "joint ", "at phase", "3 rad/s"}) {
    EXPECT_TRUE(contains(no.err, part)) << part << " in " << no.err;
  }
  EXPECT_FALSE(std::filesystem::exists(refused));
}

TEST(ServoFeasibleTimingCli, DefaultsToTheRobotsLimitAndRefusesBadOptions) {
  const auto dir = test_support::fresh_temp_dir("servo_timing_defaults");
  Gait g = servo_preset("slither");
  g.robot.max_joint_speed_rad_s = 2.0;
  const std::string gait = (dir / "limited.gait.json").string();
  io::write_gait_file(gait, g);
  const std::string base = "timing --gait " + test_support::quoted(gait) +
                           " --threshold-deg 10 --max-speed-deg-s 120 --average-cycles-per-s 0.2 ";
  const auto robot =
      test_support::run(base + "--out " + test_support::quoted((dir / "a.json").string()));
  ASSERT_EQ(robot.code, 0) << robot.err;
  EXPECT_TRUE(contains(robot.err, "2 rad/s (robot.max_joint_speed_rad_s)")) << robot.err;
  // 0: no joint limit, the head designer's own table (and summary).
  const auto none = test_support::run(base + "--max-joint-speed 0 --out " +
                                      test_support::quoted((dir / "b.json").string()));
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_FALSE(contains(none.err, "servo-feasible"));
  for (const char* bad :
       {"--max-joint-speed -1", "--max-phase-accel -2", "--max-joint-speed nan"}) {
    const auto r =
        test_support::run(base + bad + " --out " + test_support::quoted((dir / "c.json").string()));
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_FALSE(std::filesystem::exists(dir / "c.json"));
  }
  // A curve CSV has no joints.
  const std::string csv = (dir / "c.csv").string();
  ASSERT_EQ(test_support::run("curve --preset slither --out " + test_support::quoted(csv)).code, 0);
  const auto r = test_support::run(
      "timing --curve " + test_support::quoted(csv) +
      " --curve-cycles-per-s 1 --threshold-deg 10 --max-speed-deg-s 120 --cycles-per-s 1 "
      "--max-phase-accel 1 --out " +
      test_support::quoted((dir / "d.json").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "a curve CSV has no joints")) << r.err;
}
