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
#include "numpy_views.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

py::dict sweep(const Gait& base, const py::dict& grid, double threshold_deg, int samples,
               long long threads) {
  check_sweep_threads(threads, "sweep: threads");
  if (grid.empty()) {
    throw InputError("sweep", "grid", "expected at least one key with an array of values");
  }
  if (samples < kMinSamples || samples > kMaxSamples) {
    throw InputError("sweep", "samples",
                     "expected an integer in " + std::to_string(kMinSamples) + ".." +
                         std::to_string(kMaxSamples));
  }
  std::vector<SweepAxis> axes;
  std::vector<py::ssize_t> shape;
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
    shape.push_back(a.shape(0));
    axes.push_back(std::move(axis));
  }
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

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("gait"), py::arg("grid"), py::arg("threshold_deg") = 0.0,
        py::arg("samples") = 1000, py::arg("threads") = 0,
        "Sweeps gait parameters over a grid {key: 1-D array}: max and min deviation and the "
        "trusted fraction at threshold_deg, each an array shaped like the grid (as `gaittrust "
        "sweep`)");
}

}  // namespace gaittrust::python
