// `optimize --gait G --vary KEY=LO:HI [--vary ...] --objectives LIST [--constraint EXPR ...]
//  (--threshold-deg T | --window W | --smooth FULL ZERO) [--max-speed-deg-s V] [--samples S]
//  [--blur-px B] [--fps F] [--robot URDF] [--physics-cycles N] [--threads T] [--population N]
//  [--generations K] [--seed S] --out DIR` (docs/optimise.md): the Pareto front of trust and
// physics objectives over ranges of gait keys, with pagmo2's NSGA-II; Ctrl+C writes the front so
// far.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/render/software_rasterizer.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/servo_feasible_timing.hpp>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <thread>

#include "cli/common.hpp"
#include "cli/rule_options.hpp"
#include "optimize/pareto_figure.hpp"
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
  long long threads = std::max(1u, std::thread::hardware_concurrency());
  double physics_cycles = 4.0, fps = kDefaultCameraFps, blur_px = 0.0;
  // feasible-rate's limits (infinity: the robot's joint limit; no acceleration bound).
  double max_joint_speed = std::numeric_limits<double>::infinity();
  double max_phase_accel = std::numeric_limits<double>::infinity();
  CLI::Option* blur_option = nullptr;
};

// Ctrl+C during the search: the search stops, the front so far is written. A second Ctrl+C
// ends the process at once (the handler puts the default back).
std::atomic<bool> optimize_stop{false};

extern "C" void optimize_on_sigint(int) {
  optimize_stop = true;
  std::signal(SIGINT, SIG_DFL);
}

// With a blur limit and physics, each row's run follows its designed timing (timing file).
bool writes_timing(const optimize::SearchSpec& spec) {
  return spec.motion.blur_limit_px && optimize::needs_physics(optimize::measured_objectives(spec));
}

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
      out += (e.valid ? io::format_number(e.value(id)) : std::string("")) + ",";
    }
    out += e.feasible() ? "1\n" : "0\n";
  }
  return out;
}

std::string row_file_name(std::size_t i, const char* extension) {
  std::string n = std::to_string(i);
  return "pareto_" + std::string(n.size() < 3 ? 3 - n.size() : 0, '0') + n + extension;
}
std::string gait_file_name(std::size_t i) {
  return row_file_name(i, ".gait.json");
}
std::string timing_file_name(std::size_t i) {
  return row_file_name(i, ".timing.json");
}

