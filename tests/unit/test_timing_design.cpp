// The timing designer: the limit holds at every trusted sample however the rate there is read,
// against an independent curve (reference_model.hpp); the cycle is within 2 % of the least
// possible and no slower than a brute-force search; the knots are a valid table; the average-rate
// solver; the CLI's errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/trust/trust.hpp>
#include <limits>
#include <numbers>
#include <random>

#include "../support/run_program.hpp"
#include "../support/shared_helpers.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"

using namespace gaittrust;

namespace {

using test_support::kDegPerRad;

// What the checks know, from the independent implementation: the head's rotation per cycle over
// each sample step (deg) and which samples a threshold trusts.
struct TimingReference {
  int samples = 0;
  std::vector<double> speed_deg_cycle;
  std::vector<bool> trusted;
};

TimingReference reference_of(const Gait& g, int samples, const TrustTable& trust) {
  const reference::Curve c = reference::curve(g, samples);
  TimingReference r;
  r.samples = samples;
  for (int i = 0; i < samples; ++i) {
    r.speed_deg_cycle.push_back(c.speed_rad_cycle[i] * kDegPerRad);
    r.trusted.push_back(trust.evaluate(static_cast<double>(i) / samples) > 0.0);
  }
  return r;
}

// The worst ratio head speed / limit at a trusted sample, reading the warped rate there two
// ways: the knot segment on the right and the one on the left. (Not the average over the
// sample's step: where the step leaves the trusted interval it runs at the base rate, and inside
// the designer knows the speed finer than the step's average; test_timing_fine_limit.cpp checks
// every phase with G > 0 against a finer model.) A sample step that turns more than 90 deg is
// the chassis frame flipping, not motion, and is not read.
double worst_ratio(const TimingTable& t, const TimingReference& ref, double limit_deg_s) {
  double worst = 0.0;
  const double step = 1.0 / ref.samples;
  for (int i = 0; i < ref.samples; ++i) {
    if (!ref.trusted[i] || ref.speed_deg_cycle[i] > 90.0 * ref.samples) continue;
    const double phi = i * step;
    const double right = t.rate_cycles_per_s(phi);
    const double left = t.rate_cycles_per_s(phi - 1e-12);
    const double rate = std::max(right, left);
    worst = std::max(worst, ref.speed_deg_cycle[i] * rate / limit_deg_s);
  }
  return worst;
}

// The least cycle time any warp can have: every trusted sample's step at its own limit (or the
// base rate), the rest at the base rate. No warp meeting the limit on the step average is faster.
double least_cycle_s(const TimingReference& ref, double limit_deg_s, double base) {
  double t = 0.0;
  for (int i = 0; i < ref.samples; ++i) {
    double rate = base;
    if (ref.trusted[i] && ref.speed_deg_cycle[i] > 0.0) {
      rate = std::min(base, limit_deg_s / ref.speed_deg_cycle[i]);
    }
    t += 1.0 / ref.samples / rate;
  }
  return t;
}

void expect_valid_knots(const TimingTable& t) {
  ASSERT_GE(t.knot_phase.size(), 2u);
  EXPECT_EQ(t.knot_phase.front(), 0.0);
  EXPECT_EQ(t.knot_time_s.front(), 0.0);
  EXPECT_EQ(t.knot_phase.back(), 1.0);
  EXPECT_EQ(t.knot_time_s.back(), t.cycle_time_s);
  for (std::size_t k = 1; k < t.knot_phase.size(); ++k) {
    EXPECT_GT(t.knot_phase[k], t.knot_phase[k - 1]) << k;
    EXPECT_GT(t.knot_time_s[k], t.knot_time_s[k - 1]) << k;
  }
  EXPECT_NO_THROW(validate(t, "test"));
}

TrustTable threshold_table(const DeviationCurve& c, double threshold_deg, const std::string& g) {
  TrustRule rule;
  rule.threshold_deg = threshold_deg;
  rule.samples = c.samples;
  return make_trust_table(c, rule, g);
}

// A threshold trusting about `share` of the samples.
double quantile_threshold(const DeviationCurve& c, double share) {
  std::vector<double> d = c.deviation_deg;
  std::sort(d.begin(), d.end());
  return d[static_cast<std::size_t>(share * (d.size() - 1))];
}

}  // namespace

