#include "optimize/pareto_search.hpp"

#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <map>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>
#include <stdexcept>
#include <utility>

#include "optimize/local_batch.hpp"

namespace gaittrust::optimize {

VaryRange make_vary_range(const std::string& key, double lo, double hi, const std::string& source) {
  const ParameterDef& def = gait_parameter(key, source);
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw InputError(source, "", "expected finite LO and HI");
  }
  if (!(lo < hi)) {
    throw InputError(source, "",
                     "expected LO < HI (a range to search), got '" + io::format_number(lo) + ":" +
                         io::format_number(hi) + "'");
  }
  check_parameter_value(def, lo, source);  // a whole number for an integer key
  check_parameter_value(def, hi, source);
  return VaryRange{key, lo, hi, def.is_integer};
}

VaryRange parse_vary_range(const std::string& text, const std::string& source) {
  const std::string expected = "expected KEY=LO:HI, got '" + text + "'";
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    throw InputError(source, "", expected);
  }
  const std::string key = text.substr(0, eq);
  gait_parameter(key, source);
  const std::string rest = text.substr(eq + 1);
  const auto colon = rest.find(':');
  double lo = 0.0, hi = 0.0;
  if (colon == std::string::npos || rest.find(':', colon + 1) != std::string::npos ||
      !parse_finite_number(rest.substr(0, colon), lo) ||
      !parse_finite_number(rest.substr(colon + 1), hi)) {
    throw InputError(source, "", expected);
  }
  if (!(lo < hi)) {
    throw InputError(source, "", "expected LO < HI (a range to search), got '" + rest + "'");
  }
  return make_vary_range(key, lo, hi, source);
}

double minimised(Objective id, double value) {
  return objective_def(id).maximise ? -value : value;
}

Gait gait_of(const SearchSpec& spec, const std::vector<double>& values) {
  Gait g = spec.base;
  for (std::size_t k = 0; k < spec.vary.size(); ++k) {
    gait_parameter(spec.vary[k].key, "--vary").set(g, values[k]);
  }
  return g;
}

namespace {

// feasible-rate without a joint speed limit (none given, the robot has none) has no highest rate:
// refused before the search, not found infeasible gait by gait.
void check_feasible_rate_limit(const SearchSpec& spec) {
  bool uses = std::find(spec.objectives.begin(), spec.objectives.end(), Objective::feasible_rate) !=
              spec.objectives.end();
  for (const auto& c : spec.constraints) {
    uses = uses || c.objective == Objective::feasible_rate;
  }
  const bool robot_limit = (spec.robot && std::isfinite(spec.robot->max_joint_speed_rad_s())) ||
                           spec.base.robot.max_joint_speed_rad_s > 0.0;
  if (uses && std::isinf(spec.motion.servo.max_joint_speed_rad_s) && !robot_limit) {
    throw InputError("--max-joint-speed", "",
                     "expected a joint speed limit for feasible-rate: the robot has none "
                     "(robot.max_joint_speed_rad_s, URDF joint velocity limits)");
  }
}

}  // namespace

void check_search_spec(const SearchSpec& spec) {
  if (spec.vary.empty()) {
    throw InputError("--vary", "", "expected at least one KEY=LO:HI");
  }
  std::map<std::string_view, std::string> fields;
  for (const auto& r : spec.vary) {
    const ParameterDef& d = gait_parameter(r.key, "--vary");
    const std::string_view field = d.same_field_as.empty() ? d.key : d.same_field_as;
    if (!fields.emplace(field, r.key).second) {
      throw InputError("--vary " + r.key, "",
                       "expected each value once, got " + fields[field] + " and " + r.key);
    }
    const double start = d.get(spec.base);
    if (start < r.lo || start > r.hi) {
      throw InputError("--vary " + r.key, "",
                       "expected a range holding the starting gait's value " +
                           io::format_number(start) + " (it is in the first population)");
    }
  }
  if (spec.objectives.empty()) {
    throw InputError("--objectives", "", "expected at least one objective");
  }
  if (spec.population < 8 || spec.population > 10000 || spec.population % 4 != 0) {
    throw InputError("--population", "",
                     "expected a multiple of 4 from 8 to 10000 (NSGA-II's rule), got " +
                         std::to_string(spec.population));
  }
  if (spec.generations < 0 || spec.generations > 100000) {
    throw InputError("--generations", "",
                     "expected 0 to 100000, got " + std::to_string(spec.generations));
  }
  check_feasible_rate_limit(spec);
}

double Evaluation::value(Objective id) const {
  const double trust = score.value(id);
  return std::isnan(trust) ? motion.value(id) : trust;
}

void Evaluation::set_value(Objective id, double v) {
  switch (id) {
    case Objective::trusted_share:
      score.trusted_share = v;
      return;
    case Objective::max_window:
      score.max_window = v;
      return;
    case Objective::blur:
      score.blur_px = v;
      return;
    case Objective::speed:
      motion.distance_m_per_cycle = v;
      return;
    case Objective::cost_of_transport:
      motion.cost_of_transport = v;
      return;
    case Objective::trusted_frames_per_m:
      motion.trusted_frames_per_m = v;
      return;
    case Objective::joint_speed:
      motion.joint_speed_rad_s = v;
      return;
    case Objective::feasible_rate:
      motion.feasible_rate_cycles_per_s = v;
      return;
  }
}

