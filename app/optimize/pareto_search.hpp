#pragma once
// The multi-objective search over gait keys: pagmo2's NSGA-II (one objective: its simple genetic
// algorithm) on ranges of registry keys, the starting gait in the first population, constraints
// by penalty, and the non-dominated set of every evaluation.
#include <functional>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <string>
#include <vector>

#include "optimize/trust_objectives.hpp"

namespace gaittrust::optimize {

struct VaryRange {
  std::string key;  // a gait parameter's key path (gait_parameters())
  double lo = 0.0;
  double hi = 0.0;
};
// "KEY=LO:HI" with LO < HI, both in the key's valid range, a real-valued key; else InputError
// naming `source` (the option).
VaryRange parse_vary_range(const std::string& text, const std::string& source);
// The same checks on a key and a range given apart (the Python call's vary={KEY: (LO, HI)}).
VaryRange make_vary_range(const std::string& key, double lo, double hi, const std::string& source);

struct SearchSpec {
  Gait base;
  std::vector<VaryRange> vary;
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;
  TrustRule rule;
  BlurCamera camera;                        // for the blur objective or constraint
  std::shared_ptr<const RobotChain> robot;  // null: the built-in chain
  int population = 40;                      // NSGA-II: a multiple of 4, at least 8
  int generations = 50;
  unsigned seed = 1;
};

struct Evaluation {
  std::vector<double> values;  // one per varied key
  bool valid = false;          // the gait passes validate()
  TrustScore score;
  double violation = 0.0;  // summed over the constraints
  bool feasible() const { return valid && violation == 0.0; }
};

struct SearchResult {
  std::vector<Evaluation> all;      // in the order evaluated; the starting gait among the first
  std::vector<std::size_t> pareto;  // indices into all: feasible, non-dominated, one per
                                    // objective vector, best first
};

// Evaluates a batch of rows (each the varied keys' values) elsewhere, e.g. on a Dask cluster from
// Python: it must return what evaluate_batch(spec, rows) returns, one evaluation per row, in order.
using BatchEvaluator =
    std::function<std::vector<Evaluation>(const std::vector<std::vector<double>>& rows)>;
// What run_search measures for each row (the work a batch evaluator hands out).
std::vector<Evaluation> evaluate_batch(const SearchSpec& spec,
                                       const std::vector<std::vector<double>>& rows);

// InputError naming the option for keys given twice, a range without the starting gait's value,
// a bad population or generation count.
void check_search_spec(const SearchSpec& spec);
// With `batch`, each population (the first, then each generation's offspring) is evaluated by it
// in one call (NSGA-II's batch fitness evaluation); the same seed gives the same result as
// without. One objective (pagmo's SGA evaluates one gait at a time) refuses a batch evaluator.
SearchResult run_search(const SearchSpec& spec, const BatchEvaluator& batch = nullptr);
// The gait of one evaluation's values.
Gait gait_of(const SearchSpec& spec, const std::vector<double>& values);

// The objectives every evaluation measures (all.csv's columns): the shares, and the blur when an
// objective or a constraint names it.
std::vector<Objective> measured_objectives(const SearchSpec& spec);
// The number pagmo minimises for objective `id` (negated when maximised).
double minimised(Objective id, double value);

}  // namespace gaittrust::optimize
