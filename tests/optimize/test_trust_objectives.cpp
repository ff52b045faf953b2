// The trust objectives on tables whose answers are known by hand, and the option parsers' errors.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>

#include "optimize/pareto_search.hpp"
#include "optimize/trust_objectives.hpp"

namespace {

using namespace gaittrust;
using namespace gaittrust::optimize;

TEST(TrustObjectives, ShareIsTheSumAndWindowTheWidestWithTheWrap) {
  TrustTable t;
  // [0.875, 0.125) wraps through phase 1: width 0.25; [0.25, 0.375): 0.125.
  t.intervals = {{0.25, 0.375, 1.0}, {0.875, 0.125, 1.0}};
  const DeviationCurve no_curve;
  const TrustScore s = score_trust(no_curve, t, BlurCamera{});
  EXPECT_DOUBLE_EQ(s.trusted_share, 0.375);
  EXPECT_DOUBLE_EQ(s.max_window, 0.25);
  EXPECT_EQ(s.blur_px, 0.0);  // no angular speed: not measured
}

TEST(TrustObjectives, BlurIsTheFastestTrustedSampleOnly) {
  DeviationCurve c;
  c.samples = 4;
  c.temporal_freq_rad_s = 2.0 * 3.14159265358979323846;  // one cycle a second
  c.deviation_deg = {0, 0, 0, 0};
  // rad per cycle at 1 cycle/s: rad/s. The fastest sample (3) is untrusted.
  c.angular_speed_rad_cycle = {0.5, 1.0, 0.25, 9.0};
  TrustTable t;
  t.intervals = {{0.0, 0.75, 1.0}};
  const BlurCamera cam{0.01, 500.0};
  const TrustScore s = score_trust(c, t, cam);
  EXPECT_NEAR(s.blur_px, 1.0 * 0.01 * 500.0, 1e-12);
}

TEST(TrustObjectives, OptionParsersNameTheOption) {
  EXPECT_THROW(parse_objective_list("trusted-share,speedy", "--objectives"), InputError);
  EXPECT_THROW(parse_objective_list("blur,blur", "--objectives"), InputError);
  EXPECT_THROW(parse_constraint("trusted-share>0.2", "--constraint"), InputError);
  EXPECT_THROW(parse_constraint("trusted-share>=x", "--constraint"), InputError);
  const Constraint c = parse_constraint("max-window<=0.25", "--constraint");
  EXPECT_EQ(c.objective, Objective::max_window);
  EXPECT_FALSE(c.at_least);
  EXPECT_DOUBLE_EQ(c.violation(0.5), 0.25);
  EXPECT_EQ(c.violation(0.25), 0.0);
  EXPECT_THROW(check_constraints_satisfiable({parse_constraint("trusted-share>=0.5", "c"),
                                              parse_constraint("trusted-share<=0.25", "c")},
                                             "--constraint"),
               InputError);
  EXPECT_THROW(check_constraints_satisfiable({parse_constraint("max-window>=1.5", "c")}, "c"),
               InputError);
  EXPECT_THROW(parse_vary_range("lateral.amplitude_rad=0.5:0.5", "--vary"), InputError);
  EXPECT_THROW(parse_vary_range("lateral.amplitude_rad=0.5", "--vary"), InputError);
  EXPECT_TRUE(parse_vary_range("robot.joints=4:8", "--vary").is_integer);
  EXPECT_FALSE(parse_vary_range("lateral.amplitude_rad=0.2:0.8", "--vary").is_integer);
  EXPECT_THROW(parse_vary_range("robot.joints=4.5:8", "--vary"), InputError);  // not whole
  EXPECT_THROW(parse_vary_range("lateral.amplitud_rad=0:1", "--vary"), InputError);
  try {
    parse_vary_range("lateral.amplitude_rad=0.9:0.1", "--vary lateral.amplitude_rad=0.9:0.1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--vary lateral.amplitude_rad=0.9:0.1");
  }
}

// The search itself, in memory: the starting gait is the first evaluation, the front holds no
// dominated row, and nothing the search saw dominates a front row.
TEST(ParetoSearch, FrontIsNonDominatedAndHoldsTheStartOrBetter) {
  SearchSpec spec;
  spec.base = *find_preset("sidewind");
  spec.vary = {parse_vary_range("lateral.amplitude_rad=0.2:1.2", "v"),
               parse_vary_range("temporal_freq_rad_s=1:7", "v")};
  spec.objectives = {Objective::trusted_share, Objective::blur};
  spec.rule.threshold_deg = 15.0;
  spec.population = 16;
  spec.generations = 10;
  const SearchResult r = run_search(spec);
  ASSERT_EQ(r.all.size(), 16u * 11u);
  EXPECT_EQ(r.all.front().values, (std::vector<double>{0.6, spec.base.temporal_freq_rad_s}));
  ASSERT_FALSE(r.pareto.empty());
  auto f = [&](std::size_t i) {
    std::vector<double> v;
    for (Objective id : spec.objectives) {
      v.push_back(minimised(id, r.all[i].score.value(id)));
    }
    return v;
  };
  auto dominates = [](const std::vector<double>& a, const std::vector<double>& b) {
    bool better = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k] > b[k]) {
        return false;
      }
      better = better || a[k] < b[k];
    }
    return better;
  };
  for (std::size_t p : r.pareto) {
    for (std::size_t i = 0; i < r.all.size(); ++i) {
      if (r.all[i].feasible()) {
        EXPECT_FALSE(dominates(f(i), f(p))) << "evaluation " << i << " dominates front row " << p;
      }
    }
  }
}

}  // namespace