namespace {

// Infeasible gaits rank behind every feasible one on every objective (the shares' minimised
// values are in [-1, 0], a blur above 1e9 px is no image, nor a speed, a cost of transport or
// frames per metre above 1e9); the more violated, the further behind. A feasible value beyond it
// (the cost of transport of a gait that did not move: infinity) is held just below it, and an
// unbounded feasible rate (no joint moves) just above minus it, since NSGA-II's crowding distance
// cannot take infinities.
constexpr double kPenalty = 1e9;

bool spec_uses(const SearchSpec& spec, Objective id) {
  bool any = std::find(spec.objectives.begin(), spec.objectives.end(), id) != spec.objectives.end();
  for (const auto& c : spec.constraints) {
    any = any || c.objective == id;
  }
  return any;
}

// Set when the search is to stop: thrown out of pagmo's evolve, caught by run_search.
struct SearchStopped {};

// What the search shares with pagmo's copies of the problem: the batch evaluator every
// evaluation goes through and the log of every evaluation.
struct SearchState {
  const SearchSpec* spec = nullptr;
  // pagmo's decision vector is the real keys, then the integer ones (its mixed-integer rule):
  // entry k is the value of spec->vary[order[k]].
  std::vector<std::size_t> order;
  BatchEvaluator batch;
  std::vector<Evaluation> log;
  std::size_t total = 0;
};

pagmo::vector_double fitness_of(const SearchSpec& spec, const Evaluation& e) {
  pagmo::vector_double f;
  for (Objective id : spec.objectives) {
    f.push_back(e.feasible()
                    ? std::clamp(minimised(id, e.value(id)), -0.5 * kPenalty, 0.5 * kPenalty)
                    : kPenalty + (e.valid ? e.violation : kPenalty));
  }
  return f;
}

// The one way gaits are evaluated: pagmo's decision vectors as rows in spec.vary's order, through
// the state's batch evaluator (the local one on threads, or the Python call's client), then
// logged and reported; returns the fitness vectors in the batch's order. A batch cut short by
// the stop flag is dropped.
std::vector<pagmo::vector_double> run_batch(SearchState& state,
                                            const std::vector<pagmo::vector_double>& xs) {
  std::vector<std::vector<double>> rows;
  for (const auto& x : xs) {
    std::vector<double>& row = rows.emplace_back(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      row[state.order[k]] = x[k];
    }
  }
  std::vector<Evaluation> batch = state.batch(rows);
  const std::atomic<bool>* stop = state.spec->stop;
  if (stop && *stop) {
    throw SearchStopped{};
  }
  if (batch.size() != rows.size()) {
    throw std::runtime_error("optimize: the batch evaluator returned " +
                             std::to_string(batch.size()) + " evaluations for " +
                             std::to_string(rows.size()) + " gaits");
  }
  std::vector<pagmo::vector_double> f;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    batch[i].values = std::move(rows[i]);
    f.push_back(fitness_of(*state.spec, batch[i]));
    state.log.push_back(std::move(batch[i]));
  }
  if (state.spec->progress) {
    state.spec->progress(state.log, state.total);
  }
  return f;
}

// pagmo's user-defined problem: copied by pagmo, so the state is shared.
struct GaitProblem {
  std::shared_ptr<SearchState> state;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return run_batch(*state, {x}).front();
  }
  // NSGA-II's generation at once: the decision vectors one after another, the fitnesses likewise.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const std::size_t dim = state->spec->vary.size();
    std::vector<pagmo::vector_double> xs;
    for (std::size_t at = 0; at + dim <= dvs.size(); at += dim) {
      xs.emplace_back(dvs.begin() + static_cast<std::ptrdiff_t>(at),
                      dvs.begin() + static_cast<std::ptrdiff_t>(at + dim));
    }
    pagmo::vector_double out;
    for (const auto& f : run_batch(*state, xs)) {
      out.insert(out.end(), f.begin(), f.end());
    }
    return out;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    pagmo::vector_double lo, hi;
    for (std::size_t k : state->order) {
      lo.push_back(state->spec->vary[k].lo);
      hi.push_back(state->spec->vary[k].hi);
    }
    return {lo, hi};
  }
  pagmo::vector_double::size_type get_nix() const {
    return static_cast<pagmo::vector_double::size_type>(
        std::count_if(state->spec->vary.begin(), state->spec->vary.end(),
                      [](const VaryRange& r) { return r.is_integer; }));
  }
  pagmo::vector_double::size_type get_nobj() const { return state->spec->objectives.size(); }
};

// The minimised objective vector of one evaluation.
pagmo::vector_double minimised_vector(const SearchSpec& spec, const Evaluation& e) {
  pagmo::vector_double f;
  for (Objective id : spec.objectives) {
    f.push_back(minimised(id, e.value(id)));
  }
  return f;
}

}  // namespace

