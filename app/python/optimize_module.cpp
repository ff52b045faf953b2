// The extension module `_gaittrust_optimize`: gaittrust.optimize and OptimizeTask, in a module
// of their own because pagmo2 (with Boost and TBB) takes a quarter of a second to load, which
// `import gaittrust` should not pay; gaittrust imports this module on first use of the names.
// Its gaits, rules, robots and errors are gaittrust's types (pybind11 shares them across modules).
#include <pybind11/pybind11.h>

#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_gaittrust_optimize, m) {
  m.doc() = "gaittrust's optimiser (pagmo2); use it as gaittrust.optimize";
  py::module_::import("gaittrust");  // the types the bindings take and return
  gaittrust::python::bind_optimize(m);
}
