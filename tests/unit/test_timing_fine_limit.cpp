// The timing designer against an independent model sampled finer than (and differently from) the
// designer's curve: at every phase where G > 0 (also between two untrusted samples of the
// designer's curve: a window table's ends, a trust table's narrow intervals) the warped head
// speed stays within the limit, and the cycle is within 2 % of the least possible, found by a
// fine brute force. Every preset and random gaits, the three rule forms (a trust table, a
// threshold, a window), 24 to 2000 samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/trust/trust.hpp>
#include <numbers>
#include <random>

#include "../support/sanitized_build.hpp"
#include "../support/shared_helpers.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"

using namespace gaittrust;

namespace {

using test_support::kDegPerRad;
// The checks' own sampling: prime, so it shares no phase with the designer's but 0.
constexpr int kCheckSamples = 4999;
// The speed the check reads at a phase is the reference's rotation over the check step on either
// side of it; against the designer's fine model (at least 4096 sub-steps) that may differ by how
// much the speed changes over one step: the stated tolerance.
constexpr double kLimitTolerance = 0.01;

// A turn of more than 90 deg within one check step is the chassis frame flipping (its principal
// axes trading places), not motion: the limit is not read there (no finite rate can meet a
// speed that grows with the sampling), but the least cycle counts its angle / V.
constexpr double kFlipDegCycle = 90.0 * kCheckSamples;

struct Check {
  std::vector<double> speed_deg_cycle;  // over [m / N, (m + 1) / N]
};

Check check_model(const Gait& g) {
  const reference::Curve c = reference::curve(g, kCheckSamples);
  Check out;
  for (double w : c.speed_rad_cycle) out.speed_deg_cycle.push_back(w * kDegPerRad);
  return out;
}

// The worst speed / limit at a checked phase with G > 0: the larger check-step speed on either
// side times the larger warped rate on either side.
double worst_ratio(const TimingTable& t, const TrustTable& trust, const Check& ref, double limit) {
  const int n = kCheckSamples;
  double worst = 0.0;
  for (int m = 0; m < n; ++m) {
    const double phi = static_cast<double>(m) / n;
    if (!(trust.evaluate(phi) > 0.0)) continue;
    const double rate =
        std::max(t.rate_cycles_per_s(phi), t.rate_cycles_per_s(m == 0 ? 1.0 - 1e-12 : phi - 1e-12));
    double speed = 0.0;
    for (double w : {ref.speed_deg_cycle[m], ref.speed_deg_cycle[(m + n - 1) % n]})
      if (w < kFlipDegCycle) speed = std::max(speed, w);
    worst = std::max(worst, speed * rate / limit);
  }
  return worst;
}

// The least cycle any warp can have on the check's model: each check step where G > 0 (at its
// middle) at its own limit or the base rate, the rest at the base rate.
double least_cycle_s(const TrustTable& trust, const Check& ref, double limit, double base) {
  const int n = kCheckSamples;
  double t = 0.0;
  for (int m = 0; m < n; ++m) {
    double rate = base;
    if (trust.evaluate((m + 0.5) / n) > 0.0 && ref.speed_deg_cycle[m] > 0.0)
      rate = std::min(base, limit / ref.speed_deg_cycle[m]);
    t += 1.0 / n / rate;
  }
  return t;
}

// The fastest the head turns where G > 0 at the gait's own rate, per cycle (deg).
double peak_trusted(const TrustTable& trust, const Check& ref) {
  double peak = 0.0;
  for (int m = 0; m < kCheckSamples; ++m)
    if (trust.evaluate((m + 0.5) / kCheckSamples) > 0.0 && ref.speed_deg_cycle[m] < kFlipDegCycle)
      peak = std::max(peak, ref.speed_deg_cycle[m]);
  return peak;
}

enum class Form { table, threshold, window };

// The table of one rule form. `table`: one to four narrow intervals at random phases, most
// narrower than a sample step at small S, so they often fall between samples.
TrustTable table_of(Form form, const DeviationCurve& c, const std::string& gait,
                    std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  TrustRule rule;
  rule.samples = c.samples;
  if (form == Form::table) {
    std::vector<TrustInterval> ivs;
    const int count = 1 + static_cast<int>(unit(rng) * 4);
    for (int k = 0; k < count; ++k) {
      const double begin = unit(rng), width = 0.002 + 0.04 * unit(rng);
      ivs.push_back(TrustInterval{begin, wrap_phase(begin + width), 1.0});
    }
    TrustTable t;
    t.gait = gait;
    t.kind = TrustKind::step;
    t.intervals = unite_intervals(ivs);
    return t;
  }
  if (form == Form::threshold) {
    std::vector<double> d = c.deviation_deg;
    std::sort(d.begin(), d.end());
    rule.kind = TrustRuleKind::threshold;
    rule.threshold_deg = d[static_cast<std::size_t>((0.1 + 0.4 * unit(rng)) * (d.size() - 1))];
  } else {
    rule.kind = TrustRuleKind::window;
    rule.window = 0.005 + 0.08 * unit(rng);
  }
  return make_trust_table(c, rule, gait);
}

struct Outcome {
  double worst_ratio = 0.0, excess = 0.0;  // cycle / least - 1
};

Outcome run_case(const Gait& g, int samples, Form form, std::mt19937& rng) {
  std::uniform_real_distribution<double> squeeze(0.05, 0.9), rate(0.2, 3.0);
  const DeviationCurve c = compute_curve(g, samples);
  const TrustTable trust = table_of(form, c, g.name, rng);
  const Check ref = check_model(g);
  const double base = rate(rng);
  const double peak = peak_trusted(trust, ref);
  if (!(peak > 0.0)) return {};
  const double limit = peak * base * squeeze(rng);
  const TimingTable t = TimingDesigner(c, trust, limit).design(base, g.name, "head_camera");
  EXPECT_NO_THROW(validate(t, "test"));
  Outcome o;
  o.worst_ratio = worst_ratio(t, trust, ref, limit);
  o.excess = t.cycle_time_s / least_cycle_s(trust, ref, limit, base) - 1.0;
  return o;
}

const int kSampleCounts[] = {24, 37, 100, 333, 1000, 2000};

// The cycle against the least possible on the fine model: within 2 % from 37 samples up. At 24
// samples the designer also keeps the limit on the curve's own 24 step speeds (a reader of the
// curve sees them anywhere in a step), which cost more than the fine model needs: measured up to
// 4.2 % (a random gait with a threshold table); bound 5 %.
double excess_bound(int samples) {
  return samples < 37 ? 0.05 : 0.02;
}

}  // namespace

