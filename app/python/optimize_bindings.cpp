// gaittrust.optimize: `gaittrust optimize`'s search (app/optimize, pagmo2's NSGA-II) from Python,
// the front returned as numpy arrays by the CSV columns, with the trust and the physics
// objectives. With client= (a dask.distributed Client) each population is scored on the cluster:
// an OptimizeTask, picklable, carries the problem to the workers, which score their share of the
// gaits with the same code (the search's batch evaluator hook, as the local threads are).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "client_batches.hpp"
#include "numpy_views.hpp"
#include "optimize/local_batch.hpp"
#include "optimize/pareto_search.hpp"
#include "robot_handle.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

// What defines the problem, in the values the call was given (and a worker's pickle carries).
struct OptimizeRequest {
  Gait gait;
  std::vector<optimize::VaryRange> vary;
  std::vector<std::string> objectives, constraints;
  TrustRule rule;
  optimize::BlurCamera camera;
  std::optional<RobotHandle> robot;  // a Robot pickles as its URDF text
  // The physics objectives' run (the command's --physics-cycles, --fps, --blur-px, --seed).
  double physics_cycles = 4.0;
  double fps = kDefaultCameraFps;
  std::optional<double> blur_px;
  unsigned seed = 1;
};

void check_range(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) {
    throw InputError("optimize", name,
                     "expected " + io::format_number(lo) + " to " + io::format_number(hi) +
                         ", got " + io::format_number(v));
  }
}

// The problem of a request, checked as the command line checks it.
optimize::SearchSpec spec_of(const OptimizeRequest& r) {
  optimize::SearchSpec spec;
  spec.base = r.gait;
  spec.vary = r.vary;
  std::string list;
  for (const auto& o : r.objectives) {
    list += (list.empty() ? "" : ",") + o;
  }
  spec.objectives = optimize::parse_objective_list(list, "objectives");
  for (const auto& c : r.constraints) {
    spec.constraints.push_back(optimize::parse_constraint(c, "constraints " + c));
  }
  optimize::check_constraints_satisfiable(spec.constraints, "constraints");
  validate(r.rule, "rule");
  spec.rule = r.rule;
  spec.camera = r.camera;
  check_range("physics_cycles", r.physics_cycles, 1e-3, 1e4);
  check_range("fps", r.fps, 1e-3, 1e5);
  if (r.blur_px) {
    check_range("blur_px", *r.blur_px, 1e-3, 1e4);
  }
  spec.motion.physics_cycles = r.physics_cycles;
  spec.motion.fps = r.fps;
  spec.motion.blur_limit_px = r.blur_px;
  spec.motion.camera = r.camera;
  spec.motion.seed = r.seed;
  spec.seed = r.seed;
  optimize::check_physics_available(spec.objectives, spec.constraints,
                                    physics::mujoco_version() != "none");
  spec.robot = robot_for(r.gait, r.robot, "optimize");
  return spec;
}

// The picklable problem a worker scores rows of.
struct OptimizeTask {
  OptimizeRequest request;
  optimize::SearchSpec spec;
};

OptimizeTask make_task(OptimizeRequest request) {
  optimize::SearchSpec spec = spec_of(request);
  return OptimizeTask{std::move(request), std::move(spec)};
}

// A row's evaluation as numbers: valid, violation, then each objective the search measures
// (measured_objectives: all's columns, those asked for and those constrained), NaN for a gait the
// rules refuse.
py::ssize_t score_columns(const optimize::SearchSpec& spec) {
  return 2 + static_cast<py::ssize_t>(optimize::measured_objectives(spec).size());
}

