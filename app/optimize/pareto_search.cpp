#include "optimize/pareto_search.hpp"

#include <algorithm>
#include <gaittrust/error.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <map>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>
#include <utility>

namespace gaittrust::optimize {

VaryRange parse_vary_range(const std::string& text, const std::string& source) {
  const std::string expected = "expected KEY=LO:HI, got '" + text + "'";
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    throw InputError(source, "", expected);
  }
  VaryRange r;
  r.key = text.substr(0, eq);
  const ParameterDef& def = gait_parameter(r.key, source);
  if (def.is_integer) {
    throw InputError(source, "", "expected a real-valued key, got the whole number " + r.key);
  }
  const std::string rest = text.substr(eq + 1);
  const auto colon = rest.find(':');
  if (colon == std::string::npos || rest.find(':', colon + 1) != std::string::npos ||
      !parse_finite_number(rest.substr(0, colon), r.lo) ||
      !parse_finite_number(rest.substr(colon + 1), r.hi)) {
    throw InputError(source, "", expected);
  }
  if (!(r.lo < r.hi)) {
    throw InputError(source, "", "expected LO < HI (a range to search), got '" + rest + "'");
  }
  check_parameter_value(def, r.lo, source);
  check_parameter_value(def, r.hi, source);
  return r;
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
}

namespace {

// Infeasible gaits rank behind every feasible one on every objective (the shares' minimised
// values are in [-1, 0], a blur above 1e9 px is no image); the more violated, the further behind.
constexpr double kPenalty = 1e9;

bool uses_blur(const SearchSpec& spec) {
  bool any = std::find(spec.objectives.begin(), spec.objectives.end(), Objective::blur) !=
             spec.objectives.end();
  for (const auto& c : spec.constraints) {
    any = any || c.objective == Objective::blur;
  }
  return any;
}

// pagmo's user-defined problem: copied by pagmo, so the evaluation log is shared.
struct GaitProblem {
  const SearchSpec* spec = nullptr;
  std::shared_ptr<std::vector<Evaluation>> log;
  std::shared_ptr<TrustEvaluator> evaluator;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    Evaluation e;
    e.values = x;
    const Gait g = gait_of(*spec, x);
    try {
      validate(g, "optimize");
      e.valid = true;
    } catch (const InputError&) {
      e.valid = false;  // a mix of keys the gait rules refuse (each alone is in range)
    }
    if (e.valid) {
      e.score = evaluator->evaluate(g);
      for (const auto& c : spec->constraints) {
        e.violation += c.violation(e.score.value(c.objective));
      }
    }
    pagmo::vector_double f;
    for (Objective id : spec->objectives) {
      f.push_back(e.feasible() ? minimised(id, e.score.value(id))
                               : kPenalty + (e.valid ? e.violation : kPenalty));
    }
    log->push_back(std::move(e));
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    pagmo::vector_double lo, hi;
    for (const auto& r : spec->vary) {
      lo.push_back(r.lo);
      hi.push_back(r.hi);
    }
    return {lo, hi};
  }
  pagmo::vector_double::size_type get_nobj() const { return spec->objectives.size(); }
};

// The minimised objective vector of one evaluation.
pagmo::vector_double minimised_vector(const SearchSpec& spec, const Evaluation& e) {
  pagmo::vector_double f;
  for (Objective id : spec.objectives) {
    f.push_back(minimised(id, e.score.value(id)));
  }
  return f;
}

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

}  // namespace

std::vector<Objective> measured_objectives(const SearchSpec& spec) {
  std::vector<Objective> out{Objective::trusted_share, Objective::max_window};
  if (uses_blur(spec)) {
    out.push_back(Objective::blur);
  }
  return out;
}

SearchResult run_search(const SearchSpec& spec) {
  check_search_spec(spec);
  auto log = std::make_shared<std::vector<Evaluation>>();
  GaitProblem udp{
      &spec, log,
      std::make_shared<TrustEvaluator>(spec.rule, spec.robot, uses_blur(spec), spec.camera)};
  pagmo::population pop(pagmo::problem(udp), static_cast<pagmo::population::size_type>(0),
                        spec.seed);
  std::vector<double> start;
  for (const auto& r : spec.vary) {
    start.push_back(gait_parameter(r.key, "--vary").get(spec.base));
  }
  pop.push_back(start);
  // The rest of the first population at random in the ranges (pagmo's generator, seeded).
  while (pop.size() < static_cast<pagmo::population::size_type>(spec.population)) {
    pop.push_back(pop.random_decision_vector());
  }
  const auto generations = static_cast<unsigned>(spec.generations);
  if (generations > 0) {
    if (spec.objectives.size() > 1) {
      pagmo::algorithm(pagmo::nsga2(generations, 0.95, 10.0, 0.01, 50.0, spec.seed)).evolve(pop);
    } else {
      pagmo::sga algo(generations, 0.9, 1.0, 0.02, 1.0, 2u, "exponential", "polynomial",
                      "tournament", spec.seed);
      pagmo::algorithm(algo).evolve(pop);
    }
  }
  SearchResult result;
  result.all = std::move(*log);
  result.pareto = pareto_indices(spec, result.all);
  return result;
}

}  // namespace gaittrust::optimize
