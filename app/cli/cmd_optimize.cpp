// `optimize --gait G --vary KEY=LO:HI [--vary ...] --objectives LIST [--constraint EXPR ...]
//  (--threshold-deg T | --window W | --smooth FULL ZERO) [--max-speed-deg-s V] [--samples S]
//  [--population N] [--generations K] [--seed S] --out DIR` (docs/optimise.md): the Pareto front
// of the trust objectives over ranges of gait keys, with pagmo2's NSGA-II.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "cli/rule_options.hpp"
#include "optimize/pareto_search.hpp"

namespace gaittrust::cli {

namespace {

struct OptimizeOptions {
  GaitArgument gait;
  std::vector<std::string> vary, constraints;
  std::string objectives, out;
  RuleOptions rule;
  optimize::BlurCamera camera;
  long long samples = kDefaultSamples, population = 40, generations = 50, seed = 1;
};

std::string header(const optimize::SearchSpec& spec) {
  std::string h;
  for (const auto& r : spec.vary) {
    h += r.key + ",";
  }
  return h;
}

std::string all_csv(const optimize::SearchSpec& spec, const optimize::SearchResult& result) {
  std::string out = header(spec);
  const auto measured = optimize::measured_objectives(spec);
  for (optimize::Objective id : measured) {
    out += std::string(optimize::objective_def(id).column) + ",";
  }
  out += "feasible\n";
  for (const auto& e : result.all) {
    for (double v : e.values) {
      out += io::format_number(v) + ",";
    }
    for (optimize::Objective id : measured) {
      out += (e.valid ? io::format_number(e.score.value(id)) : std::string("")) + ",";
    }
    out += e.feasible() ? "1\n" : "0\n";
  }
  return out;
}

std::string gait_file_name(std::size_t i) {
  std::string n = std::to_string(i);
  return "pareto_" + std::string(n.size() < 3 ? 3 - n.size() : 0, '0') + n + ".gait.json";
}

std::string pareto_csv(const optimize::SearchSpec& spec, const optimize::SearchResult& result) {
  std::string out = header(spec);
  for (optimize::Objective id : spec.objectives) {
    out += std::string(optimize::objective_def(id).column) + ",";
  }
  out += "gait_file\n";
  for (std::size_t i = 0; i < result.pareto.size(); ++i) {
    const auto& e = result.all[result.pareto[i]];
    for (double v : e.values) {
      out += io::format_number(v) + ",";
    }
    for (optimize::Objective id : spec.objectives) {
      out += io::format_number(e.score.value(id)) + ",";
    }
    out += gait_file_name(i) + "\n";
  }
  return out;
}

std::string summary_json(const optimize::SearchSpec& spec, const optimize::SearchResult& result) {
  nlohmann::ordered_json j;
  j["format"] = "gaittrust.optimize/1";
  j["gait"] = spec.base.name;
  for (const auto& r : spec.vary) {
    j["vary"].push_back({{"key", r.key}, {"lo", r.lo}, {"hi", r.hi}});
  }
  for (optimize::Objective id : spec.objectives) {
    const auto& d = optimize::objective_def(id);
    j["objectives"].push_back({{"name", d.name}, {"maximise", d.maximise}});
  }
  j["constraints"] = nlohmann::json::array();
  for (const auto& c : spec.constraints) {
    j["constraints"].push_back({{"objective", optimize::objective_def(c.objective).name},
                                {"op", c.at_least ? ">=" : "<="},
                                {"bound", c.bound}});
  }
  j["population"] = spec.population;
  j["generations"] = spec.generations;
  j["seed"] = spec.seed;
  j["evaluations"] = result.all.size();
  j["pareto_size"] = result.pareto.size();
  const auto& start = result.all.front();
  nlohmann::ordered_json s;
  for (optimize::Objective id : optimize::measured_objectives(spec)) {
    s[std::string(optimize::objective_def(id).column)] = start.score.value(id);
  }
  s["feasible"] = start.feasible();
  j["start"] = s;
  return j.dump(2) + "\n";
}

optimize::SearchSpec spec_of(const OptimizeOptions& o) {
  check_int_option("--samples", o.samples, kMinSamples, kMaxSamples);
  check_int_option("--seed", o.seed, 0, 4294967295LL);
  check_int_option("--population", o.population, 8, 10000);
  check_int_option("--generations", o.generations, 0, 100000);
  optimize::SearchSpec spec;
  spec.rule = rule_from_options(o.rule, static_cast<int>(o.samples), "optimize");
  for (const auto& v : o.vary) {
    spec.vary.push_back(optimize::parse_vary_range(v, "--vary " + v));
  }
  spec.objectives = optimize::parse_objective_list(o.objectives, "--objectives");
  for (const auto& c : o.constraints) {
    spec.constraints.push_back(optimize::parse_constraint(c, "--constraint " + c));
  }
  optimize::check_constraints_satisfiable(spec.constraints, "--constraint");
  check_number_option("--exposure-s", o.camera.exposure_s, 1e-6, 10.0);
  check_number_option("--focal-px", o.camera.focal_px, 1e-3, 1e6);
  spec.camera = o.camera;
  spec.population = static_cast<int>(o.population);
  spec.generations = static_cast<int>(o.generations);
  spec.seed = static_cast<unsigned>(o.seed);
  spec.base = o.gait.load();
  spec.robot = o.gait.robot(spec.base);
  optimize::check_search_spec(spec);
  return spec;
}

void run_optimize(const OptimizeOptions& o) {
  check_out_folder(o.out, {"pareto.csv", "all.csv", "summary.json"});
  const optimize::SearchSpec spec = spec_of(o);
  const auto begin = std::chrono::steady_clock::now();
  const optimize::SearchResult result = optimize::run_search(spec);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::filesystem::create_directory(o.out);
  const std::filesystem::path dir(o.out);
  io::OutputBatch batch;
  batch.add((dir / "pareto.csv").string(), pareto_csv(spec, result));
  batch.add((dir / "all.csv").string(), all_csv(spec, result));
  batch.add((dir / "summary.json").string(), summary_json(spec, result));
  for (std::size_t i = 0; i < result.pareto.size(); ++i) {
    const Gait g = optimize::gait_of(spec, result.all[result.pareto[i]].values);
    batch.add((dir / gait_file_name(i)).string(), io::format_gait(g));
  }
  batch.commit();
  std::cerr << "optimize: " << result.all.size() << " evaluations in "
            << io::format_number(std::round(seconds * 1000.0) / 1000.0) << " s, "
            << result.pareto.size() << " gaits on the front\n";
  if (result.pareto.empty()) {
    std::cerr << "gaittrust: warning: no gait met the constraints; pareto.csv has no rows\n";
  }
}

}  // namespace

void add_gait_optimize_command(CLI::App& app) {
  auto o = std::make_shared<OptimizeOptions>();
  auto* cmd = app.add_subcommand(
      "optimize", "The Pareto front of trust objectives over ranges of gait keys (NSGA-II)");
  add_gait_argument(cmd, o->gait, "Starting gait file (*.gait.json), in the first population");
  cmd->add_option("--vary", o->vary, "KEY=LO:HI, a real-valued gait-file key path; repeatable")
      ->required();
  cmd->add_option("--objectives", o->objectives,
                  "Comma-separated: " + optimize::objective_name_list() +
                      " (trusted-share: sum of trusted interval widths, maximised; max-window: "
                      "the longest trusted interval, maximised; blur: the worst blur at a "
                      "trusted phase in px, minimised)")
      ->required();
  cmd->add_option("--constraint", o->constraints,
                  "NAME>=V or NAME<=V on an objective (e.g. trusted-share>=0.2); repeatable");
  add_rule_options(cmd, o->rule);
  cmd->add_option("--exposure-s", o->camera.exposure_s, "blur: exposure time (s, default 1/60)");
  cmd->add_option("--focal-px", o->camera.focal_px, "blur: focal length (px, default 609)");
  cmd->add_option("--samples", o->samples, "Samples per cycle (default 1000)");
  cmd->add_option("--population", o->population,
                  "Gaits per generation, a multiple of 4 from 8 (default 40)");
  cmd->add_option("--generations", o->generations, "Generations after the first (default 50)");
  cmd->add_option("--seed", o->seed, "Random seed (default 1): the same seed, the same output");
  cmd->add_option("--out", o->out, "Output folder: pareto.csv, all.csv, summary.json, gaits")
      ->required();
  cmd->callback([o] { run_optimize(*o); });
}

}  // namespace gaittrust::cli
