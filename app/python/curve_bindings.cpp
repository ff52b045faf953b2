// The deviation curve as numpy arrays (the columns of `gaittrust curve`), handed over without a
// copy: deviation_deg is the core's own buffer.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <gaittrust/error.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_views.hpp"
#include "robot_handle.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

py::dict curve_arrays(const Gait& gait, int samples, const std::optional<RobotHandle>& robot) {
  if (samples < kMinSamples || samples > kMaxSamples) {
    throw InputError("curve", "samples",
                     "expected an integer in " + std::to_string(kMinSamples) + ".." +
                         std::to_string(kMaxSamples) + ", got " + std::to_string(samples));
  }
  validate(gait, "curve");
  const std::shared_ptr<const RobotChain> chain = robot_for(gait, robot, "curve");
  DeviationCurve curve;
  {
    py::gil_scoped_release unlocked;  // pure C++ from here; other Python threads may run
    curve = compute_curve(gait, chain, samples);
  }
  std::vector<double> phase(static_cast<std::size_t>(samples));
  std::vector<double> speed_deg_s(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    phase[static_cast<std::size_t>(i)] = curve.phase(i);
    speed_deg_s[static_cast<std::size_t>(i)] = curve.angular_speed_deg_s(i);
  }
  py::dict out;
  out["phase"] = to_numpy(std::move(phase));
  out["deviation_deg"] = to_numpy(std::move(curve.deviation_deg));
  out["angular_speed_deg_s"] = to_numpy(std::move(speed_deg_s));
  return out;
}

}  // namespace

void bind_curve(py::module_& m) {
  m.def("curve", &curve_arrays, py::arg("gait"), py::arg("samples") = kDefaultSamples,
        py::arg("robot") = py::none(),
        "The head deviation curve over one cycle at phases i/samples: a dict of numpy arrays "
        "'phase', 'deviation_deg', 'angular_speed_deg_s' (the columns of `gaittrust curve`); "
        "on robot (a gaittrust.Robot) when given, else the built-in chain");
  m.attr("DEFAULT_SAMPLES") = kDefaultSamples;
}

}  // namespace gaittrust::python