py::array_t<double> score_rows(const OptimizeTask& task, const py::array_t<double>& rows_in) {
  const auto rows = rows_in.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  const auto k = static_cast<py::ssize_t>(task.spec.vary.size());
  if (rows.ndim() != 2 || rows.shape(1) != k) {
    throw InputError("OptimizeTask", "rows",
                     "expected an array of shape (n, " + std::to_string(k) + ")");
  }
  std::vector<std::vector<double>> x;
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
    x.emplace_back(rows.data(i, 0), rows.data(i, 0) + k);
  }
  std::vector<optimize::Evaluation> e;
  {
    py::gil_scoped_release unlocked;
    e = optimize::evaluate_batch(task.spec, x);
  }
  std::vector<double> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto measured = optimize::measured_objectives(task.spec);
  for (const auto& ev : e) {
    out.push_back(ev.valid ? 1.0 : 0.0);
    out.push_back(ev.violation);
    for (optimize::Objective id : measured) {
      out.push_back(ev.valid ? ev.value(id) : nan);
    }
  }
  return to_numpy(std::move(out), {static_cast<py::ssize_t>(e.size()), score_columns(task.spec)});
}

std::vector<optimize::Evaluation> evaluations_of(const optimize::SearchSpec& spec,
                                                 const py::array_t<double>& scores) {
  const auto a = scores.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  const py::ssize_t columns = score_columns(spec);
  if (a.ndim() != 2 || a.shape(1) != columns) {
    throw InputError("optimize", "client",
                     "expected each task to return an (n, " + std::to_string(columns) + ") array");
  }
  const auto measured = optimize::measured_objectives(spec);
  std::vector<optimize::Evaluation> out(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    auto& e = out[static_cast<std::size_t>(i)];
    e.valid = *a.data(i, 0) != 0.0;
    e.violation = *a.data(i, 1);
    for (std::size_t k = 0; k < measured.size() && e.valid; ++k) {
      e.set_value(measured[k], *a.data(i, 2 + static_cast<py::ssize_t>(k)));
    }
  }
  return out;
}

// The rows through the cluster, one part per worker thread, back in order.
std::vector<optimize::Evaluation> evaluate_on_client(const ClientBatches& batches,
                                                     const py::object& task,
                                                     const optimize::SearchSpec& spec,
                                                     const std::vector<std::vector<double>>& rows) {
  const std::size_t keys = spec.vary.size();
  py::list parts;
  for (const auto& [begin, end] : batches.split(rows.size())) {
    std::vector<double> flat;
    for (std::size_t i = begin; i < end; ++i) {
      flat.insert(flat.end(), rows[i].begin(), rows[i].end());
    }
    parts.append(to_numpy(std::move(flat),
                          {static_cast<py::ssize_t>(end - begin), static_cast<py::ssize_t>(keys)}));
  }
  std::vector<optimize::Evaluation> out;
  for (const auto& part : batches.map(task, parts)) {
    auto e = evaluations_of(spec, part.cast<py::array_t<double>>());
    out.insert(out.end(), e.begin(), e.end());
  }
  return out;
}

py::tuple rule_state(const TrustRule& r) {
  return py::make_tuple(static_cast<int>(r.kind), r.threshold_deg, r.window, r.full_deg, r.zero_deg,
                        r.max_speed_deg_s, r.samples);
}

TrustRule rule_of_state(const py::tuple& t) {
  TrustRule r;
  r.kind = static_cast<TrustRuleKind>(t[0].cast<int>());
  r.threshold_deg = t[1].cast<double>();
  r.window = t[2].cast<double>();
  r.full_deg = t[3].cast<double>();
  r.zero_deg = t[4].cast<double>();
  r.max_speed_deg_s = t[5].cast<std::optional<double>>();
  r.samples = t[6].cast<int>();
  return r;
}

py::tuple task_state(const OptimizeTask& t) {
  const OptimizeRequest& r = t.request;
  py::list vary;
  for (const auto& v : r.vary) {
    vary.append(py::make_tuple(v.key, v.lo, v.hi));
  }
  return py::make_tuple(io::format_gait(r.gait), vary, r.objectives, r.constraints,
                        rule_state(r.rule), r.camera.exposure_s, r.camera.focal_px, r.robot,
                        r.physics_cycles, r.fps, r.blur_px, r.seed);
}

