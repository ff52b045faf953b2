#include <Eigen/Eigenvalues>
#include <gaittrust/model/virtual_chassis.hpp>

namespace gaittrust {

ChassisFrame virtual_chassis(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& head_x,
                             const Eigen::Matrix3d* previous_axes) {
  ChassisFrame frame;
  const double count = static_cast<double>(points.size());
  for (const auto& p : points) {
    frame.origin += p;
  }
  frame.origin /= count;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - frame.origin;
    cov += d * d.transpose();
  }
  cov /= count;
  // The iterative solver (not computeDirect): accurate for nearly repeated eigenvalues.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  const Eigen::Vector3d values = solver.eigenvalues();  // increasing
  frame.variances = Eigen::Vector3d(values(2), values(1), values(0));
  Eigen::Vector3d x = solver.eigenvectors().col(2);
  if (x.dot(points[0] - frame.origin) < 0.0) {
    x = -x;
  }
  Eigen::Vector3d y;
  frame.degenerate = values(1) < kDegenerateVarianceRatio * values(2);
  if (frame.degenerate) {
    y = head_x - head_x.dot(x) * x;
    y.normalize();
  } else {
    y = solver.eigenvectors().col(1);
    y = (y - y.dot(x) * x).normalized();
  }
  const Eigen::Vector3d reference = previous_axes ? Eigen::Vector3d(previous_axes->col(1)) : head_x;
  if (y.dot(reference) < 0.0) {
    y = -y;
  }
  frame.axes.col(0) = x;
  frame.axes.col(1) = y;
  frame.axes.col(2) = x.cross(y);
  return frame;
}

}  // namespace gaittrust
