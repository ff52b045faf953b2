// The Python module `gaittrust`: the core library's gaits, curves, trust tables, trajectory
// metrics and sweeps, with numpy arrays in and out. Errors keep the core's messages: InputError
// becomes gaittrust.InputError (a ValueError), OutputError gaittrust.OutputError (an OSError).
#include <pybind11/pybind11.h>

#include <gaittrust/error.hpp>
#include <gaittrust/version.hpp>
#include <string>

#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(gaittrust, m) {
  m.doc() = "gaittrust: head-camera trust for snake-robot gaits (curves, trust tables, metrics)";
  m.attr("__version__") = gaittrust::kVersion;
  py::register_exception<gaittrust::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<gaittrust::OutputError>(m, "OutputError", PyExc_OSError);
  gaittrust::python::bind_gait(m);
  gaittrust::python::bind_robot(m);
  gaittrust::python::bind_joint_log(m);
  gaittrust::python::bind_curve(m);
  gaittrust::python::bind_trust(m);
  gaittrust::python::bind_metrics(m);
  gaittrust::python::bind_sweep(m);
  // optimize and OptimizeTask from `_gaittrust_optimize` on first use (PEP 562), so importing
  // gaittrust does not load pagmo2.
  m.def("__getattr__", [](const std::string& name) -> py::object {
    if (name == "optimize" || name == "OptimizeTask") {
      return py::module_::import("_gaittrust_optimize").attr(name.c_str());
    }
    throw py::attribute_error("module 'gaittrust' has no attribute '" + name + "'");
  });
}