OptimizeTask task_of_state(const py::tuple& t) {
  if (t.size() != 12) {
    throw InputError("OptimizeTask", "state", "expected the 12 values OptimizeTask pickles");
  }
  OptimizeRequest r;
  r.gait = io::parse_gait(t[0].cast<std::string>(), "OptimizeTask");
  for (const auto& v : t[1].cast<py::list>()) {
    const auto kv = v.cast<py::tuple>();
    r.vary.push_back(optimize::make_vary_range(kv[0].cast<std::string>(), kv[1].cast<double>(),
                                               kv[2].cast<double>(), "OptimizeTask"));
  }
  r.objectives = t[2].cast<std::vector<std::string>>();
  r.constraints = t[3].cast<std::vector<std::string>>();
  r.rule = rule_of_state(t[4].cast<py::tuple>());
  r.camera.exposure_s = t[5].cast<double>();
  r.camera.focal_px = t[6].cast<double>();
  r.robot = t[7].cast<std::optional<RobotHandle>>();
  r.physics_cycles = t[8].cast<double>();
  r.fps = t[9].cast<double>();
  r.blur_px = t[10].cast<std::optional<double>>();
  r.seed = t[11].cast<unsigned>();
  return make_task(std::move(r));
}

std::vector<optimize::VaryRange> vary_of(const py::dict& vary) {
  std::vector<optimize::VaryRange> out;
  for (const auto& [key, range] : vary) {
    const std::string k = key.cast<std::string>();
    const auto lo_hi = py::reinterpret_borrow<py::object>(range);
    if (!py::isinstance<py::sequence>(lo_hi) || py::len(lo_hi) != 2) {
      throw InputError("optimize", "vary " + k, "expected a pair (LO, HI)");
    }
    const auto s = lo_hi.cast<py::sequence>();
    out.push_back(optimize::make_vary_range(k, s[0].cast<double>(), s[1].cast<double>(),
                                            "optimize: vary " + k));
  }
  return out;
}

void check_camera(const optimize::BlurCamera& c) {
  if (!(c.exposure_s >= 1e-6 && c.exposure_s <= 10.0)) {
    throw InputError("optimize", "exposure_s",
                     "expected 1e-06 to 10, got " + io::format_number(c.exposure_s));
  }
  if (!(c.focal_px >= 1e-3 && c.focal_px <= 1e6)) {
    throw InputError("optimize", "focal_px",
                     "expected 0.001 to 1e+06, got " + io::format_number(c.focal_px));
  }
}

// The evaluations `which` picks as columns: each key, each objective; NaN for a refused gait.
py::dict columns(const optimize::SearchSpec& spec, const std::vector<optimize::Evaluation>& all,
                 const std::vector<std::size_t>& which,
                 const std::vector<optimize::Objective>& objectives) {
  py::dict out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < spec.vary.size(); ++k) {
    std::vector<double> v;
    for (std::size_t i : which) {
      v.push_back(all[i].values[k]);
    }
    out[py::str(spec.vary[k].key)] = to_numpy(std::move(v));
  }
  for (optimize::Objective id : objectives) {
    std::vector<double> v;
    for (std::size_t i : which) {
      v.push_back(all[i].valid ? all[i].value(id) : nan);
    }
    out[py::str(std::string(optimize::objective_def(id).column))] = to_numpy(std::move(v));
  }
  return out;
}

py::dict front_of(const optimize::SearchSpec& spec, const optimize::SearchResult& result) {
  py::dict front = columns(spec, result.all, result.pareto, spec.objectives);
  py::list keys, names, gaits;
  for (const auto& r : spec.vary) {
    keys.append(r.key);
  }
  for (optimize::Objective id : spec.objectives) {
    names.append(std::string(optimize::objective_def(id).column));
  }
  for (std::size_t i : result.pareto) {
    gaits.append(optimize::gait_of(spec, result.all[i].values));
  }
  front["keys"] = keys;
  front["objectives"] = names;
  front["gaits"] = gaits;
  std::vector<std::size_t> every(result.all.size());
  std::vector<bool> feasible;
  for (std::size_t i = 0; i < every.size(); ++i) {
    every[i] = i;
    feasible.push_back(result.all[i].feasible());
  }
  py::dict all = columns(spec, result.all, every, optimize::measured_objectives(spec));
  all["feasible"] = py::array(py::cast(feasible)).attr("astype")("bool");
  front["all"] = all;
  return front;
}

