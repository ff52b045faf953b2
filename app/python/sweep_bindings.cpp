// Parameter sweeps over numpy grids: one 1-D array of values per gait key, evaluated on all
// cores; the results come back shaped as the grid (first key first, as numpy's indexing='ij').
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/trust/sweep.hpp>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "client_batches.hpp"
#include "numpy_views.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

struct SweepGrid {
  std::vector<SweepAxis> axes;
  std::vector<py::ssize_t> shape;
};

SweepGrid grid_of(const py::dict& grid, int samples) {
  if (grid.empty()) {
    throw InputError("sweep", "grid", "expected at least one key with an array of values");
  }
  if (samples < kMinSamples || samples > kMaxSamples) {
    throw InputError("sweep", "samples",
                     "expected an integer in " + std::to_string(kMinSamples) + ".." +
                         std::to_string(kMaxSamples));
  }
  SweepGrid out;
  for (const auto& [key, values] : grid) {
    SweepAxis axis;
    axis.key = key.cast<std::string>();
    const auto a = values.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
    if (a.ndim() != 1 || a.shape(0) < 1) {
      throw InputError("sweep", "key " + axis.key, "expected a 1-D array of at least one value");
    }
    if (a.shape(0) > kMaxSweepCombinations) {
      throw InputError("sweep", "key " + axis.key, "expected a smaller grid");
    }
    axis.values.assign(a.data(), a.data() + a.shape(0));
    for (double v : axis.values) {
      if (!std::isfinite(v)) {
        throw InputError("sweep", "key " + axis.key, "expected finite values");
      }
    }
    axis.count = static_cast<int>(a.shape(0));
    axis.start = axis.values.front();
    axis.stop = axis.values.back();
    out.shape.push_back(a.shape(0));
    out.axes.push_back(std::move(axis));
  }
  return out;
}

py::dict sweep_here(const Gait& base, const py::dict& grid, double threshold_deg, int samples,
                    long long threads) {
  check_sweep_threads(threads, "sweep: threads");
  const auto [axes, shape] = grid_of(grid, samples);
  SweepOptions options;
  options.threshold_deg = threshold_deg;
  options.samples = samples;
  options.threads = static_cast<int>(threads);
  std::vector<SweepRow> rows;
  {
    py::gil_scoped_release unlocked;
    rows = run_sweep(base, axes, options);
  }
  std::vector<double> max_deg(rows.size()), min_deg(rows.size()), trusted(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    max_deg[i] = rows[i].max_deviation_deg;
    min_deg[i] = rows[i].min_deviation_deg;
    trusted[i] = rows[i].trusted_fraction;
  }
  py::dict out;
  out["max_deviation_deg"] = to_numpy(std::move(max_deg), shape);
  out["min_deviation_deg"] = to_numpy(std::move(min_deg), shape);
  out["trusted_fraction"] = to_numpy(std::move(trusted), shape);
  return out;
}

// What a Dask worker runs for sweep(client=...): the gait and the rule, picklable; called on a
// grid it sweeps it on one thread (the cluster gives each worker thread a part).
struct SweepTask {
  Gait base;
  double threshold_deg = 0.0;
  int samples = kDefaultSamples;
};

// The grid cut along its first key into a part per worker thread, swept on the cluster and
// joined along that axis: the local sweep's arrays.
py::dict sweep_on_client(const Gait& base, const py::dict& grid, double threshold_deg, int samples,
                         const py::object& client) {
  const SweepGrid checked = grid_of(grid, samples);
  const ClientBatches batches(client, "sweep");
  const auto first = py::reinterpret_borrow<py::object>(grid.begin()->first);
  const auto first_values =
      grid[first].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  py::list parts;
  for (const auto& [begin, end] : batches.split(checked.axes.front().values.size())) {
    py::dict part;
    for (const auto& [key, values] : grid) {
      part[key] = key.equal(first) ? first_values[py::slice(static_cast<py::ssize_t>(begin),
                                                            static_cast<py::ssize_t>(end), 1)]
                                   : values;
    }
    parts.append(part);
  }
  const py::list results = batches.map(py::cast(SweepTask{base, threshold_deg, samples}), parts);
  const py::object concatenate = py::module_::import("numpy").attr("concatenate");
  py::dict out;
  for (const char* name : {"max_deviation_deg", "min_deviation_deg", "trusted_fraction"}) {
    py::list pieces;
    for (const auto& r : results) {
      pieces.append(r.cast<py::dict>()[name]);
    }
    out[name] = concatenate(pieces, py::arg("axis") = 0);
  }
  return out;
}

py::dict sweep(const Gait& base, const py::dict& grid, double threshold_deg, int samples,
               long long threads, const py::object& client) {
  if (client.is_none()) {
    return sweep_here(base, grid, threshold_deg, samples, threads);
  }
  check_sweep_threads(threads, "sweep: threads");
  return sweep_on_client(base, grid, threshold_deg, samples, client);
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<SweepTask>(m, "SweepTask",
                        "What a Dask worker runs for sweep(client=...): the gait and the rule, "
                        "picklable; called on a grid it returns sweep()'s dict for it")
      .def("__call__",
           [](const SweepTask& t, const py::dict& grid) {
             return sweep_here(t.base, grid, t.threshold_deg, t.samples, 1);
           })
      .def(py::pickle(
          [](const SweepTask& t) { return py::make_tuple(t.base, t.threshold_deg, t.samples); },
          [](const py::tuple& s) {
            if (s.size() != 3) {
              throw InputError("SweepTask", "state", "expected the 3 values SweepTask pickles");
            }
            return SweepTask{s[0].cast<Gait>(), s[1].cast<double>(), s[2].cast<int>()};
          }));
  m.def("sweep", &sweep, py::arg("gait"), py::arg("grid"), py::arg("threshold_deg") = 0.0,
        py::arg("samples") = 1000, py::arg("threads") = 0, py::arg("client") = py::none(),
        "Sweeps gait parameters over a grid {key: 1-D array}: max and min deviation and the "
        "trusted fraction at threshold_deg, each an array shaped like the grid (as `gaittrust "
        "sweep`). client=: a dask.distributed Client; the grid is cut along its first key, a "
        "part per worker thread");
}

}  // namespace gaittrust::python