TEST(TimingFineLimit, PresetsMeetTheLimitEverywhereTrusted) {
  std::mt19937 rng(2027);
  for (const Gait& g : presets()) {
    for (const Form form : {Form::table, Form::threshold, Form::window}) {
      for (const int s : kSampleCounts) {
        if (test_support::kSanitized && s > 333) {
          continue;  // see sanitized_build.hpp: the Release suite runs 1000 and 2000 samples
        }
        const Outcome o = run_case(g, s, form, rng);
        EXPECT_LE(o.worst_ratio, 1.0 + kLimitTolerance)
            << g.name << " form " << int(form) << " S " << s;
        EXPECT_LE(o.excess, excess_bound(s)) << g.name << " form " << int(form) << " S " << s;
        EXPECT_GE(o.excess, -kLimitTolerance) << g.name << " form " << int(form) << " S " << s;
      }
    }
  }
}

TEST(TimingFineLimit, RandomGaitsMeetTheLimitEverywhereTrusted) {
  std::mt19937 rng(41);
  std::uniform_int_distribution<int> pick(0, std::size(kSampleCounts) - 1), form_of(0, 2);
  for (int n = 0; n < (test_support::kSanitized ? 10 : 30); ++n) {
    const Gait g = test_support::random_gait(rng);
    const int s = kSampleCounts[pick(rng)];
    const Form form = static_cast<Form>(form_of(rng));
    const Outcome o = run_case(g, s, form, rng);
    EXPECT_LE(o.worst_ratio, 1.0 + kLimitTolerance) << n << " form " << int(form) << " S " << s;
    EXPECT_LE(o.excess, excess_bound(s)) << n << " form " << int(form) << " S " << s;
    EXPECT_GE(o.excess, -kLimitTolerance) << n << " form " << int(form) << " S " << s;
  }
}

// A trust table whose only interval lies between two samples: the designer used to find nothing
// trusted (an error) or, beside a trusted sample, to leave it at the base rate.
TEST(TimingFineLimit, AnIntervalBetweenSamplesIsSlowed) {
  const Gait g = *find_preset("sidewind");
  const DeviationCurve c = compute_curve(g, 24);
  TrustTable trust;
  trust.gait = g.name;
  trust.intervals = {TrustInterval{0.30, 0.31, 1.0}};  // samples at 7/24 = 0.2917, 8/24 = 0.3333
  const Check ref = check_model(g);
  const double limit = 0.3 * peak_trusted(trust, ref);
  const TimingTable t = TimingDesigner(c, trust, limit).design(1.0, g.name, "head_camera");
  EXPECT_LE(worst_ratio(t, trust, ref, limit), 1.0 + kLimitTolerance);
  EXPECT_LE(t.cycle_time_s / least_cycle_s(trust, ref, limit, 1.0), 1.02);
  EXPECT_GT(t.cycle_time_s, 1.01);
}
