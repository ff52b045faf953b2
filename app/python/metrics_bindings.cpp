// ATE and RPE (as `gaittrust ate` / `rpe`, same defaults) on trajectory files or numpy arrays:
// N x 8 rows `t x y z qx qy qz qw` (TUM) or N x 12 rows of a 3x4 pose matrix (KITTI, by index).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/slam/pair_count.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_views.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

std::string row_where(py::ssize_t row) {
  return "row " + std::to_string(row);
}

Trajectory from_array(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                      const std::string& name) {
  if (a.ndim() != 2 || (a.shape(1) != 8 && a.shape(1) != 12)) {
    throw InputError(name, "shape",
                     "expected an N x 8 array (t x y z qx qy qz qw) or N x 12 (KITTI 3x4 rows)");
  }
  Trajectory t;
  t.stamped = a.shape(1) == 8;
  const auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    for (py::ssize_t k = 0; k < a.shape(1); ++k) {
      if (!std::isfinite(v(i, k))) {
        throw InputError(name, row_where(i), "expected finite numbers");
      }
    }
    if (t.stamped) {
      const Eigen::Quaterniond q(v(i, 7), v(i, 4), v(i, 5), v(i, 6));
      if (q.norm() < 1e-12) {
        throw InputError(name, row_where(i), "expected a non-zero quaternion");
      }
      if (i > 0 && v(i, 0) < v(i - 1, 0)) {
        throw InputError(name, row_where(i), "expected time stamps that do not decrease");
      }
      StampedPose p;
      p.timestamp_s = v(i, 0);
      p.position = {v(i, 1), v(i, 2), v(i, 3)};
      p.orientation = q.normalized();
      t.poses.push_back(p);
    } else {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) {
          pose.matrix()(r, c) = v(i, 4 * r + c);
        }
      }
      t.poses.push_back(stamped_pose(static_cast<double>(i), pose));
    }
  }
  return t;
}

// A path (str or os.PathLike) is read as a file, anything else as an array.
Trajectory trajectory_of(const py::object& arg, const std::string& name) {
  if (py::isinstance<py::str>(arg) || py::hasattr(arg, "__fspath__")) {
    const auto path = py::module_::import("os").attr("fspath")(arg).cast<std::string>();
    return io::read_trajectory_file(path);
  }
  return from_array(arg.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(),
                    name);
}

Alignment alignment_of(const std::string& name) {
  if (name == "se3") return Alignment::se3;
  if (name == "sim3") return Alignment::sim3;
  if (name == "none") return Alignment::none;
  throw InputError("align", "'" + name + "'", "expected se3, sim3 or none");
}

void check_max_dt(double max_dt_s) {
  if (!(max_dt_s > 0.0) || !std::isfinite(max_dt_s)) {
    throw InputError("max_dt_s", "", "expected a positive number of seconds");
  }
}

py::dict ate(const py::object& estimate, const py::object& groundtruth, const std::string& align,
             double max_dt_s) {
  check_max_dt(max_dt_s);
  const Trajectory est = trajectory_of(estimate, "estimate");
  const Trajectory gt = trajectory_of(groundtruth, "groundtruth");
  // As `gaittrust ate`: too few associated pairs is an error, not an RMSE of 0.
  check_enough_pairs(associate(est, gt, max_dt_s).size(), alignment_of(align), "ate", "max_dt_s");
  AteDetail d;
  try {
    py::gil_scoped_release unlocked;
    d = ate_detail(est, gt, alignment_of(align), max_dt_s);
  } catch (const std::invalid_argument& e) {
    throw InputError("ate", "", e.what());
  }
  py::dict out;
  out["pairs"] = d.summary.pairs;
  out["rmse_m"] = d.summary.rmse_m;
  out["mean_m"] = d.summary.mean_m;
  out["median_m"] = d.summary.median_m;
  out["max_m"] = d.summary.max_m;
  out["scale"] = d.summary.scale;
  out["error_m"] = to_numpy(std::move(d.error_m));
  return out;
}

py::dict rpe(const py::object& estimate, const py::object& groundtruth, int delta,
             const std::string& align, double max_dt_s) {
  check_max_dt(max_dt_s);
  if (delta < 1) {
    throw InputError("delta", std::to_string(delta), "expected a positive number of frames");
  }
  const Trajectory est = trajectory_of(estimate, "estimate");
  const Trajectory gt = trajectory_of(groundtruth, "groundtruth");
  // As `gaittrust rpe`: too few associated pairs (or not more than delta) is an error.
  const std::size_t pairs = associate(est, gt, max_dt_s).size();
  check_enough_pairs(pairs, alignment_of(align), "rpe", "max_dt_s");
  check_rpe_delta(pairs, delta, "delta");
  RpeResult r;
  try {
    py::gil_scoped_release unlocked;
    r = relative_pose_error(est, gt, delta, alignment_of(align), max_dt_s);
  } catch (const std::invalid_argument& e) {
    throw InputError("rpe", "", e.what());
  }
  py::dict out;
  out["pairs"] = r.pairs;
  out["trans_rmse_m"] = r.trans_rmse_m;
  out["trans_mean_m"] = r.trans_mean_m;
  out["trans_max_m"] = r.trans_max_m;
  out["rot_rmse_deg"] = r.rot_rmse_deg;
  return out;
}

}  // namespace

void bind_metrics(py::module_& m) {
  m.def("ate", &ate, py::arg("estimate"), py::arg("groundtruth"), py::arg("align") = "se3",
        py::arg("max_dt_s") = 0.02,
        "Absolute trajectory error (as `gaittrust ate`): files or arrays; align se3, sim3 or "
        "none. Returns pairs, rmse_m, mean_m, median_m, max_m, scale and error_m (one per "
        "estimate pose, NaN without a partner)");
  m.def("rpe", &rpe, py::arg("estimate"), py::arg("groundtruth"), py::arg("delta") = 1,
        py::arg("align") = "se3", py::arg("max_dt_s") = 0.02,
        "Relative pose error over pairs `delta` frames apart (as `gaittrust rpe`)");
  m.def(
      "read_trajectory",
      [](const std::string& path) {
        const Trajectory t = io::read_trajectory_file(path);
        std::vector<double> rows;
        rows.reserve(t.poses.size() * 8);
        for (const StampedPose& p : t.poses) {
          rows.insert(rows.end(),
                      {p.timestamp_s, p.position.x(), p.position.y(), p.position.z(),
                       p.orientation.x(), p.orientation.y(), p.orientation.z(), p.orientation.w()});
        }
        return to_numpy(std::move(rows), {static_cast<py::ssize_t>(t.poses.size()), 8});
      },
      py::arg("path"),
      "A TUM or KITTI file as an N x 8 array `t x y z qx qy qz qw` (KITTI: t is the row index)");
}

}  // namespace gaittrust::python
