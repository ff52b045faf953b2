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
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>
#include <stdexcept>
#include <utility>

namespace gaittrust::optimize {

namespace {

const ParameterDef& real_valued_key(const std::string& key, const std::string& source) {
  const ParameterDef& def = gait_parameter(key, source);
  if (def.is_integer) {
    throw InputError(source, "", "expected a real-valued key, got the whole number " + key);
  }
  return def;
}

}  // namespace

VaryRange make_vary_range(const std::string& key, double lo, double hi, const std::string& source) {
  const ParameterDef& def = real_valued_key(key, source);
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw InputError(source, "", "expected finite LO and HI");
  }
  if (!(lo < hi)) {
    throw InputError(source, "",
                     "expected LO < HI (a range to search), got '" + io::format_number(lo) + ":" +
                         io::format_number(hi) + "'");
  }
  check_parameter_value(def, lo, source);
  check_parameter_value(def, hi, source);
  return VaryRange{key, lo, hi};
}

VaryRange parse_vary_range(const std::string& text, const std::string& source) {
  const std::string expected = "expected KEY=LO:HI, got '" + text + "'";
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    throw InputError(source, "", expected);
  }
  const std::string key = text.substr(0, eq);
  real_valued_key(key, source);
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

Evaluation evaluate_row(const SearchSpec& spec, TrustEvaluator& evaluator,
                        const std::vector<double>& x) {
  Evaluation e;
  e.values = x;
  const Gait g = gait_of(spec, x);
  try {
    validate(g, "optimize");
    e.valid = true;
  } catch (const InputError&) {
    e.valid = false;  // a mix of keys the gait rules refuse (each alone is in range)
  }
  if (e.valid) {
    e.score = evaluator.evaluate(g);
    for (const auto& c : spec.constraints) {
      e.violation += c.violation(e.score.value(c.objective));
    }
  }
  return e;
}

// What pagmo minimises: the objectives, or a penalty behind every feasible gait.
pagmo::vector_double fitness_of(const SearchSpec& spec, const Evaluation& e) {
  pagmo::vector_double f;
  for (Objective id : spec.objectives) {
    f.push_back(e.feasible() ? minimised(id, e.score.value(id))
                             : kPenalty + (e.valid ? e.violation : kPenalty));
  }
  return f;
}

// pagmo's user-defined problem: copied by pagmo, so the evaluation log is shared.
struct GaitProblem {
  const SearchSpec* spec = nullptr;
  std::shared_ptr<std::vector<Evaluation>> log;
  std::shared_ptr<TrustEvaluator> evaluator;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    log->push_back(evaluate_row(*spec, *evaluator, x));
    return fitness_of(*spec, log->back());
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

// Rows through the batch evaluator, logged in order; their fitness vectors one after another.
pagmo::vector_double batch_fitness(const SearchSpec& spec, const BatchEvaluator& batch,
                                   std::vector<Evaluation>& log,
                                   const std::vector<std::vector<double>>& rows) {
  std::vector<Evaluation> evaluated = batch(rows);
  if (evaluated.size() != rows.size()) {
    throw std::runtime_error("optimize: the batch evaluator returned " +
                             std::to_string(evaluated.size()) + " evaluations for " +
                             std::to_string(rows.size()) + " gaits");
  }
  pagmo::vector_double f;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    evaluated[i].values = rows[i];
    const auto fi = fitness_of(spec, evaluated[i]);
    f.insert(f.end(), fi.begin(), fi.end());
    log.push_back(std::move(evaluated[i]));
  }
  return f;
}

// pagmo's user-defined batch fitness evaluator (NSGA-II hands it each generation's offspring).
struct GaitBatchBfe {
  const SearchSpec* spec = nullptr;
  const BatchEvaluator* batch = nullptr;
  std::shared_ptr<std::vector<Evaluation>> log;

  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    const std::size_t nx = p.get_nx();
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; i + nx <= dvs.size(); i += nx) {
      rows.emplace_back(dvs.begin() + static_cast<std::ptrdiff_t>(i),
                        dvs.begin() + static_cast<std::ptrdiff_t>(i + nx));
    }
    return batch_fitness(*spec, *batch, *log, rows);
  }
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

std::vector<Evaluation> evaluate_batch(const SearchSpec& spec,
                                       const std::vector<std::vector<double>>& rows) {
  TrustEvaluator evaluator(spec.rule, spec.robot, uses_blur(spec), spec.camera);
  std::vector<Evaluation> out;
  out.reserve(rows.size());
  for (const auto& x : rows) {
    if (x.size() != spec.vary.size()) {
      throw InputError("optimize", "batch",
                       "expected rows of " + std::to_string(spec.vary.size()) + " values, got " +
                           std::to_string(x.size()));
    }
    out.push_back(evaluate_row(spec, evaluator, x));
  }
  return out;
}

SearchResult run_search(const SearchSpec& spec, const BatchEvaluator& batch) {
  check_search_spec(spec);
  if (batch && spec.objectives.size() < 2) {
    throw InputError("objectives", "",
                     "expected two or more objectives for batches (pagmo's SGA, for one "
                     "objective, evaluates one gait at a time)");
  }
  auto log = std::make_shared<std::vector<Evaluation>>();
  GaitProblem udp{
      &spec, log,
      std::make_shared<TrustEvaluator>(spec.rule, spec.robot, uses_blur(spec), spec.camera)};
  pagmo::population pop(pagmo::problem(udp), static_cast<pagmo::population::size_type>(0),
                        spec.seed);
  // The starting gait, then the rest of the first population at random in the ranges (pagmo's
  // generator, seeded). A batch scores them after: push_back draws from the same generator, so a
  // placeholder fitness keeps the draws those of the run without a batch.
  std::vector<std::vector<double>> first(1);
  for (const auto& r : spec.vary) {
    first[0].push_back(gait_parameter(r.key, "--vary").get(spec.base));
  }
  const pagmo::vector_double placeholder(spec.objectives.size(), 0.0);
  const auto add = [&](const pagmo::vector_double& x) {
    if (batch) {
      pop.push_back(x, placeholder);
    } else {
      pop.push_back(x);
    }
  };
  add(first[0]);
  while (pop.size() < static_cast<pagmo::population::size_type>(spec.population)) {
    first.push_back(pop.random_decision_vector());
    add(first.back());
  }
  if (batch) {
    const pagmo::vector_double f = batch_fitness(spec, batch, *log, first);
    const std::size_t nf = spec.objectives.size();
    for (std::size_t i = 0; i < first.size(); ++i) {
      pop.set_xf(i, first[i],
                 pagmo::vector_double(f.begin() + static_cast<std::ptrdiff_t>(i * nf),
                                      f.begin() + static_cast<std::ptrdiff_t>((i + 1) * nf)));
    }
  }
  const auto generations = static_cast<unsigned>(spec.generations);
  if (generations > 0) {
    if (spec.objectives.size() > 1) {
      pagmo::nsga2 algo(generations, 0.95, 10.0, 0.01, 50.0, spec.seed);
      if (batch) {
        algo.set_bfe(pagmo::bfe(GaitBatchBfe{&spec, &batch, log}));
      }
      pagmo::algorithm(algo).evolve(pop);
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
