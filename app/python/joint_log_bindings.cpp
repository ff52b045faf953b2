// gaittrust.joint_log_curve(...) and gaittrust.fit_gait(...): what `curve --joint-log` and
// `gait fit` write, as numpy arrays and dicts (conventions.md 19, 20).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_fit_report.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/slam/gait_fit.hpp>
#include <gaittrust/slam/joint_log_curve.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_views.hpp"
#include "robot_handle.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

// The columns of a log, as curve --joint-log's --time-column, --joint-columns, --joints.
io::JointLogColumns columns_of(const std::string& time_column,
                               const std::optional<std::string>& joint_columns,
                               const std::optional<std::vector<std::string>>& joints) {
  io::JointLogColumns c;
  c.time_column = time_column;
  c.joint_columns = joint_columns.value_or("");
  c.joint_names = joints.value_or(std::vector<std::string>{});
  return c;
}

// The robot: the gait's (with `gait`), `robot`, or the built-in chain of the log's joint count.
RobotChain log_robot(const JointLog& log, const std::optional<RobotHandle>& robot,
                     const std::optional<Gait>& gait, const std::string& function) {
  if (gait) {
    const auto chain = robot_for(*gait, robot, function);
    return chain ? *chain : builtin_chain(gait->robot);
  }
  if (robot) {
    return *robot->chain;
  }
  if (log.joints < kMinJoints || log.joints > kMaxJoints) {
    throw InputError(log.source, "", "expected 2 .. 256 joint columns");
  }
  Robot r;
  r.joints = log.joints;
  return builtin_chain(r);
}

py::dict joint_log_curve(const std::string& path, const std::optional<RobotHandle>& robot,
                         const std::optional<Gait>& gait, const std::optional<double>& period_s,
                         const std::optional<std::string>& phase_log, int bins,
                         const std::string& time_column,
                         const std::optional<std::string>& joint_columns,
                         const std::optional<std::vector<std::string>>& joints) {
  const JointLog log = io::read_joint_log(path, columns_of(time_column, joint_columns, joints));
  const RobotChain chain = log_robot(log, robot, gait, "joint_log_curve");
  JointLogCurveOptions o;
  o.period_s = period_s;
  o.bins = bins;
  std::optional<PhaseLog> phases;
  if (phase_log) {
    phases = io::read_phase_log(*phase_log);
    o.phase_log = &*phases;
  }
  if (gait) {
    o.gait = &*gait;
    o.camera_mount = gait->robot.camera_mount;
  }
  JointLogCurve c;
  {
    py::gil_scoped_release unlocked;
    c = compute_joint_log_curve(log, chain, o);
  }
  std::vector<double> t, ph, dev, speed, bin_phase, bin_dev, bin_min, bin_max, bin_speed;
  std::vector<int> bin_cycles;
  for (const JointLogSeriesRow& r : c.series) {
    t.push_back(r.time_s);
    ph.push_back(r.phase);
    dev.push_back(r.deviation_deg);
    speed.push_back(r.angular_speed_deg_s);
  }
  for (std::size_t i = 0; i < c.curve.bins.size(); ++i) {
    const RecordedBin& b = c.curve.bins[i];
    bin_phase.push_back(c.curve.phase(static_cast<int>(i)));
    bin_dev.push_back(b.deviation_deg);
    bin_min.push_back(b.deviation_min_deg);
    bin_max.push_back(b.deviation_max_deg);
    bin_speed.push_back(b.angular_speed_deg_s);
    bin_cycles.push_back(b.cycles);
  }
  py::dict series, curve, out;
  series["time_s"] = to_numpy(std::move(t));
  series["phase"] = to_numpy(std::move(ph));
  series["deviation_deg"] = to_numpy(std::move(dev));
  series["angular_speed_deg_s"] = to_numpy(std::move(speed));
  curve["phase"] = to_numpy(std::move(bin_phase));
  curve["deviation_deg"] = to_numpy(std::move(bin_dev));
  curve["deviation_min_deg"] = to_numpy(std::move(bin_min));
  curve["deviation_max_deg"] = to_numpy(std::move(bin_max));
  curve["angular_speed_deg_s"] = to_numpy(std::move(bin_speed));
  curve["cycles"] = to_numpy(std::move(bin_cycles));
  out["series"] = series;
  out["curve"] = curve;
  out["window_s"] = py::make_tuple(c.window_begin_s, c.window_end_s);
  out["period_s"] = c.period_s;
  out["t0_s"] = c.t0_s;
  out["cycles_per_s"] = c.curve.cycles_per_s;
  out["cycles"] = c.curve.cycles;
  return out;
}

