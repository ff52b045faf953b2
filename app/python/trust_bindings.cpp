// Trust rules and tables: build from a gait, read and write every trust file format, evaluate
// G(phase) on floats or numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/trust/trust.hpp>
#include <gaittrust/trust/untrusted_table.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "robot_handle.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

std::string kind_name(TrustRuleKind kind) {
  return std::string(rule_kind_name(kind));
}

// As in a trust file, the kind follows from which kind's values are given; exactly one kind's.
TrustRule make_rule(std::optional<double> threshold_deg, std::optional<double> window,
                    std::optional<double> full_deg, std::optional<double> zero_deg,
                    std::optional<double> max_speed_deg_s, int samples) {
  const int kinds = (threshold_deg ? 1 : 0) + (window ? 1 : 0) + (full_deg || zero_deg ? 1 : 0);
  if (kinds != 1) {
    throw InputError("TrustRule", "",
                     "expected exactly one of threshold_deg, window, or full_deg with zero_deg");
  }
  TrustRule rule;
  if (threshold_deg) {
    rule.kind = TrustRuleKind::threshold;
    rule.threshold_deg = *threshold_deg;
  } else if (window) {
    rule.kind = TrustRuleKind::window;
    rule.window = *window;
  } else {
    if (!full_deg || !zero_deg) {
      throw InputError("TrustRule", full_deg ? "zero_deg" : "full_deg",
                       "expected both full_deg and zero_deg for a smooth rule");
    }
    rule.kind = TrustRuleKind::smooth;
    rule.full_deg = *full_deg;
    rule.zero_deg = *zero_deg;
  }
  rule.max_speed_deg_s = max_speed_deg_s;
  rule.samples = samples;
  validate(rule, "TrustRule");
  return rule;
}

TrustTable build_table(const Gait& gait, const TrustRule& rule,
                       const std::optional<RobotHandle>& robot) {
  validate(gait, "trust_table");
  validate(rule, "trust_table");
  const std::shared_ptr<const RobotChain> chain = robot_for(gait, robot, "trust_table");
  std::string why;
  TrustTable table;
  {
    py::gil_scoped_release unlocked;
    const DeviationCurve curve = compute_curve(gait, chain, rule.samples);
    table = make_trust_table(curve, rule, gait.name);
    why = explain_untrusted_table(curve, rule, table);
  }
  // As the command line says on stderr: a table that trusts nothing is seldom what was meant.
  if (!why.empty() && PyErr_WarnEx(PyExc_UserWarning, ("the trust table " + why).c_str(), 1) != 0) {
    throw py::error_already_set();  // warnings turned into errors
  }
  return table;
}

std::vector<std::tuple<double, double, double>> interval_tuples(const TrustTable& t) {
  std::vector<std::tuple<double, double, double>> out;
  for (const TrustInterval& iv : t.intervals) {
    out.emplace_back(iv.begin, iv.end, iv.trust);
  }
  return out;
}

// A float gives a float; anything else is taken as an array and gives one of its shape.
py::object evaluate(const TrustTable& t, const py::object& phase) {
  if (py::isinstance<py::float_>(phase) || py::isinstance<py::int_>(phase)) {
    return py::float_(t.evaluate(phase.cast<double>()));
  }
  const auto in = phase.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  py::array_t<double> out(std::vector<py::ssize_t>(in.shape(), in.shape() + in.ndim()));
  const double* src = in.data();
  double* dst = out.mutable_data();
  for (py::ssize_t i = 0; i < in.size(); ++i) {
    dst[i] = t.evaluate(src[i]);
  }
  return out;
}

}  // namespace