TEST(TimingDesign, BlurLimitIsBlurOverFocalTimesExposure) {
  // 1 px at 609 px focal length and 1/60 s: 60/609 rad/s.
  EXPECT_NEAR(blur_limit_deg_s(1.0, 1.0 / 60.0, 609.0), 60.0 / 609.0 * 180.0 / std::numbers::pi,
              1e-12);
  EXPECT_NEAR(blur_px(blur_limit_deg_s(2.5, 0.01, 500.0), 0.01, 500.0), 2.5, 1e-12);
}

// A small gait (S = 24) where everything can be searched: for each sample step, the fastest
// rate on a fine grid that keeps the independent check passing, the other steps held slowest.
// The designer must pass the same check and be no slower than the best such step-wise warp
// (its lead-ins are cheaper than slowing a whole step), and within 2 % of the least possible.
TEST(TimingDesign, NoSlowerThanBruteForceSearchOnASmallGait) {
  const Gait g = *find_preset("sidewind");
  const int s = 24;
  const DeviationCurve c = compute_curve(g, s);
  const TrustTable trust = threshold_table(c, quantile_threshold(c, 0.3), g.name);
  const TimingReference ref = reference_of(g, s, trust);
  const double base = 2.0, limit = 40.0;
  const TimingDesigner designer(c, trust, limit);
  const TimingTable t = designer.design(base, g.name, "head_camera");
  expect_valid_knots(t);
  EXPECT_LE(worst_ratio(t, ref, limit), 1.0);

  std::vector<double> grid;  // rates from base / 1000 to base, 0.1 % apart
  for (double r = base; r > base / 1000; r /= 1.001) grid.push_back(r);
  std::vector<double> rate(s, grid.back());
  auto table_of = [&](const std::vector<double>& rates) {
    TimingTable b;
    b.base_cycles_per_s = base;
    b.max_speed_deg_s = limit;
    b.knot_phase = {0.0};
    b.knot_time_s = {0.0};
    for (int i = 0; i < s; ++i) {
      b.knot_phase.push_back(i + 1 == s ? 1.0 : (i + 1.0) / s);
      b.knot_time_s.push_back(b.knot_time_s.back() + 1.0 / s / rates[i]);
    }
    b.cycle_time_s = b.knot_time_s.back();
    return b;
  };
  for (int i = 0; i < s; ++i) {
    for (double r : grid) {  // fastest first
      std::vector<double> trial = rate;
      trial[i] = r;
      if (worst_ratio(table_of(trial), ref, limit) <= 1.0) {
        rate[i] = r;
        break;
      }
    }
  }
  const TimingTable brute = table_of(rate);
  ASSERT_LE(worst_ratio(brute, ref, limit), 1.0);
  EXPECT_LE(t.cycle_time_s, brute.cycle_time_s * 1.001);
  const double least = least_cycle_s(ref, limit, base);
  EXPECT_GE(t.cycle_time_s, least * (1 - 1e-9));
  EXPECT_LE(t.cycle_time_s, least * 1.02);
  EXPECT_GT(t.cycle_time_s, 1.5 / base);  // the limit really slows this gait
}

TEST(TimingDesign, RandomGaitsMeetTheLimitWithValidKnots) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> share(0.05, 0.6), squeeze(0.02, 0.9), base(0.2, 3.0);
  int slowed = 0;
  for (int n = 0; n < 25; ++n) {
    const Gait g = test_support::random_gait(rng);
    const int s = 600;
    const DeviationCurve c = compute_curve(g, s);
    const TrustTable trust = threshold_table(c, quantile_threshold(c, share(rng)), g.name);
    const TimingReference ref = reference_of(g, s, trust);
    double peak = 0.0;
    for (int i = 0; i < s; ++i)
      if (ref.trusted[i]) peak = std::max(peak, ref.speed_deg_cycle[i]);
    const double rate = base(rng);
    const double limit = peak * rate * squeeze(rng);
    const TimingDesigner designer(c, trust, limit);
    const TimingTable t = designer.design(rate, g.name, "head_camera");
    expect_valid_knots(t);
    EXPECT_LE(worst_ratio(t, ref, limit), 1.0) << n;
    EXPECT_LE(designer.peak_trusted_speed_deg_s(rate, true), limit) << n;
    const double least = least_cycle_s(ref, limit, rate);
    EXPECT_GE(t.cycle_time_s, least * (1 - 1e-9)) << n;
    EXPECT_LE(t.cycle_time_s, least * 1.02) << n;
    EXPECT_NEAR(t.cycle_time_s, designer.cycle_time_s(rate), 1e-12 * t.cycle_time_s);
    EXPECT_GE(t.trusted_time_share, trust.trusted_fraction() - 1e-12);  // slowing adds time
    slowed += t.knot_phase.size() > 2;
  }
  EXPECT_GE(slowed, 20);
}

