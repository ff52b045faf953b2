#pragma once
// One function per part of the Python module, each in its own file.
#include <pybind11/pybind11.h>

namespace gaittrust::python {

void bind_gait(pybind11::module_& m);
void bind_curve(pybind11::module_& m);
void bind_trust(pybind11::module_& m);
void bind_metrics(pybind11::module_& m);
void bind_sweep(pybind11::module_& m);
void bind_robot(pybind11::module_& m);
void bind_joint_log(pybind11::module_& m);
void bind_optimize(pybind11::module_& m);

}  // namespace gaittrust::python