void bind_trust(py::module_& m) {
  py::class_<TrustRule>(m, "TrustRule",
                        "How a trust table is made from a curve (conventions.md): give exactly one "
                        "kind's values: threshold_deg, window, or full_deg with zero_deg")
      .def(py::init(&make_rule), py::kw_only(), py::arg("threshold_deg") = py::none(),
           py::arg("window") = py::none(), py::arg("full_deg") = py::none(),
           py::arg("zero_deg") = py::none(), py::arg("max_speed_deg_s") = py::none(),
           py::arg("samples") = kDefaultSamples)
      .def_property_readonly("kind", [](const TrustRule& r) { return kind_name(r.kind); })
      .def_readonly("threshold_deg", &TrustRule::threshold_deg)
      .def_readonly("window", &TrustRule::window)
      .def_readonly("full_deg", &TrustRule::full_deg)
      .def_readonly("zero_deg", &TrustRule::zero_deg)
      .def_readonly("max_speed_deg_s", &TrustRule::max_speed_deg_s)
      .def_readonly("samples", &TrustRule::samples)
      .def("__eq__", [](const TrustRule& a, const TrustRule& b) { return a == b; })
      .def("__repr__",
           [](const TrustRule& r) { return "<gaittrust.TrustRule " + kind_name(r.kind) + ">"; });

  py::class_<TrustTable>(m, "TrustTable", "G(phase) in [0, 1] over one gait cycle (formats.md)")
      .def_readonly("gait", &TrustTable::gait)
      .def_readonly("sensor", &TrustTable::sensor)
      .def_property_readonly("kind",
                             [](const TrustTable& t) {
                               return std::string(t.kind == TrustKind::step ? "step" : "sampled");
                             })
      .def_readonly("rule", &TrustTable::rule)
      .def_readonly("default_trust", &TrustTable::default_trust)
      .def_property_readonly("intervals", &interval_tuples,
                             "Step tables: (begin, end, trust) half-open, begin > end wraps")
      .def_property_readonly("samples",
                             [](const TrustTable& t) {
                               return py::array_t<double>(
                                   static_cast<py::ssize_t>(t.samples.size()), t.samples.data());
                             })
      .def("trusted_fraction", &TrustTable::trusted_fraction, "Share of the cycle with G > 0")
      .def("evaluate", &evaluate, py::arg("phase"),
           "G at any real phase (wrapped into [0, 1)); a float, or an array of the same shape")
      .def("__call__", &evaluate, py::arg("phase"))
      .def(
          "format",
          [](const TrustTable& t, const std::string& format, const std::string& ros2_node) {
            return io::format_trust(t, io::parse_table_file_format(format, "format"), ros2_node);
          },
          py::arg("format") = "json", py::arg("ros2_node") = std::string(io::kDefaultRos2Node),
          "The file text: 'json', 'csv', 'yaml' (ROS 1), 'ros2', 'cpp'")
      .def(
          "write",
          [](const TrustTable& t, const std::string& path, std::optional<std::string> format,
             const std::string& ros2_node) {
            const auto f = format ? io::parse_table_file_format(*format, "format")
                                  : io::table_file_format_for_path(path);
            io::write_trust_file(path, t, f, ros2_node);
          },
          py::arg("path"), py::arg("format") = py::none(),
          py::arg("ros2_node") = std::string(io::kDefaultRos2Node),
          "Writes atomically; the format follows the extension unless given")
      .def("__eq__", [](const TrustTable& a, const TrustTable& b) { return a == b; })
      .def("__repr__", [](const TrustTable& t) {
        return "<gaittrust.TrustTable '" + t.gait + "', " + std::to_string(t.intervals.size()) +
               " intervals>";
      });

  m.def("trust_table", &build_table, py::arg("gait"), py::arg("rule"),
        py::arg("robot") = py::none(),
        "The trust table of `rule` on the gait's curve (as `gaittrust trust`), on robot (a "
        "gaittrust.Robot) when given");
  m.def("read_trust", &io::read_trust_file, py::arg("path"),
        "Reads any trust file (JSON, CSV, YAML, ROS 2) by content");
  m.def(
      "parse_trust",
      [](const std::string& text, const std::string& source) {
        return io::parse_trust(text, source);
      },
      py::arg("text"), py::arg("source") = "<string>");
}

}  // namespace gaittrust::python