// Window and smooth tables: G > 0 between samples too; the limit still holds at every trusted
// sample and the knots stay valid.
TEST(TimingDesign, WindowAndSmoothTablesMeetTheLimit) {
  const Gait g = *find_preset("slither");
  const DeviationCurve c = compute_curve(g, 1000);
  TrustRule window;
  window.kind = TrustRuleKind::window;
  window.window = 0.0137;
  TrustRule smooth;
  smooth.kind = TrustRuleKind::smooth;
  smooth.full_deg = 3;
  smooth.zero_deg = 9;
  for (const TrustRule& rule : {window, smooth}) {
    const TrustTable trust = make_trust_table(c, rule, g.name);
    const TimingReference ref = reference_of(g, 1000, trust);
    const TimingDesigner designer(c, trust, 20.0);
    const TimingTable t = designer.design(1.5, g.name, "head_camera");
    expect_valid_knots(t);
    EXPECT_LE(worst_ratio(t, ref, 20.0), 1.0);
    EXPECT_LE(t.cycle_time_s, least_cycle_s(ref, 20.0, 1.5) * 1.02);
  }
}

// With fine sampling the sampled design converges on the exact integral of dphi / r(phi): here
// the least cycle of a 16 000-sample curve.
TEST(TimingDesign, FineSamplingIsWithinTwoPercentOfTheExactIntegral) {
  const Gait g = *find_preset("sidewind");
  const double limit = 30.0, base = 1.0;
  const DeviationCurve fine = compute_curve(g, 16000);
  const TimingReference exact = reference_of(g, 16000, threshold_table(fine, 20.0, g.name));
  const double integral = least_cycle_s(exact, limit, base);
  const DeviationCurve c = compute_curve(g, 1000);
  const TimingTable t =
      TimingDesigner(c, threshold_table(c, 20.0, g.name), limit).design(base, g.name, "cam");
  EXPECT_NEAR(t.cycle_time_s / integral, 1.0, 0.02);
  EXPECT_GT(t.cycle_time_s, 2.0);  // the limit matters here
}

