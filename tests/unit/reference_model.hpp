#pragma once
// A second, independent implementation of conventions.md for cross-checks: written from the spec
// with plain Eigen matrices (explicit rotation matrices, JacobiSVD for the principal axes, the
// rotation angle from Eigen::AngleAxis). It shares no code with core/ beyond the Gait struct.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <gaittrust/model/gait.hpp>
#include <numbers>
#include <vector>

namespace reference {

inline Eigen::Matrix3d rot_x(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
inline Eigen::Matrix3d rot_y(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
inline Eigen::Matrix3d rot_z(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

inline double deg(double rad) {
  return rad * 180.0 / std::numbers::pi;
}
inline double rad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

// Eq. 1 written out for joint j (n = j + 1), without Gait::joint_angle_rad.
inline double joint_angle(const gaittrust::Gait& g, int j, double phi) {
  const bool even = j % 2 == 0;
  const bool lateral = (g.robot.first_joint == gaittrust::WaveKind::lateral) == even;
  const gaittrust::Wave& w = lateral ? g.lateral : g.dorsal;
  const double amp = w.amplitude_rad + w.amplitude_slope_rad * (j / 2);
  const double arg = w.spatial_freq_rad * (j + 1) +
                     2.0 * std::numbers::pi * w.temporal_multiplier * phi +
                     (lateral ? 0.0 : g.dorsal_phase_shift_rad);
  return w.offset_rad + amp * std::sin(arg);
}

struct Chain {
  std::vector<Eigen::Matrix3d> r;
  std::vector<Eigen::Vector3d> p;
};

inline Chain chain(const std::vector<double>& alpha, double length) {
  Chain c;
  c.r.push_back(Eigen::Matrix3d::Identity());
  c.p.push_back(Eigen::Vector3d::Zero());
  const Eigen::Vector3d half(0, 0, -length / 2);
  for (std::size_t j = 0; j < alpha.size(); ++j) {
    const Eigen::Vector3d joint = c.p.back() + c.r.back() * half;
    const Eigen::Matrix3d turn = j % 2 == 0 ? rot_x(-alpha[j]) : rot_y(-alpha[j]);
    c.r.push_back(c.r.back() * turn);
    c.p.push_back(joint + c.r.back() * half);
  }
  return c;
}

inline std::vector<double> angles(const gaittrust::Gait& g, double phi) {
  std::vector<double> a(static_cast<std::size_t>(g.robot.joints));
  for (int j = 0; j < g.robot.joints; ++j) a[j] = joint_angle(g, j, phi);
  return a;
}

// Chassis axes (columns x, y, z) by SVD of the centred points; y signed by `y_ref`.
inline Eigen::Matrix3d chassis(const std::vector<Eigen::Vector3d>& pts,
                               const Eigen::Vector3d& head_p, const Eigen::Vector3d& y_ref) {
  Eigen::MatrixXd m(pts.size(), 3);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) m.row(i) = (pts[i] - c).transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
  Eigen::Vector3d x = svd.matrixV().col(0);
  if (x.dot(head_p - c) < 0) x = -x;
  Eigen::Vector3d y;
  const Eigen::Vector3d s = svd.singularValues();
  if (s(1) * s(1) < 1e-12 * s(0) * s(0)) {
    y = (y_ref - y_ref.dot(x) * x).normalized();
  } else {
    y = svd.matrixV().col(1);
  }
  if (y.dot(y_ref) < 0) y = -y;
  Eigen::Matrix3d v;
  v.col(0) = x;
  v.col(1) = y;
  v.col(2) = x.cross(y);
  return v;
}

inline Eigen::Matrix3d mount(const gaittrust::Gait& g) {
  return rot_z(rad(g.robot.camera_mount.yaw_deg)) * rot_x(-rad(g.robot.camera_mount.pitch_deg));
}

struct Curve {
  std::vector<double> deviation_deg, speed_rad_cycle;
};

// The whole curve, samples in order so y can be signed by continuity.
inline Curve curve(const gaittrust::Gait& g, int samples) {
  Curve out;
  std::vector<Eigen::Matrix3d> q;  // camera frame in chassis coordinates: V^T R0 M
  Eigen::Matrix3d prev;
  Eigen::Matrix3d first;
  for (int i = 0; i < samples; ++i) {
    const Chain c = chain(angles(g, static_cast<double>(i) / samples), g.robot.module_length_m);
    const Eigen::Vector3d ref =
        i == 0 ? Eigen::Vector3d(c.r[0].col(0)) : Eigen::Vector3d(prev.col(1));
    const Eigen::Matrix3d v = chassis(c.p, c.p[0], ref);
    if (i == 0) first = v;
    prev = v;
    const Eigen::Matrix3d cam = c.r[0] * mount(g);
    const Eigen::Vector3d d = cam.col(2);
    out.deviation_deg.push_back(deg(std::acos(std::clamp(v.col(0).dot(d), -1.0, 1.0))));
    q.push_back(v.transpose() * cam);
  }
  // Last to first: the first chassis re-signed to follow the last one.
  Eigen::Matrix3d wrap = first;
  if (wrap.col(1).dot(prev.col(1)) < 0) {
    wrap.col(1) = -wrap.col(1);
    wrap.col(2) = -wrap.col(2);
  }
  const Eigen::Matrix3d cam0 = mount(g);  // R0 = I
  for (int i = 0; i < samples; ++i) {
    const Eigen::Matrix3d next =
        i + 1 < samples ? q[i + 1] : Eigen::Matrix3d(wrap.transpose() * cam0);
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(q[i].transpose() * next));
    out.speed_rad_cycle.push_back(aa.angle() * samples);
  }
  return out;
}

}  // namespace reference