py::dict fit_gait_dict(const std::string& path, const std::optional<RobotHandle>& robot,
                       const std::optional<Gait>& like, const std::optional<std::string>& against,
                       const std::optional<double>& period_s,
                       const std::optional<std::string>& phase_log, const std::string& time_column,
                       const std::optional<std::string>& joint_columns,
                       const std::optional<std::vector<std::string>>& joints) {
  const io::JointLogColumns columns = columns_of(time_column, joint_columns, joints);
  const JointLog log = io::read_joint_log(path, columns);
  const RobotChain chain = log_robot(log, robot, like, "fit_gait");
  GaitFitOptions o;
  o.period_s = period_s;
  o.like = like ? &*like : nullptr;
  std::optional<PhaseLog> phases;
  if (phase_log) {
    phases = io::read_phase_log(*phase_log);
    o.phase_log = &*phases;
  }
  std::optional<JointLog> command;
  if (against) {
    command = io::read_joint_log(*against, columns);
  }
  GaitFit fit;
  {
    py::gil_scoped_release unlocked;
    fit = fit_gait(log, chain, o);
    if (command) {
      compare_with_command(fit, *command, chain);
    }
  }
  fit.gait.name = like ? like->name + "-fit" : "fit";
  // The report file's keys, as `gait fit --report` writes them, and the fitted gait.
  py::dict out = py::module_::import("json").attr("loads")(
      io::format_gait_fit_report(fit, path, against.value_or("")));
  out["gait"] = fit.gait;
  return out;
}

}  // namespace

void bind_joint_log(py::module_& m) {
  m.def("joint_log_curve", &joint_log_curve, py::arg("path"), py::arg("robot") = py::none(),
        py::arg("gait") = py::none(), py::arg("period_s") = py::none(),
        py::arg("phase_log") = py::none(), py::arg("bins") = kDefaultRecordedBins,
        py::arg("time_column") = "auto", py::arg("joint_columns") = py::none(),
        py::arg("joints") = py::none(),
        "What `curve --joint-log` computes: a dict with 'series' (numpy arrays time_s, phase, "
        "deviation_deg, angular_speed_deg_s, one per log row: --series), 'curve' (the folded "
        "bins: phase, deviation_deg, deviation_min_deg, deviation_max_deg, angular_speed_deg_s, "
        "cycles: --out), 'window_s', 'period_s', 't0_s', 'cycles_per_s', 'cycles'");
  m.def("fit_gait", &fit_gait_dict, py::arg("path"), py::arg("robot") = py::none(),
        py::arg("like") = py::none(), py::arg("against") = py::none(),
        py::arg("period_s") = py::none(), py::arg("phase_log") = py::none(),
        py::arg("time_column") = "auto", py::arg("joint_columns") = py::none(),
        py::arg("joints") = py::none(),
        "What `gait fit` computes: the report's keys (window_s, t0_s, residual_rad, joints "
        "[index, amplitude_rad, offset_rad, phase_rad, residual_rad; amplitude_ratio and lag_s "
        "with against=COMMAND_LOG], ...) and 'gait', the fitted gaittrust.Gait");
}

}  // namespace gaittrust::python
