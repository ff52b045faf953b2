// Trust rules, trust functions, interval sets, the filter helpers and the standalone lookup.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <gaittrust/error.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/timing/timing.hpp>
#include <gaittrust/trust/filter.hpp>
#include <gaittrust/trust/trust.hpp>
#include <gaittrust/trust/trust_lookup.hpp>
#include <random>

using namespace gaittrust;

namespace {

DeviationCurve make_curve(std::vector<double> dev, std::vector<double> speed_rad_cycle = {}) {
  DeviationCurve c;
  c.samples = static_cast<int>(dev.size());
  c.temporal_freq_rad_s = 2 * std::numbers::pi;  // one cycle per second
  c.deviation_deg = std::move(dev);
  c.angular_speed_rad_cycle =
      speed_rad_cycle.empty() ? std::vector<double>(c.samples, 0.0) : speed_rad_cycle;
  return c;
}

TrustRule threshold_rule(double t, int samples) {
  TrustRule r;
  r.threshold_deg = t;
  r.samples = samples;
  return r;
}

}  // namespace

TEST(Threshold, RunsBecomeHalfOpenIntervals) {
  const auto c = make_curve({9, 1, 1, 9, 9, 9, 1, 9, 9, 9});
  const auto t = make_trust_table(c, threshold_rule(2, 10), "g");
  ASSERT_EQ(t.intervals.size(), 2u);
  EXPECT_EQ(t.intervals[0], (TrustInterval{0.1, 0.3, 1.0}));
  EXPECT_EQ(t.intervals[1], (TrustInterval{0.6, 0.7, 1.0}));
  EXPECT_DOUBLE_EQ(t.trusted_fraction(), 0.3);
}

TEST(Threshold, RunsMergeAcrossPhaseOne) {
  const auto c = make_curve({1, 1, 9, 9, 9, 9, 9, 9, 1, 1});
  const auto t = make_trust_table(c, threshold_rule(2, 10), "g");
  ASSERT_EQ(t.intervals.size(), 1u);
  EXPECT_EQ(t.intervals[0], (TrustInterval{0.8, 0.2, 1.0}));
  EXPECT_EQ(t.evaluate(0.95), 1.0);
  EXPECT_EQ(t.evaluate(0.05), 1.0);
  EXPECT_EQ(t.evaluate(0.5), 0.0);
  EXPECT_NEAR(t.trusted_fraction(), 0.4, 1e-12);
}

TEST(Threshold, RunEndingAtTheLastSampleEndsAtZero) {
  const auto c = make_curve({9, 9, 9, 9, 9, 9, 9, 9, 1, 1});
  const auto t = make_trust_table(c, threshold_rule(2, 10), "g");
  ASSERT_EQ(t.intervals.size(), 1u);
  EXPECT_EQ(t.intervals[0], (TrustInterval{0.8, 0.0, 1.0}));  // [0.8, 1) written with end 0
  EXPECT_EQ(t.evaluate(0.99), 1.0);
  EXPECT_EQ(t.evaluate(0.0), 0.0);
}

TEST(Threshold, EverythingTrustedIsZeroToOne) {
  const auto t = make_trust_table(make_curve({1, 1, 1, 1}), threshold_rule(2, 4), "g");
  ASSERT_EQ(t.intervals.size(), 1u);
  EXPECT_EQ(t.intervals[0], (TrustInterval{0.0, 1.0, 1.0}));
  EXPECT_DOUBLE_EQ(t.trusted_fraction(), 1.0);
}

TEST(Threshold, NothingTrusted) {
  const auto t = make_trust_table(make_curve({5, 5, 5, 5}), threshold_rule(2, 4), "g");
  EXPECT_TRUE(t.intervals.empty());
  EXPECT_EQ(t.evaluate(0.3), 0.0);
}

TEST(Threshold, SpeedLimitRemovesFastSamples) {
  // Speeds in rad/cycle; one cycle per second, so deg/s = rad/cycle * 180 / pi.
  const double fast = 10.0, slow = 0.1;
  const auto c = make_curve({1, 1, 1, 1, 9, 9}, {slow, fast, slow, slow, slow, slow});
  TrustRule r = threshold_rule(2, 6);
  r.max_speed_deg_s = 30.0;
  const auto t = make_trust_table(c, r, "g");
  ASSERT_EQ(t.intervals.size(), 2u);
  EXPECT_NEAR(t.intervals[0].begin, 0.0, 1e-15);
  EXPECT_NEAR(t.intervals[0].end, 1.0 / 6, 1e-15);
  EXPECT_NEAR(t.intervals[1].begin, 2.0 / 6, 1e-15);
  EXPECT_NEAR(t.intervals[1].end, 4.0 / 6, 1e-15);
}

