// run_search with a batch evaluator (what the Python call's client= hands to Dask): the same
// evaluations in the same order and the same front as the search that scores one gait at a
// time, each population handed over in one call.
#include <gtest/gtest.h>

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/presets.hpp>
#include <stdexcept>
#include <vector>

#include "optimize/local_batch.hpp"
#include "optimize/pareto_search.hpp"

namespace {

using namespace gaittrust;
using namespace gaittrust::optimize;

SearchSpec batch_search_spec() {
  SearchSpec spec;
  spec.base = *find_preset("sidewind");
  spec.vary = {make_vary_range("lateral.amplitude_rad", 0.2, 1.2, "v"),
               make_vary_range("dorsal.amplitude_rad", 0.1, 0.9, "v")};
  spec.objectives = {Objective::trusted_share, Objective::blur};
  // A bound some gaits miss, so the penalties take part too.
  spec.constraints = {parse_constraint("trusted-share>=0.05", "c")};
  spec.rule.threshold_deg = 15.0;
  spec.population = 12;
  spec.generations = 6;
  spec.seed = 7;
  return spec;
}

TEST(BatchSearch, SameEvaluationsAndFrontAsOneGaitAtATime) {
  const SearchSpec spec = batch_search_spec();
  const SearchResult one = run_search(spec);
  std::vector<std::size_t> sizes;
  const BatchEvaluator batch = [&](const std::vector<std::vector<double>>& rows) {
    sizes.push_back(rows.size());
    return evaluate_batch(spec, rows);
  };
  const SearchResult batched = run_search(spec, batch);
  // The first population, then each generation's offspring: one call each.
  EXPECT_EQ(sizes, std::vector<std::size_t>(7, 12));
  ASSERT_EQ(batched.all.size(), one.all.size());
  std::size_t infeasible = 0;
  for (std::size_t i = 0; i < one.all.size(); ++i) {
    const Evaluation &a = one.all[i], &b = batched.all[i];
    EXPECT_EQ(a.values, b.values) << i;
    EXPECT_EQ(a.valid, b.valid) << i;
    EXPECT_EQ(a.violation, b.violation) << i;
    EXPECT_EQ(a.score.trusted_share, b.score.trusted_share) << i;
    EXPECT_EQ(a.score.blur_px, b.score.blur_px) << i;
    infeasible += a.feasible() ? 0 : 1;
  }
  EXPECT_GT(infeasible, 0u);
  EXPECT_EQ(batched.pareto, one.pareto);
  EXPECT_FALSE(one.pareto.empty());
}

TEST(BatchSearch, RefusesOneObjectiveAndAShortBatch) {
  SearchSpec spec = batch_search_spec();
  const BatchEvaluator ok = [&](const std::vector<std::vector<double>>& rows) {
    return evaluate_batch(spec, rows);
  };
  spec.objectives = {Objective::trusted_share};
  EXPECT_THROW(run_search(spec, ok), InputError);
  spec.objectives = {Objective::trusted_share, Objective::max_window};
  const BatchEvaluator short_batch = [&](const std::vector<std::vector<double>>& rows) {
    auto e = evaluate_batch(spec, rows);
    e.pop_back();
    return e;
  };
  EXPECT_THROW(run_search(spec, short_batch), std::runtime_error);
  EXPECT_THROW(evaluate_batch(spec, {{0.5}}), InputError);
}

// A worker's numbers come back by objective (the Python call's OptimizeTask): set_value is
// value's inverse for each objective, and sets nothing else's.
TEST(BatchSearch, EachObjectiveValueSetIsTheOneRead) {
  double v = 0.25;
  for (const auto& d : objective_defs()) {
    Evaluation e;
    e.set_value(d.id, v);
    EXPECT_EQ(e.value(d.id), v) << d.name;
    for (const auto& other : objective_defs()) {
      if (other.id != d.id) {
        EXPECT_EQ(e.value(other.id), Evaluation{}.value(other.id)) << d.name << " " << other.name;
      }
    }
    v += 1.5;
  }
}

TEST(BatchSearch, VaryRangeGivenApartIsCheckedAsTheOption) {
  const VaryRange r = make_vary_range("lateral.amplitude_rad", 0.25, 0.75, "vary");
  EXPECT_EQ(r.key, "lateral.amplitude_rad");
  EXPECT_EQ(r.lo, 0.25);
  EXPECT_EQ(r.hi, 0.75);
  EXPECT_FALSE(r.is_integer);
  // A whole-number key is searched as an integer (the command line's robot.joints=8:24).
  const VaryRange joints = make_vary_range("robot.joints", 4, 12, "vary");
  EXPECT_TRUE(joints.is_integer);
  EXPECT_EQ(joints.lo, 4.0);
  EXPECT_THROW(make_vary_range("robot.joints", 4.5, 12, "vary"), InputError);
  EXPECT_THROW(make_vary_range("lateral.amplitude_rad", 0.7, 0.7, "vary"), InputError);
  EXPECT_THROW(make_vary_range("lateral.amplitude_rad", 0.1, std::nan(""), "vary"), InputError);
  EXPECT_THROW(make_vary_range("lateral.amplitude_rad", -1e6, 0.5, "vary"), InputError);
  EXPECT_THROW(make_vary_range("no.such_key", 0.0, 1.0, "vary"), InputError);
}

}  // namespace
