// The angular-speed artefact detector (conventions.md 17): exact against the reference model's
// chassis (a flagged step is one where the long axis reverses between two samples), silent on
// smooth gaits, and invariant where the speeds are.
#include <gtest/gtest.h>

#include <algorithm>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/curve_spikes.hpp>
#include <gaittrust/model/presets.hpp>
#include <numeric>
#include <random>

#include "reference_model.hpp"

namespace gaittrust {
namespace {

Gait preset_with_slope(const std::string& name, double slope_rad) {
  Gait g = *find_preset(name);
  g.lateral.amplitude_slope_rad = slope_rad;
  return g;
}

std::vector<int> flagged(const std::vector<char>& flags) {
  std::vector<int> out;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

// Independently (reference_model.hpp: SVD axes, x toward the head): the steps i -> i + 1 over
// which the chassis' long axis reverses.
std::vector<int> reference_x_reversals(const Gait& g, int samples) {
  std::vector<Eigen::Vector3d> x;
  for (int i = 0; i < samples; ++i) {
    const auto c = reference::chain(reference::angles(g, static_cast<double>(i) / samples),
                                    g.robot.module_length_m);
    x.push_back(reference::chassis(c.p, c.p[0], c.r[0].col(0)).col(0));
  }
  std::vector<int> out;
  for (int i = 0; i < samples; ++i) {
    if (x[i].dot(x[(i + 1) % samples]) < 0.0) out.push_back(i);
  }
  return out;
}

TEST(CurveSpikes, SidewindWithLateralSlopeFlagsTheTwoFlipsAndNothingNearby) {
  // The workbench case: sidewind, lateral slope 0.2 rad/joint, 1000 samples at 1 cycle/s.
  const Gait g = preset_with_slope("sidewind", 0.2);
  const DeviationCurve c = compute_curve(g, 1000);
  const auto f = flag_speed_spikes(c);
  ASSERT_EQ(f.size(), 1000u);
  EXPECT_EQ(flagged(f), (std::vector<int>{497, 997}));
  std::vector<double> speed(1000);
  for (int i = 0; i < 1000; ++i) speed[i] = c.angular_speed_deg_s(i);
  for (int i : {497, 997}) {
    EXPECT_GT(speed[i], 170000.0);  // a half turn in one step of 1/1000 cycle
    // The neighbours are ordinary samples, well under the rest of the curve's maximum.
    for (int k = -5; k <= 5; ++k) {
      if (k != 0) {
        EXPECT_LT(speed[(i + k + 1000) % 1000], 2000.0) << i + k;
      }
    }
  }
  // The deviation jumps to about 180 deg minus itself there: the long axis flipped.
  EXPECT_NEAR(c.deviation_deg[497] + c.deviation_deg[498], 180.0, 1.0);
}

TEST(CurveSpikes, FlagsExactlyTheReferenceModelsLongAxisReversals) {
  for (const auto& p : presets()) {
    for (double slope : {0.0, 0.1, 0.2, 0.3}) {
      for (int samples : {100, 250, 1000}) {
        const Gait g = preset_with_slope(p.name, slope);
        EXPECT_EQ(flagged(flag_speed_spikes(compute_curve(g, samples))),
                  reference_x_reversals(g, samples))
            << p.name << " slope " << slope << " S " << samples;
      }
    }
  }
}

TEST(CurveSpikes, SmoothGaitsHaveNoFlaggedSample) {
  // Every preset as shipped, at coarse and fine sampling; and linear progression with a slope,
  // whose chassis y turns fast (over about 1 % of the cycle, 42 000 deg/s) but resolvably.
  for (const auto& p : presets()) {
    for (int samples : {kMinSamples, 10, 100, 1000, 4000}) {
      EXPECT_EQ(flagged(flag_speed_spikes(compute_curve(p, samples))), std::vector<int>{})
          << p.name << " S " << samples;
    }
  }
  for (int samples : {250, 1000, 4000}) {
    const DeviationCurve c = compute_curve(preset_with_slope("linear_progression", 0.2), samples);
    EXPECT_GT(*std::max_element(c.angular_speed_rad_cycle.begin(), c.angular_speed_rad_cycle.end()),
              30.0 * (*std::min_element(c.angular_speed_rad_cycle.begin(),
                                        c.angular_speed_rad_cycle.end()) +
                      1.0));
    EXPECT_EQ(flagged(flag_speed_spikes(c)), std::vector<int>{}) << samples;
  }
}

TEST(CurveSpikes, IndependentOfTheRateAndTheCameraMount) {
  const Gait base = preset_with_slope("sidewind", 0.2);
  const auto expected = flag_speed_spikes(compute_curve(base, 1000));
  Gait other = base;
  other.temporal_freq_rad_s *= 3.7;
  other.robot.camera_mount.pitch_deg = 30.0;
  other.robot.camera_mount.yaw_deg = -20.0;
  EXPECT_EQ(flag_speed_spikes(compute_curve(other, 1000)), expected);
}

TEST(CurveSpikes, ShiftsWithTheSamplesAndScalesAway) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int s = 20 + static_cast<int>(u(rng) * 500);
    std::vector<double> v(static_cast<std::size_t>(s));
    for (int i = 0; i < s; ++i) {
      v[i] = s * (0.1 + 0.05 * std::sin(6.283185307179586 * i / s + trial));  // rad per cycle
    }
    // A few spikes of a half turn in one step, one pair adjacent.
    const int a = static_cast<int>(u(rng) * s);
    for (int i : {a, (a + 1) % s, (a + s / 2) % s}) v[i] = s * 3.1;
    const auto f = flag_speed_spikes(v);
    std::vector<int> want = {a, (a + 1) % s, (a + s / 2) % s};
    std::sort(want.begin(), want.end());
    EXPECT_EQ(flagged(f), want) << trial;
    const int shift = static_cast<int>(u(rng) * s);
    std::vector<double> rotated(v.size());
    std::vector<char> rotated_flags(f.size());
    for (int i = 0; i < s; ++i) {
      rotated[(i + shift) % s] = v[i];
      rotated_flags[(i + shift) % s] = f[i];
    }
    EXPECT_EQ(flag_speed_spikes(rotated), rotated_flags) << trial;
    std::vector<double> scaled = v;
    for (auto& x : scaled) x *= 2.5;  // faster steps stay flagged; the ratios do not change
    EXPECT_EQ(flag_speed_spikes(scaled), f) << trial;
  }
}

TEST(CurveSpikes, AFastResolvedStretchIsNotASpike) {
  // Half-turn steps over a quarter of the cycle: unresolvable, but not isolated.
  std::vector<double> v(400, 0.01 * 400);
  for (int i = 100; i < 200; ++i) v[i] = 3.0 * 400;
  EXPECT_EQ(flagged(flag_speed_spikes(v)), std::vector<int>{});
  // One isolated step of a fifth of a turn: isolated, but resolvable.
  std::vector<double> w(400, 0.01 * 400);
  w[50] = 1.25 * 400;
  EXPECT_EQ(flagged(flag_speed_spikes(w)), std::vector<int>{});
  w[50] = 1.6 * 400;  // just over a quarter turn
  EXPECT_EQ(flagged(flag_speed_spikes(w)), std::vector<int>{50});
  EXPECT_TRUE(flag_speed_spikes(std::vector<double>{}).empty());
  DeviationCurve no_speed;
  EXPECT_TRUE(flag_speed_spikes(no_speed).empty());
}

}  // namespace
}  // namespace gaittrust