py::dict run_optimize(const Gait& gait, const py::dict& vary,
                      const std::vector<std::string>& objectives, const TrustRule& rule,
                      const std::vector<std::string>& constraints, double exposure_s,
                      double focal_px, const std::optional<RobotHandle>& robot, int population,
                      int generations, long long seed, double physics_cycles, double fps,
                      std::optional<double> blur_px, std::optional<int> threads,
                      const py::object& client) {
  if (seed < 0 || seed > 4294967295LL) {
    throw InputError("optimize", "seed", "expected 0 to 4294967295, got " + std::to_string(seed));
  }
  // As the command's --threads: all cores by default; the output does not depend on it.
  const int thread_count =
      threads.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  check_range("threads", thread_count, 1, 1024);
  OptimizeRequest request;
  request.gait = gait;
  request.vary = vary_of(vary);
  request.objectives = objectives;
  request.constraints = constraints;
  request.rule = rule;
  request.camera = optimize::BlurCamera{exposure_s, focal_px};
  request.robot = robot;
  request.physics_cycles = physics_cycles;
  request.fps = fps;
  request.blur_px = blur_px;
  request.seed = static_cast<unsigned>(seed);
  check_camera(request.camera);
  validate(request.gait, "optimize");
  optimize::SearchSpec spec = spec_of(request);
  spec.population = population;
  spec.generations = generations;
  spec.threads = thread_count;  // the local run's; a worker scores its part on one thread
  optimize::check_search_spec(spec);
  optimize::SearchResult result;
  if (client.is_none()) {
    py::gil_scoped_release unlocked;
    result = optimize::run_search(spec);
  } else {
    const py::object task = py::cast(make_task(request));
    const ClientBatches batches(client, "optimize");
    const optimize::BatchEvaluator batch = [&](const std::vector<std::vector<double>>& rows) {
      py::gil_scoped_acquire locked;
      return evaluate_on_client(batches, task, spec, rows);
    };
    py::gil_scoped_release unlocked;
    result = optimize::run_search(spec, batch);
  }
  return front_of(spec, result);
}

}  // namespace

void bind_optimize(py::module_& m) {
  py::class_<OptimizeTask>(m, "OptimizeTask",
                           "What a Dask worker runs for optimize(client=...): the problem, "
                           "picklable; called on an (n, keys) array of rows it returns an "
                           "(n, 2 + m) array: valid, violation, then the m measured objectives "
                           "(all's columns: trusted_share, max_window, then each other objective "
                           "asked for or constrained, e.g. blur_px, distance_m_per_cycle)")
      .def("__call__", &score_rows, py::arg("rows"))
      .def(py::pickle(&task_state, &task_of_state));
  m.def("optimize", &run_optimize, py::arg("gait"), py::kw_only(), py::arg("vary"),
        py::arg("objectives"), py::arg("rule"), py::arg("constraints") = std::vector<std::string>{},
        py::arg("exposure_s") = kDefaultExposureS, py::arg("focal_px") = kDefaultFocalPx,
        py::arg("robot") = py::none(), py::arg("population") = 40, py::arg("generations") = 50,
        py::arg("seed") = 1, py::arg("physics_cycles") = 4.0, py::arg("fps") = kDefaultCameraFps,
        py::arg("blur_px") = py::none(), py::arg("threads") = py::none(),
        py::arg("client") = py::none(),
        "The Pareto front of `gaittrust optimize` (NSGA-II over vary={key: (lo, hi)}): a dict of "
        "numpy arrays by pareto.csv's columns (each key, each objective), with 'keys', "
        "'objectives', 'gaits' (a Gait per row) and 'all' (every evaluation, all.csv's "
        "columns). The physics objectives (speed, cost-of-transport, trusted-frames-per-m) run "
        "as the command's --physics-cycles, --fps, --blur-px and --seed; threads= as its "
        "--threads (default all cores). client=: a dask.distributed Client that scores each "
        "population");
}

}  // namespace gaittrust::python
