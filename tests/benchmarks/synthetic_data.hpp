#pragma once
// Synthetic, reproducible data at the sizes the replay issue measures: long trajectories, a
// cubicle-sized 3D pose graph, a phase log. Deterministic (fixed seeds), so every run measures the
// same input.
#include <Eigen/Geometry>
#include <cmath>
#include <gaittrust/slam/pose_graph.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <random>
#include <string>

namespace bench_data {

// A smooth 3D path (a slow Lissajous figure a few metres across), `n` poses at `rate_hz` from
// t0, heading along the path, with optional position noise.
inline gaittrust::Trajectory lissajous(std::size_t n, double rate_hz, double t0_s,
                                       double noise_m = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m > 0 ? noise_m : 1.0);
  gaittrust::Trajectory t;
  t.poses.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = t0_s + static_cast<double>(i) / rate_hz;
    gaittrust::StampedPose p;
    p.timestamp_s = s;
    p.position = Eigen::Vector3d(3.0 * std::sin(0.05 * s), 2.0 * std::sin(0.07 * s + 0.3),
                                 0.3 * std::sin(0.11 * s));
    if (noise_m > 0) p.position += Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) * noise_m;
    const double yaw = std::atan2(0.14 * std::cos(0.07 * s + 0.3), 0.15 * std::cos(0.05 * s));
    p.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(0.2 * std::sin(0.9 * s), Eigen::Vector3d::UnitX());
    t.poses.push_back(p);
  }
  return t;
}

// A 3D graph of `vertices` poses along a path through a few rooms and `edges` edges in all: the
// sequential chain plus loop closures between poses that pass the same place (each with an
// information matrix like an ICP front end's: large, diagonal).
inline gaittrust::PoseGraph cubicle_like_graph(long long vertices = 5750, long long edges = 16869,
                                               unsigned seed = 2) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<long long> pick(0, vertices - 1);
  std::normal_distribution<double> noise(0.0, 0.01);
  const gaittrust::Trajectory path = lissajous(static_cast<std::size_t>(vertices), 2.0, 0.0);
  gaittrust::PoseGraph g;
  g.dimension = 3;
  // Six decimals, as g2o files written by SLAM front ends usually carry (and the cubicle file's
  // size of about 2.7 MB follows).
  auto pose7 = [](const Eigen::Isometry3d& x) {
    const Eigen::Quaterniond q(x.linear());
    std::vector<double> v{
        x.translation().x(), x.translation().y(), x.translation().z(), q.x(), q.y(), q.z(), q.w()};
    for (double& c : v) c = std::round(c * 1e6) / 1e6;
    return v;
  };
  std::vector<double> info;
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) info.push_back(r != c ? 0.0 : (r < 3 ? 2500.0 : 10000.0));
  }
  for (long long i = 0; i < vertices; ++i) {
    g.order.emplace_back('v', g.vertices.size());
    g.vertices.push_back({i, pose7(path.poses[static_cast<std::size_t>(i)].isometry())});
  }
  g.order.emplace_back('f', 0);
  g.fixed.push_back(0);
  auto add_edge = [&](long long a, long long b) {
    Eigen::Isometry3d d = path.poses[static_cast<std::size_t>(a)].isometry().inverse() *
                          path.poses[static_cast<std::size_t>(b)].isometry();
    d.translation() += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    g.order.emplace_back('e', g.edges.size());
    g.edges.push_back({a, b, pose7(d), info});
  };
  for (long long i = 0; i + 1 < vertices; ++i) add_edge(i, i + 1);
  while (static_cast<long long>(g.edges.size()) < edges) {
    const long long a = pick(rng), b = pick(rng);
    if (b > a + 1) add_edge(a, b);
  }
  return g;
}

// A phase log for `seconds` of a gait at `cycles_per_s`, logged at 50 Hz.
inline std::string phase_log_csv(double t0_s, double seconds, double cycles_per_s) {
  std::string out = "timestamp_s,phase\n";
  char buf[64];
  for (long k = 0; k <= static_cast<long>(seconds * 50.0); ++k) {
    const double t = t0_s + static_cast<double>(k) / 50.0;
    const double p = cycles_per_s * (t - t0_s);
    std::snprintf(buf, sizeof buf, "%.3f,%.5f\n", t, p - std::floor(p));
    out += buf;
  }
  return out;
}

}  // namespace bench_data
