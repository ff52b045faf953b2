#pragma once
// The multi-objective search over gait keys: pagmo2's NSGA-II (one objective: its simple genetic
// algorithm) on ranges of registry keys, the starting gait in the first population, constraints
// by penalty, and the non-dominated set of every evaluation. Every evaluation goes through one
// hook, a batch evaluator: the first population in one batch, then NSGA-II's batch fitness
// evaluation of each generation's offspring; by default the local one (local_batch.hpp: threads
// when physics runs), or one of the caller's (the Python call's Dask client).
#include <atomic>
#include <cstddef>
#include <functional>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <string>
#include <vector>

#include "optimize/motion_objectives.hpp"
#include "optimize/trust_objectives.hpp"

namespace gaittrust::optimize {

struct VaryRange {
  std::string key;  // a gait parameter's key path (gait_parameters())
  double lo = 0.0;
  double hi = 0.0;
  bool is_integer = false;  // a whole-number key (robot.joints): searched as an integer
};
// "KEY=LO:HI" with LO < HI, both in the key's valid range (whole numbers for an integer key);
// else InputError naming `source` (the option).
VaryRange parse_vary_range(const std::string& text, const std::string& source);
// The same checks on a key and a range given apart (the Python call's vary={KEY: (LO, HI)}).
VaryRange make_vary_range(const std::string& key, double lo, double hi, const std::string& source);

struct Evaluation;

struct SearchSpec {
  Gait base;
  std::vector<VaryRange> vary;
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;
  TrustRule rule;
  BlurCamera camera;                        // for the blur objective or constraint
  std::shared_ptr<const RobotChain> robot;  // null: the built-in chain
  MotionSpec motion;                        // the physics objectives' run and joint speed
  int population = 40;                      // NSGA-II: a multiple of 4, at least 8
  int generations = 50;
  unsigned seed = 1;
  // Gaits evaluated at once when physics runs (a batch's results are kept in its order, so the
  // output does not depend on it); trust-only objectives run on one thread.
  int threads = 1;
  // Set (by Ctrl+C): the search stops at the next evaluation; the batch in hand is dropped.
  const std::atomic<bool>* stop = nullptr;
  // Called after each batch (each generation when batched, NSGA-II; each gait with one objective)
  // on the search's thread, with the evaluations done so far, in order, and the whole run's count.
  // A stopped batch is not reported.
  std::function<void(const std::vector<Evaluation>& done, std::size_t total)> progress;
};

struct Evaluation {
  std::vector<double> values;  // one per varied key
  bool valid = false;          // the gait passes validate() and its run was stable
  TrustScore score;
  MotionScore motion;
  double violation = 0.0;  // summed over the constraints
  bool feasible() const { return valid && violation == 0.0; }
  double value(Objective id) const;
  // Sets what value(id) returns (an evaluation rebuilt from a Dask worker's numbers).
  void set_value(Objective id, double v);
};

struct SearchResult {
  std::vector<Evaluation> all;      // in the order evaluated; the starting gait among the first
  std::vector<std::size_t> pareto;  // indices into all: feasible, non-dominated, one per
                                    // objective vector, best first
  bool interrupted = false;         // stopped early: `all` holds the batches done
};

// Evaluates a batch of rows (each the varied keys' values, in spec.vary's order) elsewhere, e.g.
// on a Dask cluster from Python: it must return what evaluate_batch(spec, rows) returns
// (local_batch.hpp), one evaluation per row, in order.
using BatchEvaluator =
    std::function<std::vector<Evaluation>(const std::vector<std::vector<double>>& rows)>;

// InputError naming the option for keys given twice, a range without the starting gait's value,
// a bad population or generation count.
void check_search_spec(const SearchSpec& spec);
// Without `batch`, the local batch evaluator (spec.threads with physics). With one, each
// population is evaluated by it in one call; the same seed gives the same result as without. One
// objective (pagmo's SGA evaluates one gait at a time) refuses a batch evaluator of the caller's.
SearchResult run_search(const SearchSpec& spec, const BatchEvaluator& batch = nullptr);
// The front of `all` (SearchResult::pareto's rule): feasible, non-dominated, one per objective
// vector (the first evaluated), best first.
std::vector<std::size_t> pareto_indices(const SearchSpec& spec, const std::vector<Evaluation>& all);
// The gait of one evaluation's values.
Gait gait_of(const SearchSpec& spec, const std::vector<double>& values);

// The objectives every evaluation measures (all.csv's columns): the shares, and each other one an
// objective or a constraint names.
std::vector<Objective> measured_objectives(const SearchSpec& spec);
// The number pagmo minimises for objective `id` (negated when maximised).
double minimised(Objective id, double value);

}  // namespace gaittrust::optimize