TEST(Window, CentredOnRefinedMinima) {
  const auto curve = compute_curve(*find_preset("sidewind"), 1000);
  TrustRule r;
  r.kind = TrustRuleKind::window;
  r.window = 0.01;
  const auto t = make_trust_table(curve, r, "sidewind");
  const auto minima = local_minima(curve);
  ASSERT_EQ(t.intervals.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(t.intervals[k].begin, minima[k].phase - 0.005, 1e-12);
    EXPECT_NEAR(t.intervals[k].end, minima[k].phase + 0.005, 1e-12);
    EXPECT_NEAR(t.intervals[k].width(), 0.01, 1e-12);
  }
  // The paper's table for sidewind: trusted from 0.34 to 0.35 and 0.84 to 0.85.
  EXPECT_EQ(t.evaluate(0.345), 1.0);
  EXPECT_EQ(t.evaluate(0.845), 1.0);
  EXPECT_EQ(t.evaluate(0.36), 0.0);
}

TEST(Window, WrapsAroundZeroAndMerges) {
  // Minimum at sample 0 (phase 0): the window wraps.
  const auto c = make_curve({0, 1, 2, 3, 4, 5, 4, 3, 2, 1});
  TrustRule r;
  r.kind = TrustRuleKind::window;
  r.window = 0.2;
  r.samples = 10;
  const auto t = make_trust_table(c, r, "g");
  ASSERT_EQ(t.intervals.size(), 1u);
  EXPECT_NEAR(t.intervals[0].begin, 0.9, 1e-12);
  EXPECT_NEAR(t.intervals[0].end, 0.1, 1e-12);
  // Two minima whose windows overlap become one interval.
  const auto c2 = make_curve({5, 1, 2, 1, 5, 5, 5, 5, 5, 5});
  r.window = 0.3;
  const auto t2 = make_trust_table(c2, r, "g");
  ASSERT_EQ(t2.intervals.size(), 1u);
  // Refined minima at 0.13 and 0.27 (parabolas through 5, 1, 2 and 2, 1, 5): [0.98, 0.42).
  EXPECT_NEAR(t2.intervals[0].begin, 0.98, 1e-12);
  EXPECT_NEAR(t2.intervals[0].end, 0.42, 1e-12);
  EXPECT_NEAR(t2.intervals[0].width(), 0.44, 1e-12);
}

TEST(Smooth, LinearBetweenFullAndZero) {
  const auto c = make_curve({0, 10, 15, 20, 30});
  TrustRule r;
  r.kind = TrustRuleKind::smooth;
  r.full_deg = 10;
  r.zero_deg = 20;
  r.samples = 5;
  const auto t = make_trust_table(c, r, "g");
  EXPECT_EQ(t.kind, TrustKind::sampled);
  EXPECT_EQ(t.samples, (std::vector<double>{1, 1, 0.5, 0, 0}));
  EXPECT_DOUBLE_EQ(t.evaluate(0.5), 0.5 * 0.5 + 0.5 * 0);  // halfway between samples 2 and 3
  EXPECT_DOUBLE_EQ(t.evaluate(0.9), 0.5);                  // between sample 4 (0) and 0 (1)
  EXPECT_DOUBLE_EQ(t.evaluate(1.0), 1.0);                  // periodic
}

TEST(TrustTable, EvaluateWrapsAnyPhase) {
  TrustTable t;
  t.intervals = {{0.2, 0.4, 0.7}};
  t.default_trust = 0.1;
  EXPECT_EQ(t.evaluate(0.3), 0.7);
  EXPECT_EQ(t.evaluate(3.3), 0.7);
  EXPECT_EQ(t.evaluate(-0.7), 0.7);
  EXPECT_EQ(t.evaluate(0.4), 0.1);  // half-open
  EXPECT_EQ(t.evaluate(0.2), 0.7);
  EXPECT_NEAR(t.trusted_fraction(), 1.0, 1e-12);  // default 0.1 > 0 everywhere else
}

TEST(Intervals, IntersectionOnTheCircle) {
  const std::vector<TrustInterval> a = {{0.8, 0.3, 1}}, b = {{0.1, 0.9, 1}};
  const auto c = intersect_intervals(a, b);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], (TrustInterval{0.1, 0.3, 1}));
  EXPECT_EQ(c[1], (TrustInterval{0.8, 0.9, 1}));
}

TEST(Intervals, UnionKeepsSortedAndWrapsLast) {
  const auto u = unite_intervals({{0.5, 0.6, 1}, {0.9, 0.1, 1}, {0.55, 0.7, 1}});
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0], (TrustInterval{0.5, 0.7, 1}));
  EXPECT_EQ(u[1], (TrustInterval{0.9, 0.1, 1}));
}

TEST(Validation, RejectsOverlapAndDisorder) {
  TrustTable t;
  t.intervals = {{0.5, 0.6, 1}, {0.55, 0.7, 1}};
  EXPECT_THROW(validate(t, "x"), InputError);
  t.intervals = {{0.5, 0.6, 1}, {0.1, 0.2, 1}};
  EXPECT_THROW(validate(t, "x"), InputError);
  t.intervals = {{0.1, 0.2, 1}, {0.9, 0.15, 1}};  // wraps into the first
  EXPECT_THROW(validate(t, "x"), InputError);
  t.intervals = {{0.1, 0.2, 1}, {0.9, 0.05, 1}};
  EXPECT_NO_THROW(validate(t, "x"));
}