// Feasible and not dominated by any other feasible evaluation; of gaits with the same objective
// values (the shares move in steps of 1/samples, so many gaits tie) the first evaluated. Sorted
// by the objectives, best first.
std::vector<std::size_t> pareto_indices(const SearchSpec& spec,
                                        const std::vector<Evaluation>& all) {
  std::vector<std::size_t> candidates;
  std::vector<pagmo::vector_double> f;
  std::map<pagmo::vector_double, std::size_t> first;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].feasible() && first.emplace(minimised_vector(spec, all[i]), i).second) {
      candidates.push_back(i);
      f.push_back(minimised_vector(spec, all[i]));
    }
  }
  std::vector<std::size_t> front;
  for (std::size_t a = 0; a < candidates.size(); ++a) {
    bool dominated = false;
    for (std::size_t b = 0; b < candidates.size() && !dominated; ++b) {
      dominated = pagmo::pareto_dominance(f[b], f[a]);
    }
    if (!dominated) {
      front.push_back(candidates[a]);
    }
  }
  std::sort(front.begin(), front.end(), [&](std::size_t x, std::size_t y) {
    return minimised_vector(spec, all[x]) < minimised_vector(spec, all[y]);
  });
  return front;
}

std::vector<Objective> measured_objectives(const SearchSpec& spec) {
  std::vector<Objective> out{Objective::trusted_share, Objective::max_window};
  for (const auto& d : objective_defs()) {
    if (d.id != Objective::trusted_share && d.id != Objective::max_window &&
        spec_uses(spec, d.id)) {
      out.push_back(d.id);
    }
  }
  return out;
}

namespace {

void evolve(const SearchSpec& spec, pagmo::population& pop) {
  const auto generations = static_cast<unsigned>(spec.generations);
  if (generations == 0) {
    return;
  }
  if (spec.objectives.size() > 1) {
    pagmo::nsga2 algo(generations, 0.95, 10.0, 0.01, 50.0, spec.seed);
    algo.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
    pagmo::algorithm(algo).evolve(pop);
  } else {
    pagmo::sga algo(generations, 0.9, 1.0, 0.02, 1.0, 2u, "exponential", "polynomial", "tournament",
                    spec.seed);
    pagmo::algorithm(algo).evolve(pop);
  }
}

}  // namespace

namespace {

// The starting gait, then random vectors in the ranges (pagmo's generator, seeded), drawn as a
// population filled one by one draws them (each member takes an id from the generator too), so
// the first population is the same whether evaluated one by one or as a batch.
std::vector<pagmo::vector_double> first_population(const SearchSpec& spec,
                                                   const std::vector<std::size_t>& order,
                                                   const pagmo::problem& problem) {
  pagmo::population scratch(problem, static_cast<pagmo::population::size_type>(0), spec.seed);
  const pagmo::vector_double unevaluated(spec.objectives.size(), 0.0);
  std::vector<pagmo::vector_double> first(1);
  for (std::size_t k : order) {
    first.back().push_back(gait_parameter(spec.vary[k].key, "--vary").get(spec.base));
  }
  scratch.push_back(first.back(), unevaluated);
  while (first.size() < static_cast<std::size_t>(spec.population)) {
    first.push_back(scratch.random_decision_vector());
    scratch.push_back(first.back(), unevaluated);
  }
  return first;
}

}  // namespace

SearchResult run_search(const SearchSpec& spec, const BatchEvaluator& batch) {
  check_search_spec(spec);
  if (batch && spec.objectives.size() < 2) {
    throw InputError("objectives", "",
                     "expected two or more objectives for batches (pagmo's SGA, for one "
                     "objective, evaluates one gait at a time)");
  }
  auto state = std::make_shared<SearchState>();
  state->spec = &spec;
  state->batch = batch ? batch : local_batch_evaluator(spec);
  for (int integer = 0; integer < 2; ++integer) {
    for (std::size_t k = 0; k < spec.vary.size(); ++k) {
      if (spec.vary[k].is_integer == (integer == 1)) {
        state->order.push_back(k);
      }
    }
  }
  state->total =
      static_cast<std::size_t>(spec.population) * (static_cast<std::size_t>(spec.generations) + 1);
  const pagmo::problem problem(GaitProblem{state});
  pagmo::population pop(problem, static_cast<pagmo::population::size_type>(0), spec.seed);
  const std::vector<pagmo::vector_double> first = first_population(spec, state->order, problem);
  SearchResult result;
  try {
    const std::vector<pagmo::vector_double> f = run_batch(*state, first);
    for (std::size_t i = 0; i < first.size(); ++i) {
      if (i > 0) {
        pop.random_decision_vector();  // first[i] again: the generator's state as the scratch's
      }
      pop.push_back(first[i], f[i]);
    }
    evolve(spec, pop);
  } catch (const SearchStopped&) {
    result.interrupted = true;
  }
  result.all = std::move(state->log);
  result.pareto = pareto_indices(spec, result.all);
  return result;
}

}  // namespace gaittrust::optimize