TEST(TimingDesign, AMetLimitGivesTheIdentity) {
  const Gait g = *find_preset("slither");
  const DeviationCurve c = compute_curve(g, 500);
  const TrustTable trust = threshold_table(c, 10.0, g.name);
  const TimingDesigner designer(c, trust, 1e6);
  EXPECT_TRUE(designer.is_identity(0.5));
  const TimingTable t = designer.design(0.5, g.name, "head_camera");
  EXPECT_EQ(t.knot_phase, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(t.knot_time_s, (std::vector<double>{0.0, 2.0}));
  EXPECT_NEAR(t.trusted_time_share, trust.trusted_fraction(), 1e-12);
}

TEST(TimingDesign, BadInputThrows) {
  const Gait g = *find_preset("sidewind");
  const DeviationCurve c = compute_curve(g, 200);
  EXPECT_THROW(TimingDesigner(c, threshold_table(c, 1.0, g.name), 10.0), InputError);  // none
  const TrustTable trust = threshold_table(c, 20.0, g.name);
  for (double v : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_THROW(TimingDesigner(c, trust, v), InputError) << v;
  const TimingDesigner designer(c, trust, 10.0);
  for (double base : {0.0, -2.0, std::nan("")})
    EXPECT_THROW(designer.design(base, "g", "s"), InputError) << base;
}

TEST(TimingDesign, AverageRateSolverHitsTheCycleTime) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> stretch(1.001, 4.0);
  for (int n = 0; n < 20; ++n) {
    const Gait g = test_support::random_gait(rng);
    const DeviationCurve c = compute_curve(g, 400);
    const TimingDesigner designer(c, threshold_table(c, quantile_threshold(c, 0.3), g.name), 15.0);
    const double least = designer.min_cycle_time_s();
    ASSERT_GT(least, 0.0);
    const double target = least * stretch(rng);
    const auto base = designer.base_rate_for_cycle_time(target);
    ASSERT_TRUE(base) << n;
    EXPECT_NEAR(designer.cycle_time_s(*base), target, 1e-12 * target) << n;
    EXPECT_NEAR(designer.design(*base, "g", "s").cycle_time_s, target, 1e-12 * target) << n;
    // Monotone: a faster base rate gives a shorter cycle.
    EXPECT_LT(designer.cycle_time_s(*base * 1.01), target);
    EXPECT_GT(designer.cycle_time_s(*base / 1.01), target);
    // The trusted phases alone at their limit cannot be beaten.
    EXPECT_FALSE(designer.base_rate_for_cycle_time(least));
    EXPECT_FALSE(designer.base_rate_for_cycle_time(least * 0.9));
    EXPECT_FALSE(designer.base_rate_for_cycle_time(0.0));
  }
}

namespace {

std::string asset(const std::string& name) {
  return "'" GAITTRUST_SOURCE_DIR "/assets/gaits/" + name + ".gait.json'";
}

}  // namespace

TEST(TimingCli, WritesTheLibrarysTableAndASummary) {
  const auto out = (test_support::scratch() / "sidewind.timing.json").string();
  const auto r =
      test_support::run("timing --gait " + asset("sidewind") +
                        " --threshold-deg 20 --blur-px 5 --cycles-per-s 1 --out '" + out + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const Gait g = *find_preset("sidewind");
  const DeviationCurve c = compute_curve(g, 1000);
  const TimingTable expected =
      TimingDesigner(c, threshold_table(c, 20.0, g.name), blur_limit_deg_s(5, 1 / 60.0, 609))
          .design(1.0, g.name, "head_camera");
  EXPECT_EQ(io::read_timing_file(out), expected);
  for (const char* part :
       {"cycle time", "trusted frames per cycle at 30 fps", "worst blur", "5 px warped"}) {
    EXPECT_NE(r.err.find(part), std::string::npos) << part << "\n" << r.err;
  }
  // Every format carries the same table; the average rate gives a cycle of 1/A s.
  const auto csv =
      test_support::run("timing --gait " + asset("sidewind") +
                        " --threshold-deg 20 --blur-px 5 --cycles-per-s 1 --format csv");
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(io::parse_timing(csv.out, "csv"), expected);
  const auto avg = test_support::run("timing --gait " + asset("slither") +
                                     " --window 0.02 --max-speed-deg-s 25 "
                                     "--average-cycles-per-s 0.5");
  ASSERT_EQ(avg.code, 0) << avg.err;
  EXPECT_NEAR(io::parse_timing(avg.out, "json").cycle_time_s, 2.0, 1e-12);
  EXPECT_NE(avg.err.find("uniform at the average rate instead"), std::string::npos) << avg.err;
}

TEST(TimingCli, AMetLimitSaysIdentityAndExitsZero) {
  const auto r = test_support::run("timing --gait " + asset("slither") +
                                   " --threshold-deg 10 --max-speed-deg-s 100000 "
                                   "--cycles-per-s 0.25");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("identity"), std::string::npos) << r.err;
  const TimingTable t = io::parse_timing(r.out, "stdout");
  EXPECT_EQ(t.knot_phase.size(), 2u);
  EXPECT_EQ(t.cycle_time_s, 4.0);
}

// The identity warp is still a table: written to --out, valid, and said to be the identity.
TEST(TimingCli, AMetLimitStillWritesAValidFile) {
  const auto out = (test_support::scratch() / "identity.timing.csv").string();
  const auto r = test_support::run("timing --gait " + asset("slither") +
                                   " --window 0.05 --blur-px 100000 --average-cycles-per-s 0.5 "
                                   "--out '" +
                                   out + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("the warp is the identity"), std::string::npos) << r.err;
  const TimingTable t = io::read_timing_file(out);
  EXPECT_NO_THROW(validate(t, "test"));
  EXPECT_EQ(t.knot_phase, (std::vector<double>{0.0, 1.0}));
  EXPECT_NEAR(t.cycle_time_s, 2.0, 1e-12);
}

// Values the option checks let through but whose warp double precision cannot hold (a cycle
// that overflows, stretches too short to add to the time): exit 2 naming the option, not a
// table with inf, nan or repeated knot times (both were written before).
TEST(TimingCli, ExtremeLimitsAndRatesAreErrorsNotBrokenTables) {
  struct Case {
    std::string args, option;
  };
  const std::vector<Case> cases = {
      {"--threshold-deg 20 --max-speed-deg-s 1e-307 --cycles-per-s 1", "--cycles-per-s"},
      {"--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 1e300", "--cycles-per-s"},
      {"--threshold-deg 20 --blur-px 1e300 --focal-px 1e-300 --exposure-s 1e-300 "
       "--cycles-per-s 1",
       "--blur-px"},
      {"--threshold-deg 20 --blur-px 1e-300 --focal-px 1e300 --exposure-s 1e300 "
       "--cycles-per-s 1",
       "--blur-px"},
      {"--threshold-deg 20 --max-speed-deg-s 0 --cycles-per-s 1", "--max-speed-deg-s"},
      {"--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s inf", "--cycles-per-s"},
      {"--threshold-deg 20 --max-speed-deg-s 10 --average-cycles-per-s nan",
       "--average-cycles-per-s"},
      {"--threshold-deg 20 --blur-px 2 --exposure-s inf --cycles-per-s 1", "--exposure-s"},
      {"--threshold-deg 20 --blur-px 2 --focal-px nan --cycles-per-s 1", "--focal-px"},
      {"--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 1 --fps -30", "--fps"},
  };
  for (const Case& c : cases) {
    const auto out = (test_support::scratch() / "extreme.timing.json").string();
    std::filesystem::remove(out);
    const auto r =
        test_support::run("timing --gait " + asset("sidewind") + " " + c.args + " --out " + out);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("gaittrust: " + c.option + ": expected ", 0), 0u) << c.args << "\n"
                                                                            << r.err;
    // What was expected in words a user reads, not the range of a double.
    EXPECT_EQ(r.err.find("e-308"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}

class TimingBadArguments : public ::testing::TestWithParam<std::string> {};

TEST_P(TimingBadArguments, ExitTwoWithOneLine) {
  std::string args = "timing --gait " + asset("sidewind") + " " + GetParam();
  const auto r = test_support::run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("gaittrust: ", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TimingBadArguments,
    ::testing::Values(
        "--max-speed-deg-s 10 --cycles-per-s 1",                    // no trust
        "--threshold-deg 20 --cycles-per-s 1",                      // no limit
        "--threshold-deg 20 --max-speed-deg-s 10",                  // no rate
        "--threshold-deg 5 --max-speed-deg-s 10 --cycles-per-s 1",  // nothing trusted
        "--threshold-deg 20 --max-speed-deg-s 0 --cycles-per-s 1",  // non-positive limit
        "--threshold-deg 20 --max-speed-deg-s -4 --cycles-per-s 1",
        "--threshold-deg 20 --blur-px 0 --cycles-per-s 1",
        "--threshold-deg 20 --blur-px 2 --exposure-s 0 --cycles-per-s 1",
        "--threshold-deg 20 --blur-px 2 --focal-px -1 --cycles-per-s 1",
        "--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 0",  // non-positive rate
        "--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s nan",
        "--threshold-deg 20 --max-speed-deg-s 10 --average-cycles-per-s -1",
        "--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 1 --fps 0",
        "--threshold-deg 20 --blur-px 1 --average-cycles-per-s 1",  // unreachable
        "--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 1 --average-cycles-per-s 1",
        "--threshold-deg 20 --window 0.01 --max-speed-deg-s 10 --cycles-per-s 1",
        "--threshold-deg 20 --max-speed-deg-s 10 --blur-px 1 --cycles-per-s 1",
        "--trust /nonexistent.trust.json --max-speed-deg-s 10 --cycles-per-s 1",
        "--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 1 --format xml",
        "--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 1 --samples 2",
        "--threshold-deg 20 --max-speed-deg-s 10 --cycles-per-s 1 --out /nonexistent_dir/t.json"));