std::string pareto_csv(const optimize::SearchSpec& spec, const optimize::SearchResult& result) {
  std::string out = header(spec);
  for (optimize::Objective id : spec.objectives) {
    out += std::string(optimize::objective_def(id).column) + ",";
  }
  const bool timing = writes_timing(spec);
  out += timing ? "gait_file,timing_file\n" : "gait_file\n";
  for (std::size_t i = 0; i < result.pareto.size(); ++i) {
    const auto& e = result.all[result.pareto[i]];
    for (double v : e.values) {
      out += io::format_number(v) + ",";
    }
    for (optimize::Objective id : spec.objectives) {
      out += io::format_number(e.value(id)) + ",";
    }
    out += gait_file_name(i);
    // A row with nothing trusted has no designed timing: it ran at the gait's own rate.
    out += timing ? "," + (e.motion.timing ? timing_file_name(i) : std::string()) + "\n" : "\n";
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
  if (optimize::needs_physics(optimize::measured_objectives(spec))) {
    nlohmann::ordered_json p;
    p["cycles"] = spec.motion.physics_cycles;
    p["threads"] = spec.threads;
    p["mujoco_version"] = physics::mujoco_version();
    p["fps"] = spec.motion.fps;
    if (spec.motion.blur_limit_px) {
      p["blur_limit_px"] = *spec.motion.blur_limit_px;
    }
    j["physics"] = p;
  }
  const auto measured = optimize::measured_objectives(spec);
  if (std::find(measured.begin(), measured.end(), optimize::Objective::feasible_rate) !=
      measured.end()) {
    // The limits a row's feasible rate is reproduced with (timing --max-joint-speed W
    // [--max-phase-accel A]); null: the robot's limit, no acceleration bound.
    auto finite_or_null = [](double v) {
      return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
    };
    j["servo"] = {
        {"max_joint_speed_rad_s", finite_or_null(spec.motion.servo.max_joint_speed_rad_s)},
        {"max_phase_accel_cycles_per_s2",
         finite_or_null(spec.motion.servo.max_phase_accel_cycles_per_s2)}};
  }
  j["evaluations"] = result.all.size();
  j["planned_evaluations"] = static_cast<long long>(spec.population) * (spec.generations + 1);
  j["partial"] = result.interrupted;
  j["pareto_size"] = result.pareto.size();
  if (!result.all.empty()) {
    const auto& start = result.all.front();
    nlohmann::ordered_json s;
    for (optimize::Objective id : optimize::measured_objectives(spec)) {
      const double v = start.value(id);
      s[std::string(optimize::objective_def(id).column)] =
          start.valid && std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
    }
    s["feasible"] = start.feasible();
    j["start"] = s;
  }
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
  check_int_option("--threads", o.threads, 1, 1024);
  spec.threads = static_cast<int>(o.threads);
  check_number_option("--physics-cycles", o.physics_cycles, 1e-3, 1e4);
  check_number_option("--fps", o.fps, 1e-3, 1e5);
  spec.motion.physics_cycles = o.physics_cycles;
  spec.motion.fps = o.fps;
  spec.motion.camera = o.camera;
  spec.motion.seed = spec.seed;
  if (o.blur_option->count()) {
    check_number_option("--blur-px", o.blur_px, 1e-3, 1e4);
    spec.motion.blur_limit_px = o.blur_px;
  }
  spec.motion.servo = {o.max_joint_speed, o.max_phase_accel};
  validate(spec.motion.servo, "--max-joint-speed/--max-phase-accel");
  optimize::check_physics_available(spec.objectives, spec.constraints,
                                    physics::mujoco_version() != "none");
  spec.base = o.gait.load();
  spec.robot = o.gait.robot(spec.base);
  optimize::check_search_spec(spec);
  return spec;
}

// "optimize: 120/400 evaluations, 31 s, about 72 s left" on stderr, at most every 2 s (a
// trust-only search is over before the first).
std::function<void(const std::vector<optimize::Evaluation>&, std::size_t)> progress_printer() {
  const auto begin = std::chrono::steady_clock::now();
  auto last = std::make_shared<double>(0.0);
  return [begin, last](const std::vector<optimize::Evaluation>& so_far, std::size_t total) {
    const std::size_t done = so_far.size();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (elapsed - *last < 2.0 || done == 0) {
      return;
    }
    *last = elapsed;
    const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    std::cerr << "optimize: " << done << "/" << total << " evaluations, " << std::llround(elapsed)
              << " s, about " << std::llround(left) << " s left\n";
  };
}

void add_outputs(io::OutputBatch& batch, const std::filesystem::path& dir,
                 const optimize::SearchSpec& spec, const optimize::SearchResult& result) {
  batch.add((dir / "pareto.csv").string(), pareto_csv(spec, result));
  batch.add((dir / "all.csv").string(), all_csv(spec, result));
  batch.add((dir / "summary.json").string(), summary_json(spec, result));
  const std::vector<unsigned char> png =
      render::encode_png(optimize::render_pareto_figure(spec, result));
  batch.add((dir / "pareto.png").string(), std::string(png.begin(), png.end()));
  for (std::size_t i = 0; i < result.pareto.size(); ++i) {
    const optimize::Evaluation& e = result.all[result.pareto[i]];
    batch.add((dir / gait_file_name(i)).string(),
              io::format_gait(optimize::gait_of(spec, e.values)));
    if (writes_timing(spec) && e.motion.timing) {
      batch.add((dir / timing_file_name(i)).string(),
                io::format_timing(*e.motion.timing, io::TimingFileFormat::json));
    }
  }
}

// A rerun into the same folder: the row files of an earlier, larger front (or a timing file the
// row no longer has) would be read as this front's; only names of the rows' pattern are touched.
void remove_stale_row_files(const std::filesystem::path& dir, const optimize::SearchSpec& spec,
                            const optimize::SearchResult& result) {
  static const std::regex row_file(R"(pareto_([0-9]{3,})\.(gait|timing)\.json)");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, row_file)) {
      continue;
    }
    const std::size_t i = std::stoul(m[1].str());
    const bool gait = m[2] == "gait";
    if (name != (gait ? gait_file_name(i) : timing_file_name(i))) {
      continue;  // not a name this command writes (pareto_0001...)
    }
    const bool keep = i < result.pareto.size() &&
                      (gait || (writes_timing(spec) && result.all[result.pareto[i]].motion.timing));
    if (!keep) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