TEST(Filter, InformationTimesTrust) {
  Eigen::Matrix2d info;
  info << 4, 1, 1, 2;
  EXPECT_TRUE(scale_information(info, 0.5).isApprox(info * 0.5));
  EXPECT_EQ(scale_information(3.0, 0.0), 0.0);
}

TEST(Filter, CovarianceDividedByTrustAndDroppedAtZero) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity() * 0.01;
  const auto scaled = scale_covariance(r, 0.25);
  ASSERT_TRUE(scaled.has_value());
  EXPECT_TRUE(scaled->isApprox(r * 4.0));
  EXPECT_FALSE(scale_covariance(r, 0.0).has_value());
  EXPECT_TRUE(keep_measurement(0.3));
  EXPECT_FALSE(keep_measurement(0.0));
  EXPECT_THROW(keep_measurement(1.5), std::invalid_argument);
  EXPECT_THROW(scale_information(1.0, std::nan("")), std::invalid_argument);
}

TEST(Lookup, StandaloneHeaderMatchesTrustTable) {
  const auto curve = compute_curve(*find_preset("slither"), 1000);
  TrustRule r;
  r.threshold_deg = 3.0;
  const auto table = make_trust_table(curve, r, "slither");
  std::vector<lookup::StepInterval> iv;
  for (const auto& i : table.intervals) iv.push_back({i.begin, i.end, i.trust});
  TrustRule s;
  s.kind = TrustRuleKind::smooth;
  s.full_deg = 2;
  s.zero_deg = 8;
  const auto smooth = make_trust_table(curve, s, "slither");
  for (int k = -2000; k < 3000; ++k) {
    const double phase = k * 0.000731;
    EXPECT_EQ(lookup::step_trust(iv.data(), iv.size(), table.default_trust, phase),
              table.evaluate(phase))
        << phase;
    EXPECT_NEAR(lookup::sampled_trust(smooth.samples.data(), smooth.samples.size(), phase),
                smooth.evaluate(phase), 1e-12)
        << phase;
  }
  EXPECT_EQ(lookup::wrap_phase(-0.25), 0.75);
  EXPECT_EQ(lookup::wrap_phase(2.0), 0.0);
}

TEST(Timing, DwellSlowsTheTrustedShare) {
  // 10 % trusted, one cycle per second, dwell 4: 0.9 s + 0.4 s = 1.3 s; trusted share 0.4 / 1.3.
  TrustTable t;
  t.intervals = {{0.3, 0.4, 1.0}};
  const auto d = dwell_timing(t, 2 * std::numbers::pi, 4.0, 30.0);
  EXPECT_NEAR(d.nominal_cycle_time_s, 1.0, 1e-12);
  EXPECT_NEAR(d.cycle_time_s, 1.3, 1e-12);
  EXPECT_NEAR(d.trusted_time_share, 0.4 / 1.3, 1e-12);
  EXPECT_NEAR(d.trusted_frames_per_s, 30.0 * 0.4 / 1.3, 1e-12);
  const auto plain = dwell_timing(t, 2 * std::numbers::pi, 1.0, 30.0);
  EXPECT_NEAR(plain.trusted_frames_per_s, 3.0, 1e-12);
  EXPECT_EQ(dwell_timing(t, 0.0, 4.0, 30.0).cycle_time_s, 0.0);
}

namespace {

// evaluate() searches the intervals (n log m for n lookups); a plain scan is the reference.
TEST(TrustTableEvaluate, BinarySearchEqualsAPlainScan) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::uniform_int_distribution<int> count(0, 12);
    std::vector<double> cuts(2 * static_cast<std::size_t>(count(rng)));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double& c : cuts) {
      c = u(rng);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    if (cuts.size() % 2 == 1) {
      cuts.pop_back();
    }
    gaittrust::TrustTable t;
    t.default_trust = trial % 3 == 0 ? 0.25 : 0.0;
    const bool wrap = trial % 2 == 1 && cuts.size() >= 2;
    // With wrap, pair cut k with k+1 starting at 1: the last interval runs from the last cut
    // through 0 to the first.
    const std::size_t first = wrap ? 1 : 0;
    for (std::size_t k = first; k + 1 < cuts.size(); k += 2) {
      t.intervals.push_back({cuts[k], cuts[k + 1], 0.5 + 0.5 * u(rng)});
    }
    if (wrap) {
      t.intervals.push_back({cuts.back(), cuts.front(), 0.75});
    }
    ASSERT_NO_THROW(gaittrust::validate(t, "random")) << trial;
    for (int i = 0; i < 500; ++i) {
      const double phase = 3.0 * u(rng) - 1.0;
      double expected = t.default_trust;
      for (const auto& iv : t.intervals) {
        if (iv.contains(phase)) {
          expected = iv.trust;
          break;
        }
      }
      ASSERT_EQ(t.evaluate(phase), expected) << "trial " << trial << " phase " << phase;
    }
    for (const auto& iv : t.intervals) {  // the edges themselves: begin in, end out
      EXPECT_EQ(t.evaluate(iv.begin), iv.trust);
    }
  }
}

}  // namespace
