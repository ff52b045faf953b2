// Gaits: the presets, gait files, and every numeric parameter by its registry key path.
#include <pybind11/stl.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/model/presets.hpp>
#include <string>
#include <vector>

#include "bindings.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const Gait& g : presets()) {
    names.push_back(g.name);
  }
  return names;
}

Gait preset_by_name(const std::string& name) {
  if (auto g = find_preset(name)) {
    return *g;
  }
  std::string known;
  for (const auto& n : preset_names()) {
    known += (known.empty() ? "" : ", ") + n;
  }
  throw InputError("preset", "'" + name + "'", "expected one of " + known);
}

std::vector<std::string> gait_keys() {
  std::vector<std::string> keys;
  for (const ParameterDef& def : gait_parameters()) {
    keys.emplace_back(def.key);
  }
  return keys;
}

// Sets a copy and validates it before the gait changes, so a bad value leaves the gait as it was.
void set_value(Gait& gait, const std::string& key, double value) {
  const ParameterDef& def = gait_parameter(key, "set");
  if (def.is_integer && value != static_cast<double>(static_cast<long long>(value))) {
    throw InputError("set", "key " + key, def.expected());
  }
  Gait changed = gait;
  def.set(changed, value);
  validate(changed, "set " + key);
  gait = std::move(changed);
}

}  // namespace

void bind_gait(py::module_& m) {
  py::class_<Gait>(m, "Gait", "A gait (gait file gaittrust.gait/1); parameters by key path")
      .def_readwrite("name", &Gait::name)
      .def_readwrite("description", &Gait::description)
      .def_property_readonly("joints", [](const Gait& g) { return g.robot.joints; })
      .def_property_readonly("cycles_per_s", &Gait::cycles_per_s)
      .def_static("keys", &gait_keys, "The numeric parameters' key paths, in gait-file order")
      .def(
          "get",
          [](const Gait& g, const std::string& key) { return gait_parameter(key, "get").get(g); },
          py::arg("key"))
      .def("set", &set_value, py::arg("key"), py::arg("value"),
           "Sets one parameter; raises InputError (and leaves the gait unchanged) if out of range")
      .def("joint_angles_rad",
           [](const Gait& g, double phase) {
             std::vector<double> angles(static_cast<std::size_t>(g.robot.joints));
             g.joint_angles_rad(phase, angles);
             return angles;
           })
      .def("to_json", [](const Gait& g) { return io::format_gait(g); })
      .def("__eq__", [](const Gait& a, const Gait& b) { return a == b; })
      .def("__copy__", [](const Gait& g) { return Gait(g); })
      .def("__deepcopy__", [](const Gait& g, py::dict) { return Gait(g); })
      // As its gait file, so a gait travels to Dask workers (sweep and optimize's client=).
      .def(py::pickle([](const Gait& g) { return py::make_tuple(io::format_gait(g)); },
                      [](const py::tuple& state) {
                        if (state.size() != 1) {
                          throw InputError("Gait", "state", "expected the gait file's text");
                        }
                        return io::parse_gait(state[0].cast<std::string>(), "pickled Gait");
                      }))
      .def("__repr__", [](const Gait& g) {
        return "<gaittrust.Gait '" + g.name + "', " + std::to_string(g.robot.joints) + " joints>";
      });
  m.def("presets", &preset_names, "Names of the shipped gaits");
  m.def("preset", &preset_by_name, py::arg("name"), "A shipped gait by name");
  m.def("read_gait", &io::read_gait_file, py::arg("path"));
  m.def(
      "parse_gait",
      [](const std::string& text, const std::string& source) {
        return io::parse_gait(text, source);
      },
      py::arg("text"), py::arg("source") = "<string>");
  m.def("write_gait", &io::write_gait_file, py::arg("path"), py::arg("gait"),
        "Writes atomically (temporary file, then rename)");
}

}  // namespace gaittrust::python