void run_optimize(const OptimizeOptions& o) {
  check_out_folder(o.out, {"pareto.csv", "all.csv", "summary.json", "pareto.png"});
  optimize::SearchSpec spec = spec_of(o);
  optimize_stop = false;
  spec.stop = &optimize_stop;
  spec.progress = progress_printer();
  const auto begin = std::chrono::steady_clock::now();
  std::signal(SIGINT, optimize_on_sigint);
  optimize::SearchResult result;
  try {
    result = optimize::run_search(spec);
  } catch (...) {
    std::signal(SIGINT, SIG_DFL);
    throw;
  }
  std::signal(SIGINT, SIG_DFL);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::filesystem::create_directory(o.out);
  io::OutputBatch batch;
  add_outputs(batch, std::filesystem::path(o.out), spec, result);
  batch.commit();
  remove_stale_row_files(std::filesystem::path(o.out), spec, result);
  // The starting gait's run speaks for the others (the same robot): its warnings once.
  if (!result.all.empty()) {
    for (const std::string& w : result.all.front().motion.warnings) {
      std::cerr << "gaittrust: warning: " << w << " (the starting gait's physics run)\n";
    }
  }
  std::cerr << "optimize: " << result.all.size() << " evaluations in "
            << io::format_number(std::round(seconds * 1000.0) / 1000.0) << " s, "
            << result.pareto.size() << " gaits on the front\n";
  if (result.interrupted) {
    std::cerr << "gaittrust: interrupted: wrote the front of the " << result.all.size() << " of "
              << static_cast<long long>(spec.population) * (spec.generations + 1)
              << " evaluations done (summary.json: \"partial\": true)\n";
  }
  if (result.pareto.empty()) {
    std::cerr << "gaittrust: warning: no gait met the constraints; pareto.csv has no rows\n";
  }
}

}  // namespace

void add_gait_optimize_command(CLI::App& app) {
  auto o = std::make_shared<OptimizeOptions>();
  auto* cmd = app.add_subcommand(
      "optimize",
      "The Pareto front of trust and physics objectives over ranges of gait keys (NSGA-II)");
  add_gait_argument(cmd, o->gait, "Starting gait file (*.gait.json), in the first population");
  cmd->add_option("--vary", o->vary,
                  "KEY=LO:HI, a gait-file key path (an integer key: whole LO, HI, searched as "
                  "integers); repeatable")
      ->required();
  cmd->add_option("--objectives", o->objectives,
                  "Comma-separated: " + optimize::objective_name_list() + " (" +
                      optimize::objective_help() + ")")
      ->required();
  cmd->add_option("--constraint", o->constraints,
                  "NAME>=V or NAME<=V on an objective (e.g. trusted-share>=0.2); repeatable");
  add_rule_options(cmd, o->rule);
  cmd->add_option("--exposure-s", o->camera.exposure_s, "blur: exposure time (s, default 1/60)");
  cmd->add_option("--focal-px", o->camera.focal_px, "blur: focal length (px, default 609)");
  o->blur_option = cmd->add_option(
      "--blur-px", o->blur_px,
      "trusted-frames-per-m: on the timing designed for this blur (px) at the gait's own rate, "
      "as timing --blur-px; the run follows it (a timing file per row)");
  cmd->add_option("--fps", o->fps, "trusted-frames-per-m: camera frame rate (default 30)");
  cmd->add_option("--max-joint-speed", o->max_joint_speed,
                  "feasible-rate: joint speed limit (rad/s, as timing --max-joint-speed; default: "
                  "the robot's)");
  cmd->add_option("--max-phase-accel", o->max_phase_accel,
                  "feasible-rate: phase acceleration bound (cycles/s^2, as timing "
                  "--max-phase-accel; default none)");
  cmd->add_option("--physics-cycles", o->physics_cycles,
                  "Physics objectives: cycles per run, as locomote --cycles (default 4)");
  cmd->add_option("--threads", o->threads,
                  "Physics runs at once (default: all cores); the output does not depend on it");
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
